// A calibrated camera: pinhole intrinsics, OpenCV's lens distortion and the image size the
// calibration was made at; the undistortion of pixels through OpenCV's calib3d.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace dockring {

struct CameraModel {
  // Intrinsics: fx, fy, cx, cy (pixels); the skew is ignored as OpenCV's calibration does.
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();
  // OpenCV's order: k1, k2, p1, p2[, k3[, k4, k5, k6]]; empty or all zero: no distortion.
  std::vector<double> distortion;
  // The image size the calibration belongs to, pixels.
  int width = 0;
  int height = 0;

  // The first problem ("camera_matrix: focal length fx must be > 0"), or an empty string.
  std::string Check() const;
  // True when any distortion coefficient is not zero.
  bool distorted() const;
};

// The camera for frames of width x height: itself when the sizes match, its intrinsics scaled
// when the frame is an exact scale of the calibration (the same factor both ways, e.g. a binned
// or downscaled stream). False with `reason` ("frame 800x600, calibration 640x480") otherwise.
bool cameraForFrame(const CameraModel& camera, int width, int height, CameraModel* out,
                    std::string* reason);

// The undistorted pixels (the ideal pinhole image with the same K) of distorted `pixels`.
std::vector<Eigen::Vector2d> undistortPixels(const CameraModel& camera,
                                             const std::vector<Eigen::Vector2d>& pixels);

// The distorted pixels of undistorted ones (where an ideal point shows in the frame).
std::vector<Eigen::Vector2d> distortPixels(const CameraModel& camera,
                                           const std::vector<Eigen::Vector2d>& pixels);

}  // namespace dockring
