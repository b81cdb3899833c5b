#include <cmath>
#include <random>

#include <catch2/catch.hpp>

#include "detector/selection.h"

using dockring::DetectedEllipse;
using dockring::Polarity;

namespace {
DetectedEllipse candidate(double x, double a, double quality, Polarity p = Polarity::DarkInside,
                          double support = 0.9) {
  DetectedEllipse d;
  d.ellipse = {x, 100, a, 0.8 * a, 0.1};
  d.quality = quality;
  d.support = support;
  d.polarity = p;
  return d;
}
}  // namespace

TEST_CASE("keepDistinct keeps the best of similar candidates, best first") {
  std::vector<DetectedEllipse> c = {candidate(100, 50, 0.7), candidate(101, 51, 0.9),
                                    candidate(300, 50, 0.8)};
  dockring::keepDistinct({}, &c);
  REQUIRE(c.size() == 2);
  CHECK(c[0].quality == 0.9);
  CHECK(c[1].ellipse.x == 300);
}

TEST_CASE("sameEllipse separates concentric rings of different size") {
  CHECK(dockring::sameEllipse({0, 0, 50, 40, 0}, {1, 0, 51, 40, 0}, 0.7));
  CHECK_FALSE(dockring::sameEllipse({0, 0, 50, 40, 0}, {0, 0, 60, 48, 0}, 0.7));
}

TEST_CASE("chooseRing: dark inside only, enough support, largest among the best") {
  dockring::SelectionOptions o;
  std::vector<DetectedEllipse> c = {candidate(100, 20, 0.95), candidate(300, 80, 0.9),
                                    candidate(500, 200, 0.95, Polarity::BrightInside),
                                    candidate(700, 300, 0.9, Polarity::DarkInside, 0.3)};
  CHECK(dockring::chooseRing(c, o) == 1);
  c[1].quality = 0.5;  // far below the best: the small one wins
  CHECK(dockring::chooseRing(c, o) == 0);
  CHECK(dockring::chooseRing({candidate(0, 10, 0.9, Polarity::BrightInside)}, o) == -1);
}

TEST_CASE("sameEllipse agrees with a fine IoU on random near pairs") {
  std::mt19937 random(17);
  std::uniform_real_distribution<double> u(-1, 1);
  int agree = 0, total = 0;
  for (int i = 0; i < 600; ++i) {
    const double a = 10 + 60 * (u(random) + 1), b = a * (0.3 + 0.35 * (u(random) + 1));
    const dockring::Ellipse e1{100, 100, a, b, 1.5 * (u(random) + 1)};
    // Shifts, axis changes and turns from tiny (duplicates) to large (other ellipses).
    const double scale = std::pow(10.0, -2.5 + 2.5 * (u(random) + 1) / 2);
    const dockring::Ellipse e2{e1.x + scale * b * u(random), e1.y + scale * b * u(random),
                               a * (1 + scale * u(random)), b * (1 + scale * u(random)),
                               e1.angleRad + scale * u(random)};
    const double iou = dockring::ellipseIoU(e1, e2, 512);
    if (std::abs(iou - 0.7) < 0.02) continue;  // the 32-gon's own error band
    ++total;
    INFO("iou " << iou << " scale " << scale);
    CHECK(dockring::sameEllipse(e1, e2, 0.7) == (iou >= 0.7));
    agree += dockring::sameEllipse(e1, e2, 0.7) == (iou >= 0.7);
  }
  CHECK(total > 500);
  CHECK(agree == total);
}
