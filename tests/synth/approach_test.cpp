#include <catch2/catch.hpp>

#include <Eigen/Core>

#include "synth/approach.h"

namespace {
Eigen::Vector2d project(const Eigen::Matrix3d& h, double u, double v) {
  const Eigen::Vector3d p = h * Eigen::Vector3d(u, v, 1);
  return p.head<2>() / p.z();
}
}  // namespace

TEST_CASE("the image of the circle is the ellipse through the projected circle points") {
  dockring::ApproachOptions o;
  o.frames = 40;
  o.seed = 5;
  for (const auto& pose : dockring::planApproach(o)) {
    const auto e = dockring::imageOfCircle(pose, o.ringRadius, o.width, o.height);
    REQUIRE(e.has_value());
    const Eigen::Matrix3d h = dockring::planeToImage(pose, o.width, o.height);
    for (double t = 0; t < 6.28; t += 0.2) {
      const Eigen::Vector2d p = project(h, o.ringRadius * std::cos(t), o.ringRadius * std::sin(t));
      CHECK(dockring::rayDistance(*e, p) == Approx(0).margin(1e-6 * e->a));
    }
  }
}

TEST_CASE("the approach runs from a 15 px ring to one filling most of the frame") {
  dockring::ApproachOptions o;
  o.frames = 50;
  const auto poses = dockring::planApproach(o);
  const auto first = dockring::imageOfCircle(poses.front(), o.ringRadius, o.width, o.height);
  const auto last = dockring::imageOfCircle(poses.back(), o.ringRadius, o.width, o.height);
  CHECK(2 * first->a == Approx(o.farDiameterPx).epsilon(0.15));
  CHECK(2 * last->a == Approx(o.nearFill * o.height).epsilon(0.15));
  for (const auto& p : poses) {
    CHECK(p.tiltDeg <= o.maxTiltDeg + 1e-9);
    CHECK(p.axisU.dot(p.axisV) == Approx(0).margin(1e-12));
  }
}

TEST_CASE("negatives are spread over the sequence and deterministic per seed") {
  dockring::ApproachOptions o;
  o.frames = 60;
  o.negatives = 10;
  const auto a = dockring::planApproach(o), b = dockring::planApproach(o);
  int negatives = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    negatives += a[i].ringVisible ? 0 : 1;
    CHECK(a[i].centre == b[i].centre);
  }
  CHECK(negatives == 10);
  o.seed = 2;
  CHECK(dockring::planApproach(o)[5].centre != a[5].centre);
}

TEST_CASE("a jolt moves the ring by its apparent radius for one frame, in the frame") {
  dockring::ApproachOptions o;
  o.frames = 40;
  const auto steady = dockring::planApproach(o);
  o.joltEvery = 5;
  const auto jolted = dockring::planApproach(o);
  for (int i = 0; i < o.frames; ++i) {
    if (i % 5 != 4) {
      CHECK(jolted[i].centre == steady[i].centre);
      continue;
    }
    const Eigen::Vector3d from = steady[i].centre, to = jolted[i].centre;
    CHECK(to.z() == from.z());
    // The centre's image moves by f r / z: the ring's own apparent radius.
    const double moved = steady[i].focalPx * (to - from).head<2>().norm() / from.z();
    CHECK(moved == Approx(steady[i].focalPx * o.ringRadius / from.z()).epsilon(1e-9));
    // ... and stays well inside the frame.
    const double x = steady[i].focalPx * to.x() / to.z() + (o.width - 1) / 2.0;
    const double y = steady[i].focalPx * to.y() / to.z() + (o.height - 1) / 2.0;
    CHECK(x > 0.1 * o.width);
    CHECK(x < 0.9 * o.width);
    CHECK(y > 0.1 * o.height);
    CHECK(y < 0.9 * o.height);
  }
}
