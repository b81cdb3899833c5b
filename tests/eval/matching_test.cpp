#include <catch2/catch.hpp>

#include "eval/matching.h"

using dockring::Ellipse;

TEST_CASE("matching is one-to-one at IoU >= 0.8") {
  const Ellipse t{100, 100, 50, 40, 0.3};
  // Two detections of one truth: only the first counts.
  auto m = dockring::matchEllipses({t, t}, {t});
  CHECK(m.truePositives == 1);
  CHECK(m.precision() == Approx(0.5));
  CHECK(m.recall() == Approx(1.0));
  CHECK(m.fMeasure() == Approx(2 * 0.5 / 1.5));
}

TEST_CASE("a scaled detection just above and just below IoU 0.8") {
  // Same centre and angle, axes scaled by s: IoU = s^2.
  const Ellipse t{100, 100, 50, 40, 0.3};
  auto scaled = [&](double s) { return Ellipse{t.x, t.y, t.a * s, t.b * s, t.angleRad}; };
  CHECK(dockring::matchEllipses({scaled(std::sqrt(0.801))}, {t}).truePositives == 1);
  CHECK(dockring::matchEllipses({scaled(std::sqrt(0.799))}, {t}).truePositives == 0);
}

TEST_CASE("counts add up over a set") {
  dockring::MatchCounts total;
  total += dockring::matchEllipses({{0, 0, 10, 10, 0}}, {{0, 0, 10, 10, 0}, {50, 50, 5, 5, 0}});
  total += dockring::matchEllipses({{0, 0, 10, 10, 0}}, {});
  CHECK(total.truePositives == 1);
  CHECK(total.detections == 2);
  CHECK(total.truths == 2);
}

TEST_CASE("the offsets are each match's truth centre minus its detection's") {
  std::vector<Eigen::Vector2d> offsets;
  const Ellipse t{100, 100, 50, 40, 0.3}, far{300, 300, 20, 20, 0};
  // One detection shifted by (-1, -1.5) from its truth; one matching nothing adds no offset.
  dockring::matchEllipses({{99, 98.5, 50, 40, 0.3}, {10, 10, 5, 5, 0}}, {t, far}, 0.8, &offsets);
  REQUIRE(offsets.size() == 1);
  CHECK(offsets[0].x() == Approx(1.0));
  CHECK(offsets[0].y() == Approx(1.5));
}
