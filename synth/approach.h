// A docking approach seen by a pinhole camera: poses along the approach, the plane-to-image
// homography of the ring's plane, and the exact image of the ring's inner circle.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "detector/ellipse_geometry.h"

namespace dockring {

struct ApproachOptions {
  int width = 640;  // image size, pixels
  int height = 480;
  int frames = 300;           // frames in the sequence, negatives included
  int negatives = 0;          // frames without the ring, spread evenly over the sequence
  uint32_t seed = 1;          // everything random follows from it
  double ringRadius = 0.6;    // inner radius of the ring, metres
  double farDiameterPx = 15;  // inner ring diameter at the start of the approach
  double nearFill = 0.85;     // inner ring diameter at the end, as a share of the image height
  double maxTiltDeg = 60;     // largest angle between the ring's axis and the line of sight
  // Camera jolts (a thruster firing, a contact's shake): every joltEvery-th frame (0: none) the
  // view jumps for that frame alone, the ring's centre displaced in the image by joltShare of
  // its apparent inner radius (f r / z) in a random direction that keeps it in the frame, and
  // back on its course the next frame. The truth follows the jolt.
  int joltEvery = 0;
  double joltShare = 1.0;
  // Lens distortion the frames are rendered through, OpenCV's order (k1, k2[, p1, p2[, k3]]);
  // empty: an ideal pinhole. The pose truth stays exact; the truth ellipse becomes the ellipse
  // fitted to the distorted boundary.
  std::vector<double> distortion;
};

// One frame's camera and target.
struct ApproachPose {
  bool ringVisible = true;  // false on a negative frame
  double focalPx = 0;       // focal length, pixels (principal point at the image centre)
  Eigen::Vector3d centre;   // ring centre in camera coordinates (z forward, y down), metres
  Eigen::Vector3d axisU;    // unit vectors spanning the ring plane, camera coordinates
  Eigen::Vector3d axisV;
  double tiltDeg = 0;  // angle between the plane normal and the line of sight
  double rollDeg = 0;  // rotation of the ring about its own axis
};

// The whole approach, deterministic for options.seed.
std::vector<ApproachPose> planApproach(const ApproachOptions& options);

// The pinhole intrinsics of the simulated camera for frames of width x height.
Eigen::Matrix3d cameraMatrix(const ApproachPose& pose, int width, int height);

// The ring face's unit normal, pointing toward the camera (normal . centre < 0).
Eigen::Vector3d faceNormal(const ApproachPose& pose);

// Maps plane coordinates (u, v, 1), metres, to homogeneous image coordinates.
Eigen::Matrix3d planeToImage(const ApproachPose& pose, int width, int height);

// The exact image of the circle of `radius` about the ring centre: the circle's conic pushed
// through the homography. Empty when it does not image as an ellipse (behind the camera).
std::optional<Ellipse> imageOfCircle(const ApproachPose& pose, double radius, int width,
                                     int height);

}  // namespace dockring
