#include "pose/camera_model.h"

#include <cmath>

#include <Eigen/LU>
#include <opencv2/calib3d.hpp>

namespace dockring {

std::string CameraModel::Check() const {
  if (!K.allFinite()) return "camera_matrix: not finite";
  if (!(K(0, 0) > 0)) return "camera_matrix: focal length fx must be > 0";
  if (!(K(1, 1) > 0)) return "camera_matrix: focal length fy must be > 0";
  if (K(2, 0) != 0 || K(2, 1) != 0 || K(2, 2) != 1) {
    return "camera_matrix: the last row must be 0 0 1";
  }
  const size_t n = distortion.size();
  if (n != 0 && n != 4 && n != 5 && n != 8) {
    return "distortion_coefficients: " + std::to_string(n) + " values (4, 5 or 8 expected)";
  }
  for (double d : distortion) {
    if (!std::isfinite(d)) return "distortion_coefficients: not finite";
  }
  if (width <= 0 || height <= 0) return "image_width/image_height: must be > 0";
  return "";
}

bool CameraModel::distorted() const {
  for (double d : distortion) {
    if (d != 0) return true;
  }
  return false;
}

bool cameraForFrame(const CameraModel& camera, int width, int height, CameraModel* out,
                    std::string* reason) {
  *out = camera;
  if (width == camera.width && height == camera.height) return true;
  const double sx = double(width) / camera.width, sy = double(height) / camera.height;
  // Exact: each side an integer number of pixels of the other at one common factor.
  if (std::abs(sx - sy) * std::max(camera.width, camera.height) < 0.5) {
    out->K.row(0) *= sx;
    out->K.row(1) *= sy;
    // Pixel centres at integers: scaling maps the centre of pixel 0 by (s - 1) / 2 too.
    out->K(0, 2) += 0.5 * (sx - 1);
    out->K(1, 2) += 0.5 * (sy - 1);
    out->width = width;
    out->height = height;
    return true;
  }
  *reason = "frame " + std::to_string(width) + "x" + std::to_string(height) + ", calibration " +
            std::to_string(camera.width) + "x" + std::to_string(camera.height);
  return false;
}

namespace {

cv::Matx33d cvMatrix(const Eigen::Matrix3d& k) {
  cv::Matx33d m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = k(r, c);
  return m;
}

}  // namespace

std::vector<Eigen::Vector2d> undistortPixels(const CameraModel& camera,
                                             const std::vector<Eigen::Vector2d>& pixels) {
  if (!camera.distorted() || pixels.empty()) return pixels;
  std::vector<cv::Point2d> in, out;
  in.reserve(pixels.size());
  for (const auto& p : pixels) in.emplace_back(p.x(), p.y());
  const cv::Matx33d k = cvMatrix(camera.K);
  // More iterations than the default 5: wide-angle lenses (k1 = -0.3) converge slowly at the
  // image corners.
  cv::undistortPoints(in, out, k, camera.distortion, cv::noArray(), k,
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 50, 1e-9));
  std::vector<Eigen::Vector2d> result;
  result.reserve(out.size());
  for (const auto& p : out) result.emplace_back(p.x, p.y);
  return result;
}

std::vector<Eigen::Vector2d> distortPixels(const CameraModel& camera,
                                           const std::vector<Eigen::Vector2d>& pixels) {
  if (!camera.distorted() || pixels.empty()) return pixels;
  const Eigen::Matrix3d kinv = camera.K.inverse();
  std::vector<cv::Point3d> rays;
  rays.reserve(pixels.size());
  for (const auto& p : pixels) {
    const Eigen::Vector3d ray = kinv * Eigen::Vector3d(p.x(), p.y(), 1);
    rays.emplace_back(ray.x(), ray.y(), ray.z());
  }
  std::vector<cv::Point2d> out;
  cv::projectPoints(rays, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cvMatrix(camera.K),
                    camera.distortion, out);
  std::vector<Eigen::Vector2d> result;
  result.reserve(out.size());
  for (const auto& p : out) result.emplace_back(p.x, p.y);
  return result;
}

}  // namespace dockring
