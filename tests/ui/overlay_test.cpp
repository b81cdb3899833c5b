#include "ui/overlay.h"

#include <catch2/catch.hpp>

namespace {

int magentaNear(const cv::Mat& frame, cv::Point at, int radius) {
  int n = 0;
  for (int y = at.y - radius; y <= at.y + radius; ++y) {
    for (int x = at.x - radius; x <= at.x + radius; ++x) {
      const cv::Vec3b c = frame.at<cv::Vec3b>(y, x);
      n += c[0] > 150 && c[1] < 100 && c[2] > 150;
    }
  }
  return n;
}

}  // namespace

TEST_CASE("the pose marks are the ring centre's cross and the normal's arrow") {
  cv::Mat frame(240, 320, CV_8UC3, cv::Scalar(30, 30, 30));
  dockring::drawPoseMarks({{100, 120}, {160, 150}}, &frame);
  CHECK(magentaNear(frame, {100, 120}, 3) > 5);  // the cross
  CHECK(magentaNear(frame, {130, 135}, 2) > 0);  // along the arrow
  CHECK(magentaNear(frame, {160, 150}, 3) > 2);  // its head
  CHECK(magentaNear(frame, {250, 60}, 10) == 0);
}

TEST_CASE("the chosen arcs are drawn in their quarter's colour just outside the ellipse") {
  cv::Mat frame(240, 320, CV_8UC3, cv::Scalar(30, 30, 30));
  const dockring::Ellipse e{160, 120, 60, 40, 0.0};
  dockring::ArcSet arcs;
  dockring::Detection d;
  dockring::DetectedEllipse found;
  found.ellipse = e;
  // Four arcs on the ellipse, one a quarter, as the search along the normals reports them.
  for (int q = 0; q < 4; ++q) {
    dockring::Arc arc;
    arc.left = arc.right = arc.mid = Eigen::Vector2d::Zero();
    arc.normalLeft = arc.normalRight = Eigen::Vector2d::Zero();
    arc.begin = static_cast<int>(arcs.points.size());
    for (int k = 0; k < 200; ++k) {  // dense, as an arc's pixels are
      const double t = (q + 0.1 + 0.8 * k / 199.0) * M_PI / 2;
      arcs.points.emplace_back(cvRound(e.x + e.a * std::cos(t)), cvRound(e.y + e.b * std::sin(t)));
    }
    arc.end = static_cast<int>(arcs.points.size());
    arc.quadrant = static_cast<dockring::ArcQuadrant>(q);
    arcs.arcs.push_back(arc);
    found.arcs[q] = q;
  }
  found.arcCount = 4;
  d.ellipses = {found};
  dockring::OverlayLayers layers;
  layers.hud = false;
  dockring::drawOverlay(d, arcs, layers, {}, &frame);
  for (int q = 0; q < 4; ++q) {
    const cv::Scalar c = dockring::quadrantColour(static_cast<dockring::ArcQuadrant>(q));
    const double t = (q + 0.5) * M_PI / 2;
    const cv::Point2d onEllipse(e.x + e.a * std::cos(t), e.y + e.b * std::sin(t));
    const cv::Point2d out = onEllipse - cv::Point2d(e.x, e.y);
    int coloured = 0, green = 0;
    for (double gap = 1; gap <= 5; gap += 0.5) {
      const cv::Point p = onEllipse + out * (gap / std::hypot(out.x, out.y));
      const cv::Vec3b px = frame.at<cv::Vec3b>(p);
      coloured += px == cv::Vec3b(c[0], c[1], c[2]);
    }
    // The ellipse's own line is still there, on the ellipse.
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const cv::Vec3b px = frame.at<cv::Vec3b>(cv::Point(onEllipse) + cv::Point(dx, dy));
        green += px[1] > 150 && px[0] < 100 && px[2] < 100;  // antialiased green
      }
    }
    INFO("quarter " << q + 1);
    CHECK(coloured >= 2);
    CHECK(green >= 1);
  }
}
