#include <catch2/catch.hpp>

#include "eval/sequence_metrics.h"

using dockring::Ellipse;
using dockring::FrameOutcome;

TEST_CASE("found rate, false alarms and centre errors on hand-made frames") {
  const Ellipse t{200, 150, 60, 40, 0.5};
  Ellipse shifted = t;
  shifted.x += 2;  // still IoU > 0.8
  const Ellipse wrong{50, 50, 10, 10, 0};
  std::vector<FrameOutcome> frames = {
      {t, t, true},                        // perfect
      {t, shifted, true},                  // found, 2 px off
      {t, wrong, true},                    // a wrong ellipse
      {t, std::nullopt, true},             // missed
      {std::nullopt, wrong, true},         // false alarm
      {std::nullopt, std::nullopt, true},  // right silence
  };
  const auto m = dockring::summarizeSequence(frames);
  CHECK(m.positives == 4);
  CHECK(m.negatives == 2);
  CHECK(m.found == 2);
  CHECK(m.wrong == 1);
  CHECK(m.falseAlarms == 1);
  CHECK(m.foundRate() == Approx(0.5));
  CHECK(m.falseAlarmRate() == Approx(0.5));
  CHECK(m.centreErrorMedian == Approx(1.0));
  CHECK(m.centreErrorP95 == Approx(1.9));
}

TEST_CASE("quantile interpolates") {
  CHECK(dockring::quantile({1, 2, 3, 4}, 0.5) == Approx(2.5));
  CHECK(dockring::quantile({}, 0.5) == 0.0);
}

TEST_CASE("the plot is written as a PNG") {
  const Ellipse t{200, 150, 60, 40, 0.5};
  std::string error;
  REQUIRE(dockring::plotSequence({{t, t, true}, {t, std::nullopt, true}}, "plot_test.png", &error));
  CHECK_FALSE(dockring::plotSequence({{t, t, true}}, "/nonexistent/dir/plot.png", &error));
  CHECK(error.find("/nonexistent/dir/plot.png") != std::string::npos);
}

TEST_CASE("a detection shifted to just above and just below IoU 0.8 is found, then not") {
  // Two circles of radius r, d apart: IoU = lens / (2 pi r^2 - lens), solved for 0.8 exactly.
  const double r = 40;
  auto iou = [&](double d) {
    const double lens = 2 * r * r * std::acos(d / (2 * r)) - d / 2 * std::sqrt(4 * r * r - d * d);
    return lens / (2 * M_PI * r * r - lens);
  };
  double lo = 0, hi = 2 * r;
  for (int i = 0; i < 100; ++i) (iou(0.5 * (lo + hi)) > 0.8 ? lo : hi) = 0.5 * (lo + hi);
  const double d08 = lo;  // IoU(d08) = 0.8
  const Ellipse truth{200, 150, r, r, 0};
  auto shifted = [&](double d) { return Ellipse{truth.x + d, truth.y, r, r, 0}; };
  const auto m = dockring::summarizeSequence(
      {{truth, shifted(d08 - 0.02), true}, {truth, shifted(d08 + 0.02), true}});
  CHECK(m.found == 1);
  CHECK(m.wrong == 1);
}
