#include "bench/bench_targets.h"

#include <catch2/catch.hpp>

namespace dockring {

TEST_CASE("targets are judged on the ratios of the same run", "[bench_targets]") {
  SizeSummary s;
  s.size = {480, 360};
  s.frames = 10;
  s.mean = {{"total", 1.2}, {"canny", 1.0}, {"edcircles", 4.0}, {"tracked", 0.5}};
  s.p95 = {{"total", 5.0}, {"canny", 1.5}};
  const auto checks = checkTargets({s}, DetectMode::Ring);
  REQUIRE(checks.size() == 4);
  CHECK(checks[0].met);  // 1.2 <= 1.5
  CHECK(checks[0].measured == Approx(1.2));
  CHECK_FALSE(checks[1].met);  // p95 5.0 > 3 x p95 1.5
  CHECK(checks[2].met);        // 4.0 / 1.2 >= 3
  CHECK_FALSE(checks[3].met);  // 1.2 / 0.5 = 2.4 < 3
  const std::string md = targetsMarkdown(checks);
  CHECK(md.find("- [met] 480x360: mean total <= 1.5x cv::Canny: 1.20x") != std::string::npos);
  CHECK(md.find("- [NOT met] 480x360: full-frame / tracking >= 3x: 2.40x") != std::string::npos);

  const auto all = checkTargets({s}, DetectMode::All);
  REQUIRE(all.size() == 1);
  CHECK(all[0].met);
  s.mean.erase("edcircles");
  CHECK(checkTargets({s}, DetectMode::All).empty());
}

}  // namespace dockring
