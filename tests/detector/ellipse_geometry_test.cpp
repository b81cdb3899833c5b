#include <catch2/catch.hpp>

#include <random>

#include "detector/ellipse_geometry.h"

using dockring::Ellipse;

namespace {
void checkSame(const Ellipse& got, const Ellipse& want, double tol) {
  CHECK(got.x == Approx(want.x).margin(tol));
  CHECK(got.y == Approx(want.y).margin(tol));
  CHECK(got.a == Approx(want.a).margin(tol));
  CHECK(got.b == Approx(want.b).margin(tol));
  if (want.a - want.b > 1e-3) {
    const double d = std::fmod(std::abs(got.angleRad - want.angleRad), M_PI);
    CHECK(std::min(d, M_PI - d) < tol);
  }
}
}  // namespace

TEST_CASE("canonicalEllipse makes a >= b and puts the angle in 0..pi") {
  const Ellipse e = dockring::canonicalEllipse({10, 20, 3, 7, -0.25});
  CHECK(e.a == 7);
  CHECK(e.b == 3);
  CHECK(e.angleRad == Approx(M_PI / 2 - 0.25));
}

TEST_CASE("conic round trip recovers random ellipses, circles and axis-aligned ones") {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Ellipse> cases = {{100, 50, 30, 30, 0},        // circle: angle undefined
                                {10, 20, 40, 10, 0},         // axis-aligned, B = 0
                                {10, 20, 40, 10, M_PI / 2},  // axis-aligned, swapped
                                {-5, 7, 12, 11.99, 1.0}};
  for (int i = 0; i < 200; ++i) {
    cases.push_back(dockring::canonicalEllipse(
        {1000 * u(rng), 1000 * u(rng), 5 + 300 * u(rng), 5 + 100 * u(rng), M_PI * u(rng)}));
  }
  for (const Ellipse& want : cases) {
    Ellipse got;
    REQUIRE(dockring::conicToEllipse(dockring::ellipseToConic(want), &got));
    checkSame(got, dockring::canonicalEllipse(want), 1e-6);
  }
}

TEST_CASE("conicToEllipse rejects hyperbolas, parabolas and empty conics") {
  Ellipse e;
  dockring::Conic hyperbola, parabola, imaginary;
  hyperbola << 1, 0, -1, 0, 0, -1;
  parabola << 1, 0, 0, 0, -1, 0;
  imaginary << 1, 0, 1, 0, 0, 1;  // x^2 + y^2 = -1
  CHECK_FALSE(dockring::conicToEllipse(hyperbola, &e));
  CHECK_FALSE(dockring::conicToEllipse(parabola, &e));
  CHECK_FALSE(dockring::conicToEllipse(imaginary, &e));
}

TEST_CASE("points of the ellipse lie on its conic and at ray distance zero") {
  const Ellipse e{40, 30, 25, 10, 0.7};
  const dockring::Conic k = dockring::ellipseToConic(e);
  for (double t = 0; t < 6.28; t += 0.1) {
    const Eigen::Vector2d p = dockring::ellipsePoint(e, t);
    const double v = k[0] * p.x() * p.x() + k[1] * p.x() * p.y() + k[2] * p.y() * p.y() +
                     k[3] * p.x() + k[4] * p.y() + k[5];
    CHECK(v == Approx(0).margin(1e-9));
    CHECK(dockring::rayDistance(e, p) == Approx(0).margin(1e-9));
  }
}

TEST_CASE("ray distance is signed: positive inside, negative outside") {
  const Ellipse e{0, 0, 20, 10, 0};
  CHECK(dockring::rayDistance(e, {15, 0}) == Approx(5));
  CHECK(dockring::rayDistance(e, {0, -13}) == Approx(-3));
  // On the diagonal ray the ellipse is hit at t (1, 1) with t^2 (1/400 + 1/100) = 1.
  const double t = 1.0 / std::sqrt(1.0 / 400 + 1.0 / 100);
  CHECK(dockring::rayDistance(e, {1, 1}) == Approx((t - 1) * std::sqrt(2.0)));
}

