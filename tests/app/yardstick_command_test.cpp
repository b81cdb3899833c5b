#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/hard_synth_command.h"
#include "app/yardstick_command.h"
#include "bench/stage_bench.h"

TEST_CASE(
    "synth --hard writes stills with the yardstick's truth; yardstick scores both detectors") {
  std::filesystem::remove_all("yardstick_out");
  dockring::SynthArgs args;
  args.outDir = "yardstick_out";
  args.hardRings = 11;  // one of each condition
  args.approach.negatives = 5;
  args.approach.seed = 4;
  std::ostringstream out, err;
  REQUIRE(dockring::runHardSynth(args, out, err) == 0);
  std::ifstream truth("yardstick_out/truth.jsonl");
  std::string line;
  int rings = 0, negatives = 0;
  while (std::getline(truth, line)) {
    const auto j = nlohmann::json::parse(line);
    CHECK(std::filesystem::exists("yardstick_out/" + j.at("image").get<std::string>()));
    if (j.at("ellipse").is_null()) {
      ++negatives;
      CHECK(j.contains("negative"));
      continue;
    }
    ++rings;
    CHECK(j.at("visible_share").get<double>() > 0.45);
    CHECK(j.at("visible_share").get<double>() <= 1.0);
    CHECK(j.contains("contrast"));
    CHECK(j.contains("partner"));
    const std::string boundary = j.at("boundary");
    CHECK(boundary == (j.at("condition") == "band" ? "band_outer" : "hatch_edge"));
  }
  CHECK(rings == 11);
  CHECK(negatives == 5);

  dockring::YardstickArgs y;
  y.dir = "yardstick_out";
  y.detections = "yardstick_out/detections.jsonl";
  std::ostringstream report, yerr;
  REQUIRE(dockring::runYardstick(y, report, yerr) == 0);
  const std::string md = report.str();
  CHECK(md.find("11 ring frames, 5 ring-free frames") != std::string::npos);
  CHECK(md.find("| dockring (ring mode) |") != std::string::npos);
  CHECK(md.find("| condition | bar | 1 |") != std::string::npos);
  CHECK(md.find("| negative | crescent | 1 |") != std::string::npos);
  CHECK((md.find("EDCircles, largest dark-inside") != std::string::npos) ==
        dockring::edCirclesAvailable());
  std::ifstream detections(y.detections);
  int lines = 0;
  while (std::getline(detections, line)) ++lines;
  CHECK(lines == 16);
  std::filesystem::remove_all("yardstick_out");
}

TEST_CASE("yardstick on a folder without truth says so in one line and exits 2") {
  dockring::YardstickArgs y;
  y.dir = "no_such_yardstick";
  std::ostringstream out, err;
  CHECK(dockring::runYardstick(y, out, err) == 2);
  const std::string message = err.str();
  CHECK(message.find("no_such_yardstick/truth.jsonl: cannot open") != std::string::npos);
  CHECK(std::count(message.begin(), message.end(), '\n') == 1);
}
