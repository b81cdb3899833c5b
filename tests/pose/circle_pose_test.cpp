#include "pose/circle_pose.h"

#include <random>

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

namespace dockring {
namespace {

Eigen::Matrix3d camera() {
  Eigen::Matrix3d k;
  k << 800, 0, 330, 0, 790, 250, 0, 0, 1;
  return k;
}

// A ring `range` metres away, off axis by up to a third of the range, tilted by `tiltDeg`.
CirclePose randomPose(std::mt19937& rng, double range, double tiltDeg) {
  std::uniform_real_distribution<double> u(-1, 1);
  const Eigen::Vector3d position =
      Eigen::Vector3d(u(rng) * range / 3, u(rng) * range / 3, range).normalized() * range;
  const Eigen::Vector3d toCamera = -position.normalized();
  const Eigen::Vector3d side = toCamera.cross(Eigen::Vector3d(u(rng), u(rng), u(rng))).normalized();
  const Eigen::Vector3d normal = Eigen::AngleAxisd(tiltDeg * M_PI / 180, side) * toCamera;
  return {position, normal};
}

}  // namespace

TEST_CASE("circlePoses recovers the true pose as one of its two solutions") {
  std::mt19937 rng(7);
  const Eigen::Matrix3d k = camera();
  for (int i = 0; i < 200; ++i) {
    const double tilt = 5 + i % 70;
    const CirclePose truth = randomPose(rng, 2 + i % 20, tilt);
    const auto image = imageOfPose(truth, 0.6, k);
    REQUIRE(image);
    const auto poses = circlePoses(*image, k, 0.6);
    REQUIRE(poses);
    int matches = 0;
    for (const CirclePose& p : *poses) {
      CHECK(p.normal.norm() == Approx(1.0));
      CHECK(p.normal.dot(p.position) < 0);
      if ((p.position - truth.position).norm() < 1e-6 * truth.position.norm() &&
          angleDegrees(p.normal, truth.normal) < 1e-4) {
        ++matches;
      }
      // Both solutions are the same ellipse in the image: that is the ambiguity.
      const auto again = imageOfPose(p, 0.6, k);
      REQUIRE(again);
      CHECK(again->x == Approx(image->x).margin(1e-6));
      CHECK(again->a == Approx(image->a).margin(1e-6));
      CHECK(again->b == Approx(image->b).margin(1e-6));
    }
    CHECK(matches == 1);
    CHECK(tiltDegrees((*poses)[0]) <= tiltDegrees((*poses)[1]));
  }
}

TEST_CASE("the image of the ring's centre is not the ellipse's centre under perspective") {
  const Eigen::Matrix3d k = camera();
  const CirclePose truth{Eigen::Vector3d(0.8, 0.3, 2.0), Eigen::Vector3d(-0.5, 0, -1).normalized()};
  const auto image = imageOfPose(truth, 0.6, k);
  REQUIRE(image);
  const Eigen::Vector2d centre = projectPinhole(k, truth.position);
  CHECK((centre - Eigen::Vector2d(image->x, image->y)).norm() > 2.0);
}

TEST_CASE("a frontal ring gives two equal solutions at its range") {
  const Eigen::Matrix3d k = camera();
  const CirclePose truth{Eigen::Vector3d(0, 0, 5), Eigen::Vector3d(0, 0, -1)};
  const auto poses = circlePoses(*imageOfPose(truth, 0.6, k), k, 0.6);
  REQUIRE(poses);
  for (const CirclePose& p : *poses) {
    CHECK(p.position.norm() == Approx(5.0).epsilon(1e-6));
    CHECK(tiltDegrees(p) < 0.1);
  }
}

TEST_CASE("circlePoses refuses what is not an ellipse or not a radius") {
  const Eigen::Matrix3d k = camera();
  CHECK_FALSE(circlePoses(Ellipse{100, 100, 0, 20, 0}, k, 0.6));
  CHECK_FALSE(circlePoses(Ellipse{100, 100, 30, 20, 0}, k, 0.0));
  CHECK_FALSE(circlePoses(Ellipse{NAN, 100, 30, 20, 0}, k, 0.6));
}

}  // namespace dockring