TEST_CASE("the outward normal is perpendicular to the tangent and points away") {
  const Ellipse e{5, 5, 30, 12, 0.4};
  for (double t = 0; t < 6.28; t += 0.3) {
    const Eigen::Vector2d tangent =
        dockring::ellipsePoint(e, t + 1e-6) - dockring::ellipsePoint(e, t - 1e-6);
    const Eigen::Vector2d n = dockring::ellipseNormal(e, t);
    CHECK(std::abs(n.dot(tangent.normalized())) < 1e-6);
    CHECK(n.dot(dockring::ellipsePoint(e, t) - Eigen::Vector2d(e.x, e.y)) > 0);
  }
}

TEST_CASE("perimeter matches a fine polygon") {
  const Ellipse e{0, 0, 50, 20, 0.3};
  const auto poly = dockring::ellipsePolygon(e, 20000);
  double len = 0;
  for (size_t i = 0; i < poly.size(); ++i) len += (poly[(i + 1) % poly.size()] - poly[i]).norm();
  CHECK(dockring::ellipsePerimeter(e) == Approx(len).epsilon(1e-6));
}

TEST_CASE("perimeterOffset: centre shift, axis changes and a turn swept by the elongation") {
  const Ellipse e{100, 80, 50, 20, 0.3};
  CHECK(dockring::perimeterOffset(e, e) == 0);
  CHECK(dockring::perimeterOffset(e, {103, 84, 50, 20, 0.3}) == Approx(5));
  CHECK(dockring::perimeterOffset(e, {100, 80, 51, 19.5, 0.3}) == Approx(1.5));
  CHECK(dockring::perimeterOffset(e, {100, 80, 50, 20, 0.4}) == Approx(3));
  // A half turn is the same ellipse; angles either side of it are close.
  CHECK(dockring::perimeterOffset(e, {100, 80, 50, 20, 0.3 + M_PI}) == Approx(0).margin(1e-9));
  CHECK(dockring::perimeterOffset({0, 0, 50, 20, 0.05}, {0, 0, 50, 20, M_PI - 0.05}) == Approx(3));
  // A circle turned is the same circle.
  CHECK(dockring::perimeterOffset({0, 0, 20, 20, 0.1}, {0, 0, 20, 20, 1.4}) == 0);
}

TEST_CASE("IoU: identical is 1, disjoint 0, and two circles match the lens area") {
  const Ellipse c1{0, 0, 10, 10, 0};
  CHECK(dockring::ellipseIoU(c1, c1) == Approx(1.0).epsilon(1e-5));
  CHECK(dockring::ellipseIoU(c1, {30, 0, 10, 10, 0}) == 0.0);
  // Two radius-10 circles 10 apart: lens area 2 r^2 acos(d / 2r) - (d / 2) sqrt(4r^2 - d^2).
  const double r = 10, d = 10;
  const double lens = 2 * r * r * std::acos(d / (2 * r)) - d / 2 * std::sqrt(4 * r * r - d * d);
  const double want = lens / (2 * M_PI * r * r - lens);
  CHECK(dockring::ellipseIoU(c1, {10, 0, 10, 10, 0}) == Approx(want).epsilon(1e-4));
  // A scaled copy: IoU = (b1 / b2)^2 exactly.
  CHECK(dockring::ellipseIoU({3, 4, 20, 10, 0.5}, {3, 4, 18, 9, 0.5}) ==
        Approx(0.81).epsilon(1e-4));
}

TEST_CASE("isProperEllipse: finite numbers and positive axes") {
  CHECK(dockring::isProperEllipse(Ellipse{1, 2, 3, 1, 0.5}));
  CHECK_FALSE(dockring::isProperEllipse(Ellipse{1, 2, 0, 1, 0}));
  CHECK_FALSE(dockring::isProperEllipse(Ellipse{1, 2, 3, -1, 0}));
  CHECK_FALSE(dockring::isProperEllipse(Ellipse{NAN, 2, 3, 1, 0}));
  CHECK_FALSE(dockring::isProperEllipse(Ellipse{1, 2, INFINITY, 1, 0}));
  CHECK_FALSE(dockring::isProperEllipse(Ellipse{1, 2, 3, 1, NAN}));
}
