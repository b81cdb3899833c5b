#include <catch2/catch.hpp>

#include <filesystem>
#include <sstream>

#include "app/annotate_command.h"
#include "tests/capture/test_video.h"
#include "tests/ffprobe.h"
#include "tests/json_lines.h"

namespace fs = std::filesystem;

TEST_CASE("annotate writes each video's MP4 and detections, and reports the one that fails",
          "[annotate]") {
  const fs::path dir = "annotate_out";
  fs::remove_all(dir);
  REQUIRE(dockring::test::writeSynthMp4("annotate_in.mp4", 24, 320, 240));
  dockring::AnnotateArgs args;
  args.videos = {"annotate_in.mp4", "annotate_missing.mp4"};
  args.outDir = dir.string();
  args.progressBar = false;
  const std::atomic<bool> stop{false};
  std::ostringstream out, err;
  CHECK(dockring::runAnnotate(args, &stop, out, err) == 1);
  // The good one is complete: every frame in the MP4 and a detections line for each.
  CHECK(dockring::test::probeFrames(dir / "annotate_in.annotated.mp4") == "h264,24");
  CHECK(dockring::test::readJsonLines(dir / "annotate_in.jsonl").size() == 24);
  // The table names both, with the failure's reason; stderr says it in one line too.
  const std::string table = out.str();
  CHECK(table.find("annotate_in.mp4") != std::string::npos);
  CHECK(table.find(" ok") != std::string::npos);
  CHECK(table.find("annotate_missing.mp4") != std::string::npos);
  CHECK(table.find("FAILED: no such file") != std::string::npos);
  CHECK(err.str().find("dockring annotate: annotate_missing.mp4: no such file") !=
        std::string::npos);
  // Progress without a terminal: plain lines, the last one at the end of the video.
  CHECK(err.str().find("24/24 frames") != std::string::npos);
  // Only good videos: exit 0.
  args.videos = {"annotate_in.mp4"};
  std::ostringstream out2, err2;
  CHECK(dockring::runAnnotate(args, &stop, out2, err2) == 0);
}

TEST_CASE("annotate refuses an output folder it cannot write and an empty list", "[annotate]") {
  dockring::AnnotateArgs args;
  args.videos = {"annotate_in.mp4"};
  args.outDir = "/proc/annotate_out";
  const std::atomic<bool> stop{false};
  std::ostringstream out, err;
  CHECK(dockring::runAnnotate(args, &stop, out, err) == 2);
  CHECK(err.str().find("cannot write into /proc/annotate_out") != std::string::npos);
  args.videos.clear();
  args.outDir = "annotate_out";
  CHECK(dockring::runAnnotate(args, &stop, out, err) == 2);
}

TEST_CASE("the progress line shows the bar, the count, the rate and the time left", "[annotate]") {
  const std::string line = dockring::progressLine("a.mp4", 150, 300, 50.0, 10);
  CHECK(line.find("a.mp4") != std::string::npos);
  CHECK(line.find("[#####.....]") != std::string::npos);
  CHECK(line.find("150/300 frames") != std::string::npos);
  CHECK(line.find("50.0 fps") != std::string::npos);
  CHECK(line.find("0:03 left") != std::string::npos);
}
