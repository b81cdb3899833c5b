// The docking ring's pose from its detected ellipse: the boundary's points found again along
// the ellipse's normals in the frame, undistorted, refitted, and the cone's two circle poses,
// with their uncertainty propagated from the fit's residuals.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "detector/selection.h"
#include "pose/camera_model.h"
#include "pose/circle_pose.h"

namespace dockring {

struct RingPoseOptions {
  // Radius of the ring's inner boundary, metres.
  double ringRadius = 0.0;
  // The boundary is looked for this many pixels either side of the reported ellipse.
  double searchRange = 4.0;
  // Fewer boundary points than this and the reported ellipse itself is used (undistorted by
  // its samples): a ring too faint for the profile search still gets a pose.
  int minPoints = 16;
  // A solution is preferred over the other by continuity only when its normal is this many
  // degrees nearer the track's than the other's; otherwise the pose stays ambiguous.
  double continuityMarginDeg = 2.0;

  std::string Check() const;
};

// One standard deviation of the pose, from the fit's residuals.
struct PoseSigma {
  double range = 0;                                    // metres
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // metres, per axis
  double normalDeg = 0;                                // degrees
};

// One of the cone's two solutions with what follows from it.
struct PoseSolution {
  CirclePose pose;
  PoseSigma sigma;
  // Where the ring's centre shows in the frame (distorted pixels): not the ellipse's centre.
  Eigen::Vector2d centrePixel = Eigen::Vector2d::Zero();
  // Where the tip of the normal, one ring radius long from the centre, shows (for drawing).
  Eigen::Vector2d normalTipPixel = Eigen::Vector2d::Zero();
};

// What put the preferred solution first.
enum class PoseChoice {
  None,        // nothing: the order is arbitrary (ambiguous)
  Partner,     // the ring's concentric second boundary, in this frame
  Continuity,  // nearest the track's last pose, itself chosen
};

// "none", "partner" or "continuity", as the JSON names it.
const char* poseChoiceName(PoseChoice choice);

struct RingPose {
  Ellipse undistorted;                    // the ring's ellipse in the undistorted image
  std::array<PoseSolution, 2> solutions;  // the preferred first
  bool ambiguous = true;                  // nothing chose between the two
  PoseChoice choice = PoseChoice::None;
  int points = 0;  // boundary points behind the fit
};

// The pose of `ring` found in `frame` (8-bit gray or BGR) by a camera with model `camera`
// (already matched to the frame's size). None when the cone gives no real pose.
std::optional<RingPose> estimateRingPose(const cv::Mat& frame, const DetectedEllipse& ring,
                                         const CameraModel& camera, const RingPoseOptions& options);

// The same from boundary points already in hand (distorted pixels).
std::optional<RingPose> ringPoseFromPoints(const std::vector<Eigen::Vector2d>& points,
                                           const CameraModel& camera,
                                           const RingPoseOptions& options);

// Puts first the solution whose normal is nearer `previous`'s (the track's last pose). The
// choice is only as good as the track's: `ambiguous` stays set when `previousAmbiguous` is, or
// when the two are within options.continuityMarginDeg of each other's distance to it.
void preferContinuous(const CirclePose& previous, bool previousAmbiguous,
                      const RingPoseOptions& options, RingPose* pose);

}  // namespace dockring
