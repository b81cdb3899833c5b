// The pose of a circle of known radius from its image: the closed-form solution of the cone
// through the camera centre and the circle (two circular sections of an elliptic cone). Pure
// geometry over plain values: Eigen only, pinhole camera, undistorted image.
//
// Camera frame: x right, y down, z forward, metres; pixels as in detector/ellipse_geometry.h.
#pragma once

#include <array>
#include <optional>

#include <Eigen/Core>

#include "detector/ellipse_geometry.h"

namespace dockring {

// One pose of a circle: its centre and its unit normal, pointing out of the face toward the
// camera (normal.dot(position) < 0).
struct CirclePose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

// The 3x3 matrix Q of the image conic x^T Q x = 0 in normalised camera coordinates (x = K^-1
// (u, v, 1)): the cone through the camera centre and every point of the circle.
Eigen::Matrix3d ellipseCone(const Ellipse& undistorted, const Eigen::Matrix3d& K);

// Both poses of a circle of `radius` metres whose image in the undistorted image of the camera
// with intrinsics K is `undistorted`; the one seen more squarely (smaller tilt) first. None
// when the ellipse is not proper or its cone is not a real elliptic cone.
std::optional<std::array<CirclePose, 2>> circlePoses(const Ellipse& undistorted,
                                                     const Eigen::Matrix3d& K, double radius);

// Angle between the circle's normal and the line of sight to its centre, degrees [0, 90].
double tiltDegrees(const CirclePose& pose);

// Angle between two unit vectors, degrees.
double angleDegrees(const Eigen::Vector3d& u, const Eigen::Vector3d& v);

// Pixel of camera-frame point X in the undistorted image (X.z() > 0).
Eigen::Vector2d projectPinhole(const Eigen::Matrix3d& K, const Eigen::Vector3d& X);

// The image of the circle of `radius` about the origin of a plane whose points (u, v, 1) the
// homography `planeToImage` maps to the image: the circle's conic pushed through it. None when
// it does not image as an ellipse (behind the camera, or through it).
std::optional<Ellipse> imageOfPlaneCircle(const Eigen::Matrix3d& planeToImage, double radius);

// The image of the circle of `radius` about `pose` in the undistorted image: the ellipse a
// detector would report for it (the inverse of circlePoses, used by tests and the synth).
std::optional<Ellipse> imageOfPose(const CirclePose& pose, double radius, const Eigen::Matrix3d& K);

}  // namespace dockring
