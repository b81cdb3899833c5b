#include <catch2/catch.hpp>

#include "bench/stage_bench.h"
#include "tests/test_scenes.h"

TEST_CASE("bench times every stage and the baselines per size, and reports the ratios") {
  std::vector<cv::Mat> frames;
  for (int i = 0; i < 3; ++i) {
    frames.push_back(
        dockring::test::ellipseImage({320, 240}, {160, 120, 60, 40, 0.3 * i}, 30, 200));
  }
  frames.push_back(dockring::test::ellipseImage({200, 100}, {100, 50, 30, 20, 0}, 30, 200));
  dockring::BenchOptions o;
  o.repetitions = 2;
  const auto times = dockring::timeFrames(frames, {}, o);
  REQUIRE(times.size() == 4);
  const auto summary = dockring::summarizeBySize(times);
  REQUIRE(summary.size() == 2);
  for (const auto& s : summary) {
    for (const char* row : {"edges", "arcs", "grouping", "fit", "validate", "total", "canny"}) {
      CHECK(s.mean.count(row) == 1);
    }
    CHECK(s.mean.at("total") >= s.mean.at("edges"));
    CHECK(s.p95.at("total") >= s.mean.at("total") * 0.5);
    CHECK(s.mean.count("edcircles") == (dockring::edCirclesAvailable() ? 1 : 0));
  }
  const std::string md = dockring::benchMarkdown(summary, o);
  CHECK(md.find("320x240 (3 frames)") != std::string::npos);
  CHECK(md.find("detector / Canny") != std::string::npos);
  const auto j = dockring::benchJson(summary, o);
  CHECK(j["sizes"].size() == 2);
  CHECK(j["sizes"][0]["detector_over_canny"].get<double>() > 0);
  CHECK(j["threads"] == 1);
  CHECK(md.find("Single thread,") == 0);
  // The thread count the caller timed with is the one reported.
  o.threads = 2;
  CHECK(dockring::benchJson(summary, o)["threads"] == 2);
  CHECK(dockring::benchMarkdown(summary, o).find("2 OpenCV threads,") == 0);
}

TEST_CASE("with many image sizes bench summarizes all frames together") {
  std::vector<cv::Mat> frames;
  for (int i = 0; i < 8; ++i) {
    frames.push_back(
        dockring::test::ellipseImage({100 + 10 * i, 100}, {50, 50, 30, 20, 0}, 30, 200));
  }
  dockring::BenchOptions o;
  o.repetitions = 1;
  const auto summary = dockring::summarizeBySize(dockring::timeFrames(frames, {}, o));
  REQUIRE(summary.size() == 1);
  CHECK(summary[0].frames == 8);
  CHECK(dockring::benchMarkdown(summary, o).find("all sizes (8 frames)") != std::string::npos);
}
