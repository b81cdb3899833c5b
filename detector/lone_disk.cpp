#include "detector/lone_disk.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include <Eigen/Dense>

#include "detector/grey_samples.h"

namespace dockring {

std::string LoneDiskOptions::Check() const {
  if (!(scale > 1 && scale <= 2)) return "lone_disk.scale must be in (1, 2]";
  if (!(maxUnevenness >= 0)) return "lone_disk.max_unevenness must be >= 0";
  if (!(minVisibleShare >= 0 && minVisibleShare <= 1)) {
    return "lone_disk.min_visible_share must be in [0, 1]";
  }
  return "";
}

double surroundUnevenness(const cv::Mat& gray, const Ellipse& e, double scale) {
  const std::array<double, kGreySectors> greys = sectorMedianGreys(gray, e, scale);
  // Least squares for grey = c0 + c1 cos t + c2 sin t over the sectors in the frame.
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  std::array<Eigen::Vector3d, kGreySectors> basis;
  int sectors = 0;
  for (int k = 0; k < kGreySectors; ++k) {
    const double t = 2 * M_PI * (k + 0.5) / kGreySectors;
    basis[k] = {1.0, std::cos(t), std::sin(t)};
    if (greys[k] < 0) continue;
    normal += basis[k] * basis[k].transpose();
    rhs += basis[k] * greys[k];
    ++sectors;
  }
  if (sectors < kGreySectors / 2) return 0.0;
  const Eigen::Vector3d light = normal.ldlt().solve(rhs);
  std::array<double, kGreySectors> left;
  int n = 0;
  for (int k = 0; k < kGreySectors; ++k) {
    if (greys[k] >= 0) left[n++] = std::abs(greys[k] - basis[k].dot(light));
  }
  std::partial_sort(left.begin(), left.begin() + 2, left.begin() + n, std::greater<double>());
  return left[1];
}

bool isLoneDisk(const cv::Mat& gray, const DetectedEllipse& c, const LoneDiskOptions& options) {
  if (!options.enabled || ringSigned(c) || c.visibleShare < options.minVisibleShare) {
    return false;
  }
  return surroundUnevenness(gray, c.ellipse, options.scale) > options.maxUnevenness;
}

}  // namespace dockring
