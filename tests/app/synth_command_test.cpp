#include <catch2/catch.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/synth_command.h"

namespace {
std::string run(const std::string& command) {
  std::string out;
  FILE* p = popen(command.c_str(), "r");
  if (!p) return out;
  std::array<char, 256> buf;
  while (fgets(buf.data(), buf.size(), p)) out += buf.data();
  pclose(p);
  return out;
}
}  // namespace

TEST_CASE("synth writes numbered PNGs, a truth line per frame and a playable H.264 MP4") {
  std::filesystem::remove_all("synth_out");
  dockring::SynthArgs args;
  args.outDir = "synth_out";
  args.mp4 = "synth_out.mp4";
  args.approach.width = 321;  // odd: padded for H.264
  args.approach.height = 240;
  args.approach.frames = 9;
  args.approach.negatives = 2;
  std::ostringstream out, err;
  REQUIRE(dockring::runSynth(args, out, err) == 0);
  CHECK(out.str().find("padded") != std::string::npos);
  CHECK(std::filesystem::exists("synth_out/0000.png"));
  CHECK(std::filesystem::exists("synth_out/0008.png"));
  std::ifstream truth("synth_out/truth.jsonl");
  int lines = 0, nulls = 0;
  for (std::string line; std::getline(truth, line); ++lines) {
    const auto j = nlohmann::json::parse(line);
    nulls += j["ellipse"].is_null() ? 1 : 0;
    CHECK(j.contains("pose"));
  }
  CHECK(lines == 9);
  CHECK(nulls == 2);
  const std::string probe =
      run("ffprobe -v error -count_frames -select_streams v:0 "
          "-show_entries stream=codec_name,nb_read_frames -of csv=p=0 synth_out.mp4");
  CHECK(probe == "h264,9\n");
}

TEST_CASE("synth refuses an unwritable folder before rendering, naming it") {
  dockring::SynthArgs args;
  args.outDir = "/proc/dockring_no_such_dir";
  std::ostringstream out, err;
  CHECK(dockring::runSynth(args, out, err) == 1);
  CHECK(err.str().find("/proc/dockring_no_such_dir") != std::string::npos);
}

TEST_CASE("sizes parse as WxH within limits") {
  int w = 0, h = 0;
  CHECK(dockring::parseSize("852x480", &w, &h));
  CHECK((w == 852 && h == 480));
  CHECK_FALSE(dockring::parseSize("852", &w, &h));
  CHECK_FALSE(dockring::parseSize("8x8", &w, &h));
  CHECK_FALSE(dockring::parseSize("99999x10", &w, &h));
}
