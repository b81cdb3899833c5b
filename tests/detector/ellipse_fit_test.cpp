#include <catch2/catch.hpp>

#include <random>

#include "detector/ellipse_fit.h"

using dockring::Ellipse;

namespace {
std::vector<Eigen::Vector2d> samplePoints(const Ellipse& e, double t0, double t1, int n) {
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < n; ++i)
    pts.push_back(dockring::ellipsePoint(e, t0 + (t1 - t0) * i / (n - 1)));
  return pts;
}
}  // namespace

TEST_CASE("the direct fit recovers exact points of random ellipses to 1e-6") {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 300; ++i) {
    const Ellipse want = dockring::canonicalEllipse(
        {2000 * u(rng), 2000 * u(rng), 4 + 400 * u(rng), 4 + 100 * u(rng), M_PI * u(rng)});
    // Three quarters of the ellipse, as a triplet of arcs gives.
    const auto pts = samplePoints(want, 0.3, 0.3 + 1.5 * M_PI, 60);
    Ellipse got;
    REQUIRE(dockring::fitEllipseDirect(pts, &got));
    CHECK(got.x == Approx(want.x).margin(1e-6));
    CHECK(got.y == Approx(want.y).margin(1e-6));
    CHECK(got.a == Approx(want.a).margin(1e-6));
    CHECK(got.b == Approx(want.b).margin(1e-6));
    if (want.a - want.b > 1e-3) {
      const double d = std::abs(got.angleRad - want.angleRad);
      CHECK(std::min(d, M_PI - d) < 1e-6);
    }
  }
}

TEST_CASE("the direct fit of a circle gives equal axes") {
  Ellipse got;
  REQUIRE(dockring::fitEllipseDirect(samplePoints({50, 60, 20, 20, 0}, 0, 6, 40), &got));
  CHECK(got.a == Approx(20).margin(1e-6));
  CHECK(got.b == Approx(20).margin(1e-6));
}

TEST_CASE("with 0.5 px noise on three quarters the fit is within 1 px and 3 degrees") {
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.5);
  const Ellipse want{320, 240, 100, 60, 0.6};
  auto pts = samplePoints(want, 0, 1.5 * M_PI, 300);
  for (auto& p : pts) p += Eigen::Vector2d(noise(rng), noise(rng));
  Ellipse got;
  REQUIRE(dockring::fitEllipseDirect(pts, &got));
  CHECK(std::hypot(got.x - want.x, got.y - want.y) < 1.0);
  CHECK(std::abs(got.a - want.a) < 1.0);
  CHECK(std::abs(got.b - want.b) < 1.0);
  CHECK(std::abs(got.angleRad - want.angleRad) < 3 * M_PI / 180);
}

TEST_CASE("the fit refuses too few points and collinear points") {
  Ellipse got;
  CHECK_FALSE(dockring::fitEllipseDirect(samplePoints({0, 0, 10, 5, 0}, 0, 3, 5), &got));
  std::vector<Eigen::Vector2d> line;
  for (int i = 0; i < 20; ++i) line.push_back({double(i), 2.0 * i + 1});
  CHECK_FALSE(dockring::fitEllipseDirect(line, &got));
}

TEST_CASE("the fit over pixel ranges equals the fit over the same points") {
  const Ellipse want{100, 80, 40, 25, 1.1};
  std::vector<cv::Point> pixels;
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector2d p = dockring::ellipsePoint(want, 0.1 * i);
    pixels.emplace_back(int(std::lround(p.x())), int(std::lround(p.y())));
    pts.emplace_back(pixels.back().x, pixels.back().y);
  }
  Ellipse a, b;
  REQUIRE(dockring::fitEllipseDirect(pixels, {{0, 20}, {20, 50}}, &a));
  REQUIRE(dockring::fitEllipseDirect(pts, &b));
  CHECK(a.x == Approx(b.x));
  CHECK(a.b == Approx(b.b));
  CHECK(std::hypot(a.x - want.x, a.y - want.y) < 0.5);
}
