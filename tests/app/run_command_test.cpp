#include "app/run_command.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <catch2/catch.hpp>
#include <opencv2/videoio.hpp>

#include "app/detection_json.h"
#include "app/synth_command.h"
#include "tests/capture/test_video.h"
#include "tests/json_lines.h"
#include "tests/scratch_dir.h"

namespace dockring {

namespace fs = std::filesystem;

namespace {

const fs::path kDir = dockring::test::scratchDir() / "dockring_run_test";

const std::string& approachMp4() {
  static const std::string path = [] {
    fs::create_directories(kDir);
    // Made the way users make it: `dockring synth --mp4`.
    SynthArgs synth;
    synth.outDir = (kDir / "approach").string();
    synth.mp4 = (kDir / "approach.mp4").string();
    synth.approach.frames = 30;
    synth.approach.width = 480;
    synth.approach.height = 360;
    std::ostringstream out, err;
    REQUIRE(runSynth(synth, out, err) == 0);
    return synth.mp4;
  }();
  return path;
}

}  // namespace

TEST_CASE("run over an MP4 processes every frame, as detect does on the same frames", "[run]") {
  RunArgs args;
  args.source = "file:" + approachMp4();
  args.detections = (kDir / "file.jsonl").string();
  args.noTrack = true;
  args.quiet = true;
  std::ostringstream out, err;
  REQUIRE(runRun(args, nullptr, out, err) == 0);
  const auto lines = test::readJsonLines(args.detections);
  REQUIRE(lines.size() == 30);

  cv::VideoCapture video(approachMp4(), cv::CAP_FFMPEG);
  EllipseDetector detector;
  cv::Mat frame;
  int found = 0;
  for (int i = 0; i < 30; ++i) {
    REQUIRE(video.read(frame));
    const nlohmann::json& line = lines[i];
    CHECK(line["frame"] == i);
    CHECK(line["image"] == cv::format("%04d.png", i));
    CHECK(line["dropped_pipeline"] == 0);
    for (const char* key :
         {"t_source", "t_capture", "t_done", "latency_ms", "dropped_source", "clock"}) {
      CHECK(line.contains(key));
    }
    const auto expected =
        detectionToJson("", frame.cols, frame.rows, detector.detect(frame, DetectMode::Ring));
    CHECK(line["ellipses"] == nlohmann::json::parse(expected["ellipses"].dump()));
    found += !line["ellipses"].empty();
  }
  CHECK(found >= 20);
  CHECK(out.str().find("30 processed") != std::string::npos);
}

TEST_CASE("a truncated video ends with the error, the frames before it written", "[run]") {
  const std::string fast = (kDir / "fast.mp4").string();
  REQUIRE(std::system(
              ("ffmpeg -v error -y -i " + approachMp4() + " -c copy -movflags +faststart " + fast)
                  .c_str()) == 0);
  const std::string cut = (kDir / "cut.mp4").string();
  test::truncatedCopy(fast, cut, 0.5);
  RunArgs args;
  args.source = "file:" + cut;
  args.detections = (kDir / "cut.jsonl").string();
  args.quiet = true;
  std::ostringstream out, err;
  CHECK(runRun(args, nullptr, out, err) == 1);
  const auto lines = test::readJsonLines(args.detections);
  CHECK(lines.size() > 3);
  CHECK(err.str().find("dockring run: file:" + cut + ": the stream ends after " +
                       std::to_string(lines.size()) + " of 30 frames (truncated or corrupt)") !=
        std::string::npos);
}

TEST_CASE("bad sources and unwritable outputs are one clear line each", "[run]") {
  std::ostringstream out, err;
  RunArgs args;
  args.source = "v4l2:/dev/video9";
  CHECK(runRun(args, nullptr, out, err) == 1);
  CHECK(err.str().find("dockring run: v4l2:/dev/video9: no such device\n") != std::string::npos);

  err.str("");
  args.source = "file:" + approachMp4();
  args.detections = "/no/such/dir/d.jsonl";
  CHECK(runRun(args, nullptr, out, err) == 2);
  CHECK(err.str() == "dockring run: cannot write /no/such/dir/d.jsonl (no folder /no/such/dir)\n");

  err.str("");
  args.detections.clear();
  args.source = "images:" + (kDir / "no_images_here").string();
  CHECK(runRun(args, nullptr, out, err) == 1);
  CHECK(err.str().find("no such folder") != std::string::npos);

  err.str("");
  args.source = "ftp:x";
  CHECK(runRun(args, nullptr, out, err) == 1);
  CHECK(err.str().find("unknown source type 'ftp'") != std::string::npos);
}

TEST_CASE("the simulator runs live, bounded by --frames", "[run]") {
  RunArgs args;
  args.source = "synth:frames=100";
  args.size = "160x120";
  args.sourceOptions.fps = 100;
  args.frames = 12;
  args.quiet = true;
  fs::create_directories(kDir);
  args.detections = (kDir / "synth.jsonl").string();
  std::ostringstream out, err;
  REQUIRE(runRun(args, nullptr, out, err) == 0);
  const auto lines = test::readJsonLines(args.detections);
  REQUIRE(lines.size() == 12);
  CHECK(lines[0]["clock"] == "simulated");
  CHECK(lines[0]["width"] == 160);
}

}  // namespace dockring
