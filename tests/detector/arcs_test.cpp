#include <catch2/catch.hpp>

#include <random>

#include "detector/arcs.h"
#include "tests/test_scenes.h"

using dockring::ArcQuadrant;
using dockring::Ellipse;
using dockring::Polarity;

namespace {

// The quarter a point of the ellipse lies on, from the outward normal's signs (as in arcs.h).
ArcQuadrant trueQuarter(const Ellipse& e, const Eigen::Vector2d& p) {
  // Outward normal at the point: gradient of the implicit function.
  const double ca = std::cos(e.angleRad), sa = std::sin(e.angleRad);
  const double dx = p.x() - e.x, dy = p.y() - e.y;
  const double u = ca * dx + sa * dy, v = -sa * dx + ca * dy;
  const double nu = u / (e.a * e.a), nv = v / (e.b * e.b);
  const double nx = nu * ca - nv * sa, ny = nu * sa + nv * ca;
  return static_cast<ArcQuadrant>(dockring::gradientQuadrant(nx > 0 ? 1 : -1, ny > 0 ? 1 : -1));
}

}  // namespace

TEST_CASE("eq. 1: gradient quadrants by the signs of dx and dy") {
  CHECK(dockring::gradientQuadrant(3, 2) == 0);
  CHECK(dockring::gradientQuadrant(-3, 2) == 1);
  CHECK(dockring::gradientQuadrant(-3, -2) == 2);
  CHECK(dockring::gradientQuadrant(3, -2) == 3);
  CHECK(dockring::gradientQuadrant(0, 5) == -1);
  CHECK(dockring::gradientQuadrant(5, 0) == -1);
}

TEST_CASE("eq. 2: sagitta sign is positive for an arc bulging down (y grows down)") {
  const std::vector<cv::Point> down = {{0, 0}, {5, 3}, {10, 0}};
  const std::vector<cv::Point> up = {{0, 0}, {5, -3}, {10, 0}};
  int far = -1;
  CHECK(dockring::signedSagitta(down, 0, 3, &far) == Approx(3));
  CHECK(far == 1);
  CHECK(dockring::signedSagitta(up, 0, 3, nullptr) == Approx(-3));
}

TEST_CASE("eq. 3: class and polarity from gradient quadrant and convexity") {
  ArcQuadrant q;
  Polarity p;
  dockring::classifyArc(0, +1, &q, &p);  // (+,+) gradient, bulging down: dark-inside I
  CHECK((q == ArcQuadrant::I && p == Polarity::DarkInside));
  dockring::classifyArc(3, -1, &q, &p);  // (+,-) bulging up: dark-inside IV
  CHECK((q == ArcQuadrant::IV && p == Polarity::DarkInside));
  dockring::classifyArc(2, +1, &q, &p);  // (-,-) bulging down: bright inside, bottom-right
  CHECK((q == ArcQuadrant::I && p == Polarity::BrightInside));
  dockring::classifyArc(1, -1, &q, &p);  // (-,+) bulging up: bright inside, top-right
  CHECK((q == ArcQuadrant::IV && p == Polarity::BrightInside));
}

TEST_CASE("arcs of drawn ellipses carry the class of the quarter they lie on") {
  std::mt19937 rng(11);
  const cv::Size size(400, 300);
  for (int i = 0; i < 40; ++i) {
    const Ellipse e = dockring::test::randomEllipse(rng, size, 12, 130, 0.3);
    const bool dark = i % 2 == 0;
    const cv::Mat img = dockring::test::ellipseImage(size, e, dark ? 40 : 200, dark ? 200 : 40);
    const auto x = dockring::test::edgesAndArcs(img);
    INFO("ellipse " << i << ": " << e.x << "," << e.y << " a " << e.a << " b " << e.b);
    int seen[4] = {0, 0, 0, 0};
    for (const auto& arc : x.arcs.arcs) {
      CHECK(arc.polarity == (dark ? Polarity::DarkInside : Polarity::BrightInside));
      CHECK(trueQuarter(e, arc.mid) == arc.quadrant);
      CHECK(arc.left.x() <= arc.right.x());
      ++seen[static_cast<int>(arc.quadrant)];
    }
    for (int q = 0; q < 4; ++q) CHECK(seen[q] >= 1);
  }
}

TEST_CASE("end normals point outward for both polarities") {
  const Ellipse e{200, 150, 90, 60, 0.3};
  for (bool dark : {true, false}) {
    const auto x = dockring::test::edgesAndArcs(
        dockring::test::ellipseImage({400, 300}, e, dark ? 30 : 220, dark ? 220 : 30));
    REQUIRE(!x.arcs.arcs.empty());
    for (const auto& arc : x.arcs.arcs) {
      const Eigen::Vector2d c(e.x, e.y);
      CHECK(arc.normalLeft.dot(arc.left - c) > 0);
      CHECK(arc.normalRight.dot(arc.right - c) > 0);
    }
  }
}

