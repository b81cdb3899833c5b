#include "detector/grey_samples.h"

#include <algorithm>
#include <cmath>

#include "detector/ellipse_geometry.h"

namespace dockring {

namespace {

// The greys of `gray` at points first..first+count-1 of `n` equally spaced around `e` scaled by
// `scale`, those on the frame, into `values`; returns how many.
int greysAround(const cv::Mat& gray, const Ellipse& e, double scale, int n, int first, int count,
                int* values) {
  Ellipse s = e;
  s.a *= scale;
  s.b *= scale;
  int found = 0;
  for (int k = first; k < first + count; ++k) {
    const Eigen::Vector2d p = ellipsePoint(s, 2 * M_PI * k / n);
    const int x = cvRound(p.x()), y = cvRound(p.y());
    if (x < 0 || y < 0 || x >= gray.cols || y >= gray.rows) continue;
    values[found++] = gray.ptr<uchar>(y)[x];
  }
  return found;
}

int median(int* values, int n) {
  std::nth_element(values, values + n / 2, values + n);
  return values[n / 2];
}

}  // namespace

double meanGreyAt(const cv::Mat& gray, const Ellipse& e, double scale) {
  int values[32];
  const int n = greysAround(gray, e, scale, 32, 0, 32, values);
  if (n == 0) return -1.0;
  double sum = 0;
  for (int i = 0; i < n; ++i) sum += values[i];
  return sum / n;
}

double medianGreyAt(const cv::Mat& gray, const Ellipse& e, double scale) {
  int values[32];
  const int n = greysAround(gray, e, scale, 32, 0, 32, values);
  return n == 0 ? -1.0 : median(values, n);
}

std::array<double, kGreySectors> sectorMedianGreys(const cv::Mat& gray, const Ellipse& e,
                                                   double scale) {
  constexpr int kPerSector = 8;
  std::array<double, kGreySectors> medians;
  for (int sector = 0; sector < kGreySectors; ++sector) {
    int values[kPerSector];
    const int n = greysAround(gray, e, scale, kGreySectors * kPerSector, sector * kPerSector,
                              kPerSector, values);
    medians[sector] = n == 0 ? -1.0 : median(values, n);
  }
  return medians;
}

}  // namespace dockring
