#include <catch2/catch.hpp>

#include "detector/validation.h"
#include "tests/test_scenes.h"

using dockring::Ellipse;

namespace {
std::vector<cv::Point> ellipsePixels(const Ellipse& e) {
  std::vector<cv::Point> pts;
  for (int k = 0; k < 400; ++k) {
    const Eigen::Vector2d p = dockring::ellipsePoint(e, 2 * M_PI * k / 400);
    pts.emplace_back(int(std::lround(p.x())), int(std::lround(p.y())));
  }
  return pts;
}
}  // namespace

TEST_CASE("eq. 12: points of the ellipse score 1, points of another ellipse score low") {
  const Ellipse e{200, 150, 80, 50, 0.4};
  const auto pts = ellipsePixels(e);
  CHECK(dockring::arcScore(pts, {{0, 400}}, e, 2.0) == Approx(1.0));
  const Ellipse bigger{200, 150, 90, 60, 0.4};
  CHECK(dockring::arcScore(pts, {{0, 400}}, bigger, 2.0) < 0.1);
}

TEST_CASE("a bridge's short arc off the ellipse fails the per-arc score that eq. 12 passes") {
  // Two long arcs of one ellipse (quarters of 100 points each) and a short arc of 30 points of
  // a neighbouring object: eq. 12 over all 230 points is 200 / 230, above T_s = 0.8.
  const Ellipse e{200, 150, 80, 50, 0.4}, neighbour{330, 170, 40, 30, 0};
  std::vector<cv::Point> pts = ellipsePixels(e);  // 400 points around e
  const std::vector<cv::Point> other = ellipsePixels(neighbour);
  pts.insert(pts.end(), other.begin(), other.begin() + 30);
  const std::vector<std::pair<int, int>> bridge = {{0, 100}, {100, 200}, {400, 430}};
  double worst = -1;
  CHECK(dockring::arcScore(pts, bridge, e, 2.0, &worst) > 0.8);
  CHECK(worst < 0.1);
  // Three arcs of the ellipse itself: each scores 1.
  dockring::arcScore(pts, {{0, 100}, {100, 200}, {250, 280}}, e, 2.0, &worst);
  CHECK(worst == Approx(1.0));
  dockring::arcScore(pts, {}, e, 2.0, &worst);
  CHECK(worst == 0.0);
}

TEST_CASE("a perfect drawn ellipse has perimeter support near 1; a shifted one does not") {
  const Ellipse e{200, 150, 80, 50, 0.4};
  const cv::Mat img = dockring::test::ellipseImage({400, 300}, e, 40, 200);
  dockring::EdgeMap map;
  dockring::detectEdges(img, {}, &map);
  const dockring::ValidationOptions o;
  const auto s = dockring::perimeterSupport(map, e, dockring::Polarity::DarkInside, o);
  CHECK(s.support > 0.95);
  CHECK(s.insideShare == Approx(1.0));
  // Wrong polarity: gradients point the other way.
  CHECK(dockring::perimeterSupport(map, e, dockring::Polarity::BrightInside, o).support < 0.05);
  Ellipse shifted = e;
  shifted.x += 6;
  CHECK(dockring::perimeterSupport(map, shifted, dockring::Polarity::DarkInside, o).support < 0.4);
}

TEST_CASE("an ellipse half outside the frame reports its inside share") {
  const Ellipse e{0, 150, 60, 60, 0};
  const cv::Mat img = dockring::test::ellipseImage({400, 300}, e, 40, 200);
  dockring::EdgeMap map;
  dockring::detectEdges(img, {}, &map);
  const auto s = dockring::perimeterSupport(map, e, dockring::Polarity::DarkInside, {});
  CHECK(s.insideShare == Approx(0.5).margin(0.03));
}
