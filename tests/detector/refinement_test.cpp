#include <catch2/catch.hpp>

#include "detector/refinement.h"
#include "tests/test_scenes.h"

TEST_CASE("sub-pixel edges of a blurred disk lie within 0.3 px of the true circle") {
  const dockring::Ellipse e{100.3, 80.6, 40.4, 40.4, 0};
  cv::Mat img = dockring::test::ellipseImage({200, 160}, e, 40, 200);
  dockring::EdgeMap map;
  dockring::detectEdges(img, {}, &map);
  double worstInteger = 0, worstSub = 0;
  for (int y = 0; y < img.rows; ++y) {
    for (int x = 0; x < img.cols; ++x) {
      if (!map.edges.at<uchar>(y, x)) continue;
      const Eigen::Vector2d p = dockring::subpixelEdge(map, x, y);
      worstSub = std::max(worstSub, std::abs(std::hypot(p.x() - e.x, p.y() - e.y) - e.a));
      worstInteger = std::max(worstInteger, std::abs(std::hypot(x - e.x, y - e.y) - e.a));
    }
  }
  CHECK(worstSub < 0.3);
  CHECK(worstSub < worstInteger);
}

TEST_CASE("refinement moves a rough fit onto the drawn ellipse") {
  const dockring::Ellipse truth{160, 120, 70, 45, 0.6};
  const cv::Mat img = dockring::test::ellipseImage({320, 240}, truth, 30, 210);
  dockring::EdgeMap map;
  dockring::detectEdges(img, {}, &map);
  dockring::DetectedEllipse d;
  d.ellipse = truth;
  d.ellipse.x += 0.8;
  d.ellipse.a -= 0.7;
  d.arcScore = 1.0;
  const dockring::ValidationOptions v;
  d.support = dockring::perimeterSupport(map, d.ellipse, d.polarity, v).support;
  std::vector<Eigen::Vector2d> scratch;
  dockring::refineEllipse(map, v, {}, &scratch, &d);
  CHECK(std::hypot(d.ellipse.x - truth.x, d.ellipse.y - truth.y) < 0.2);
  CHECK(std::abs(d.ellipse.a - truth.a) < 0.3);
  CHECK(std::abs(d.ellipse.b - truth.b) < 0.3);
}

TEST_CASE(
    "the fit to a rough ellipse's support lands on the drawn one; nothing to back it, no fit") {
  const dockring::Ellipse truth{150, 110, 60, 38, -0.4};
  const cv::Mat img = dockring::test::ellipseImage({300, 220}, truth, 40, 200);
  dockring::EdgeMap map;
  dockring::detectEdges(img, {}, &map);
  dockring::Ellipse rough = truth;
  rough.y -= 1.0;
  rough.b += 0.8;
  const dockring::ValidationOptions v;
  std::vector<Eigen::Vector2d> scratch;
  REQUIRE(dockring::fitToSupport(map, rough, dockring::Polarity::DarkInside, v, &scratch, &rough));
  CHECK(scratch.size() > 100);
  CHECK(std::hypot(rough.x - truth.x, rough.y - truth.y) < 0.2);
  CHECK(std::abs(rough.b - truth.b) < 0.3);
  // The other polarity backs none of it.
  dockring::Ellipse none = truth;
  CHECK_FALSE(
      dockring::fitToSupport(map, truth, dockring::Polarity::BrightInside, v, &scratch, &none));
  CHECK(none.x == truth.x);  // left as it was
}