TEST_CASE("straight edges and corners give no arcs") {
  cv::Mat img(300, 400, CV_8UC1, cv::Scalar(40));
  cv::rectangle(img, {50, 60}, {300, 240}, cv::Scalar(200), cv::FILLED);
  const std::vector<cv::Point> triangle = {{320, 40}, {390, 260}, {250, 200}};
  cv::fillConvexPoly(img, triangle, cv::Scalar(220), cv::LINE_AA);
  const auto x = dockring::test::edgesAndArcs(img);
  const dockring::ArcOptions o;
  for (const auto& arc : x.arcs.arcs) {
    // Whatever survives is a short piece at a corner, never one of the long straight edges.
    CHECK(arc.size() < 100);
    CHECK(arc.sagitta >= o.straightRelative * (arc.right - arc.left).norm());
  }
}

TEST_CASE("arcs shorter than T_p are dropped") {
  const auto x = dockring::test::edgesAndArcs(
      dockring::test::ellipseImage({100, 100}, {50, 50, 3, 3, 0}, 30, 220));
  CHECK(x.arcs.arcs.empty());
}

TEST_CASE("ArcOptions::Check names the bad field") {
  dockring::ArcOptions o;
  CHECK(o.Check().empty());
  o.minLength = 1;
  CHECK(o.Check().find("arcs.min_length") != std::string::npos);
}

TEST_CASE("copyArcsShifted moves every point, box and end of the arcs by the offset") {
  dockring::ArcSet from;
  from.points = {{1, 2}, {3, 4}, {5, 6}};
  dockring::Arc arc;
  arc.begin = 0;
  arc.end = 3;
  arc.minX = 1, arc.maxX = 5, arc.minY = 2, arc.maxY = 6;
  arc.left = {1, 2}, arc.right = {5, 6}, arc.mid = {3, 4};
  arc.normalLeft = arc.normalRight = Eigen::Vector2d::Zero();
  from.arcs = {arc};
  dockring::ArcSet to;
  dockring::copyArcsShifted(from, {10, -1}, &to);
  REQUIRE(to.points.size() == 3);
  CHECK(to.points[1] == cv::Point(13, 3));
  REQUIRE(to.arcs.size() == 1);
  CHECK(to.arcs[0].minX == 11);
  CHECK(to.arcs[0].maxY == 5);
  CHECK(to.arcs[0].left.x() == 11);
  CHECK(to.arcs[0].mid.y() == 3);
  CHECK(to.arcs[0].size() == 3);
  dockring::copyArcsShifted(from, {}, &to);
  CHECK(to.points == from.points);
  CHECK(to.arcs[0].right == from.arcs[0].right);
}

TEST_CASE("takeArcsOfPolarity leaves each polarity's arcs as extracting it alone would") {
  // A dark hatch and a bright disk beside it, over noise: arcs of both polarities, interleaved.
  cv::Mat img = dockring::test::ellipseImage({320, 240}, {100, 120, 60, 45, 0.4}, 40, 170);
  dockring::test::fillEllipse(img, {240, 110, 40, 30, 1.1}, 240);
  dockring::test::addNoise(img, 4, 7);
  dockring::EdgeMap edges;
  dockring::detectEdges(img, {}, &edges);
  dockring::ArcSet both, dark, bright, taken;
  dockring::extractArcs(edges, {}, &both);
  dockring::ArcOptions darkOnly, brightOnly;
  darkOnly.keepBrightInside = false;
  brightOnly.keepDarkInside = false;
  dockring::extractArcs(edges, darkOnly, &dark);
  dockring::extractArcs(edges, brightOnly, &bright);
  REQUIRE(dark.arcs.size() >= 4);
  REQUIRE(bright.arcs.size() >= 4);
  taken.points = {{9, 9}};  // emptied first
  dockring::takeArcsOfPolarity(Polarity::BrightInside, &both, &taken);
  auto same = [](const dockring::ArcSet& x, const dockring::ArcSet& y) {
    if (x.arcs.size() != y.arcs.size() || x.points != y.points) return false;
    for (size_t k = 0; k < x.arcs.size(); ++k) {
      const dockring::Arc &a = x.arcs[k], &b = y.arcs[k];
      if (a.begin != b.begin || a.end != b.end || a.quadrant != b.quadrant ||
          a.polarity != b.polarity || a.left != b.left || a.normalRight != b.normalRight) {
        return false;
      }
    }
    return true;
  };
  CHECK(same(both, dark));
  CHECK(same(taken, bright));
}
