// Choosing between the cone's two solutions by the ring's second boundary: two concentric
// coplanar circles have one pose. Each solution predicts where the image of every concentric
// circle lies (the face's outer edge around the hatch, the band look's disk inside it); the true
// one puts some such circle on an edge of the frame, the false one misses it by pixels.
#pragma once

#include <string>

#include <opencv2/core.hpp>

#include "detector/arcs.h"
#include "pose/camera_model.h"
#include "pose/ring_pose.h"

namespace dockring {

struct ConcentricChoiceOptions {
  bool enabled = true;
  // Radii of the concentric circles tried, as shares of the ring's: outside, then inside.
  double outerMin = 1.12, outerMax = 1.6;
  double innerMin = 0.6, innerMax = 0.9;
  // Radius steps: each moves the predicted circle by about this many pixels.
  double stepPx = 1.0;
  // Samples along each predicted circle.
  int samples = 64;
  // The step across the edge, either side of the predicted circle, pixels.
  double acrossPx = 1.0;
  // The winner's edge strength (mean grey-level step of the partner's polarity) must be at least
  // this for the partner to be heard ...
  double minStep = 6.0;
  // ... and a track is decided once the log strength ratios it heard sum to log(minRatio): one
  // frame with a ratio this large, or several weaker ones agreeing.
  double minRatio = 1.5;
  // The two solutions' predictions of the partner must lie this many pixels apart: closer, a
  // ring too small or too square on cannot tell them apart, and what edge lies a little off
  // (blur, bolts, a seam) would decide. Tuned on the seed-2 approach: 0.5 decides wrongly, 1.0
  // resolves the far frames 1.5 left to chance (docs/pose.md).
  double minSeparationPx = 1.0;

  std::string Check() const;
};

// What the partner said: whether it was heard at all (the winner's edge at least minStep, the two
// predictions minSeparationPx apart), each solution's best edge strength and the radius share
// where it was found; the caller weighs the strengths (pose_track.h sums their log ratio).
struct ConcentricChoice {
  bool heard = false;
  double strength[2] = {0, 0};
  double radiusShare[2] = {0, 0};
  double separationPx = 0;  // between the two predictions of the winner's partner
};

// Which of pose's solutions puts a concentric circle of polarity opposite `ring` (the ring's
// own) on an edge of `frame` (8-bit gray or BGR), `camera` matched to it.
ConcentricChoice choosePoseByPartner(const cv::Mat& frame, Polarity ring, const CameraModel& camera,
                                     double ringRadius, const RingPose& pose,
                                     const ConcentricChoiceOptions& options);

}  // namespace dockring
