#include "bench/peer_ring.h"

#include <cmath>

#ifdef DOCKRING_HAVE_XIMGPROC
#include <opencv2/ximgproc/edge_drawing.hpp>
#endif

namespace dockring {

std::vector<Ellipse> edCirclesEllipses(const cv::Mat& gray) {
  std::vector<Ellipse> out;
#ifdef DOCKRING_HAVE_XIMGPROC
  cv::Ptr<cv::ximgproc::EdgeDrawing> ed = cv::ximgproc::createEdgeDrawing();
  std::vector<cv::Vec6d> found;
  ed->detectEdges(gray);
  ed->detectEllipses(found);
  // Each Vec6d is (x, y, r, a, b, angle in degrees): a circle has its radius in r and zero
  // axes, an ellipse zero r and its semi-axes (OpenCV's edge_drawing sample draws them so).
  for (const cv::Vec6d& v : found) {
    const Ellipse e{v[0], v[1], v[2] + v[3], v[2] + v[4], v[5] * M_PI / 180.0};
    if (isProperEllipse(e)) out.push_back(canonicalEllipse(e));
  }
#else
  (void)gray;
#endif
  return out;
}

namespace {

double meanAt(const cv::Mat& gray, const Ellipse& e, double scale) {
  Ellipse s = e;
  s.a *= scale;
  s.b *= scale;
  double sum = 0;
  int count = 0;
  for (int k = 0; k < 64; ++k) {
    const Eigen::Vector2d p = ellipsePoint(s, 2 * M_PI * k / 64);
    const int x = cvRound(p.x()), y = cvRound(p.y());
    if (x < 0 || y < 0 || x >= gray.cols || y >= gray.rows) continue;
    sum += gray.at<uchar>(y, x);
    ++count;
  }
  return count ? sum / count : 0.0;
}

}  // namespace

bool darkInside(const cv::Mat& gray, const Ellipse& e, double margin) {
  return meanAt(gray, e, 0.85) + margin < meanAt(gray, e, 1.15);
}

std::optional<Ellipse> edCirclesRing(const cv::Mat& gray) {
  std::optional<Ellipse> ring;
  for (const Ellipse& e : edCirclesEllipses(gray)) {
    if (!darkInside(gray, e)) continue;
    if (!ring || e.a * e.b > ring->a * ring->b) ring = e;
  }
  return ring;
}

}  // namespace dockring
