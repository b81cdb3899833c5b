// A bench run recording the raw camera stream losslessly beside the annotated one: the raw
// recording replayed with `run --source file:` gives the live run's detections, frame for frame.
#include <filesystem>
#include <sstream>

#include <catch2/catch.hpp>
#include <opencv2/videoio.hpp>

#include "app/run_command.h"
#include "synth/synth_sequence.h"
#include "tests/ffprobe.h"
#include "tests/json_lines.h"
#include "tests/scratch_dir.h"

namespace dockring {

namespace fs = std::filesystem;

TEST_CASE("a raw lossless recording replays to the live run's detections", "[render]") {
  const fs::path dir = test::scratchDir() / "raw_recording";
  fs::create_directories(dir);
  RunArgs live;
  live.source = "synth:frames=45,seed=6";
  live.size = "320x240";
  live.sinks = {"raw:mkv:" + (dir / "raw.mkv").string(), "mp4:" + (dir / "annotated.mp4").string()};
  live.detections = (dir / "live.jsonl").string();
  live.quiet = true;
  std::ostringstream out, err;
  REQUIRE(runRun(live, nullptr, out, err) == 0);
  CHECK(out.str().find("output: raw:mkv:" + (dir / "raw.mkv").string()) != std::string::npos);
  const auto liveLines = test::readJsonLines(live.detections);
  const std::string frames = std::to_string(liveLines.size());
  CHECK(test::probeFrames(dir / "raw.mkv") == "ffv1," + frames);
  CHECK(test::probeFrames(dir / "annotated.mp4") == "h264," + frames);

  // The raw file holds the frames as captured, to the bit: the simulated approach redrawn.
  ApproachOptions approach;
  approach.frames = 45;
  approach.width = 320;
  approach.height = 240;
  approach.seed = 6;
  const SynthSequence truth(approach);
  cv::VideoCapture raw((dir / "raw.mkv").string(), cv::CAP_FFMPEG);
  cv::Mat frame;
  for (const auto& line : liveLines) {
    REQUIRE(raw.read(frame));
    const cv::Mat original = truth.frame(line["sequence"].get<int>()).image;
    INFO("sequence " << line["sequence"]);
    CHECK(cv::norm(frame, original, cv::NORM_INF) == 0);
  }

  RunArgs replay;
  replay.source = "file:" + (dir / "raw.mkv").string();
  replay.detections = (dir / "replay.jsonl").string();
  replay.quiet = true;
  REQUIRE(runRun(replay, nullptr, out, err) == 0);
  const auto replayLines = test::readJsonLines(replay.detections);
  REQUIRE(replayLines.size() == liveLines.size());
  int withRing = 0;
  for (size_t i = 0; i < liveLines.size(); ++i) {
    INFO("frame " << i);
    CHECK(replayLines[i]["ellipses"] == liveLines[i]["ellipses"]);
    CHECK(replayLines[i]["search"] == liveLines[i]["search"]);
    withRing += !liveLines[i]["ellipses"].empty();
  }
  CHECK(withRing >= 30);
}

TEST_CASE("raw: goes only before a file or stream sink", "[render]") {
  RunArgs args;
  args.source = "synth:frames=2";
  args.sinks = {"raw:window"};
  std::ostringstream out, err;
  CHECK(runRun(args, nullptr, out, err) == 2);
  CHECK(err.str().find("raw:window: raw: goes before") != std::string::npos);
}

}  // namespace dockring
