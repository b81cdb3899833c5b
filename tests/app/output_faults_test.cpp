// Outputs under faults, end to end through the binary: a disk that fills (a file size limit,
// `ulimit -f`) and stop signals at random moments. What was written must stay valid.
#include <filesystem>
#include <fstream>
#include <random>

#include <catch2/catch.hpp>

#include "tests/child_process.h"
#include "tests/ffprobe.h"
#include "tests/file_text.h"
#include "tests/json_lines.h"
#include "tests/scratch_dir.h"

namespace dockring {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace {

const fs::path kDir = dockring::test::scratchDir() / "dockring_output_faults";

// `dockring run ARGS` under a file size limit of `kilobytes` (bash's ulimit -f counts KiB).
test::ChildProcess runLimited(int kilobytes, const std::string& args, const fs::path& err) {
  const std::string script =
      "ulimit -f " + std::to_string(kilobytes) + " && exec " DOCKRING_BINARY " run " + args;
  return test::ChildProcess({"bash", "-c", script}, "/dev/null", err.string());
}

}  // namespace

TEST_CASE("a full disk under the MP4: the error is said, the MP4 so far plays", "[faults]") {
  fs::create_directories(kDir);
  const fs::path mp4 = kDir / "full.mp4", detections = kDir / "full.jsonl", err = kDir / "full.err";
  fs::remove(mp4);
  // 800 kB: room for a few whole fragments. A fragment is a second (50 frames, about 190 kB
  // here), more when a loaded machine drops frames between the encoded ones; at 200 kB the
  // first fragment was sometimes cut, leaving nothing to play.
  test::ChildProcess run =
      runLimited(800,
                 "--quiet --source synth:seed=3,loop --fps 50 --size 640x480 --frames 3000 "
                 "--sink mp4:" +
                     mp4.string() + " --detections " + detections.string(),
                 err);
  REQUIRE(run.started());
  CHECK(run.wait(60s) == 1);
  const std::string message = test::readFile(err);
  INFO(message);
  CHECK(message.find("writing " + mp4.string() + " failed (File too large)") != std::string::npos);
  CHECK(fs::file_size(mp4) <= 800 * 1024);
  std::vector<nlohmann::json> lines;
  REQUIRE_NOTHROW(lines = test::readJsonLines(detections));
  const std::string probe = test::probeFrames(mp4);
  REQUIRE(probe.rfind("h264,", 0) == 0);
  const int played = std::stoi(probe.substr(5));
  // Whole fragments play; the cut one, at most a second of video (50 frames at 50 fps), may not.
  CHECK(played > 0);
  CHECK(played <= static_cast<int>(lines.size()));
  CHECK(played >= static_cast<int>(lines.size()) - 50 - 2);
}

TEST_CASE("a full disk under the detections file: the error is said, every line whole",
          "[faults]") {
  fs::create_directories(kDir);
  const fs::path detections = kDir / "full_lines.jsonl", err = kDir / "full_lines.err";
  test::ChildProcess run = runLimited(
      40,
      "--quiet --source synth:loop --fps 500 --size 160x120 --frames 100000 --detections " +
          detections.string(),
      err);
  REQUIRE(run.started());
  CHECK(run.wait(60s) == 1);
  const std::string message = test::readFile(err);
  INFO(message);
  CHECK(message.find("dockring run: writing " + detections.string() +
                     " failed (File too large); the lines before it are whole") !=
        std::string::npos);
  std::vector<nlohmann::json> lines;
  REQUIRE_NOTHROW(lines = test::readJsonLines(detections));
  CHECK(lines.size() > 20);
  CHECK(fs::file_size(detections) <= 40 * 1024);
  for (size_t i = 0; i < lines.size(); ++i) CHECK(lines[i]["frame"] == i);
}

TEST_CASE("SIGINT and SIGTERM at 20 random moments: every MP4 plays, every line whole",
          "[faults]") {
  fs::create_directories(kDir);
  std::mt19937 random(2026);
  std::uniform_int_distribution<int> afterMs(400, 2500);
  for (int trial = 0; trial < 20; ++trial) {
    const int signal = random() % 2 ? SIGINT : SIGTERM;
    const int waitMs = afterMs(random);
    const fs::path mp4 = kDir / ("signal_" + std::to_string(trial) + ".mp4");
    const fs::path detections = kDir / ("signal_" + std::to_string(trial) + ".jsonl");
    fs::remove(mp4);
    fs::remove(detections);
    test::ChildProcess run(
        {DOCKRING_BINARY, "run", "--quiet", "--source", "synth:loop", "--size", "320x240", "--sink",
         "mp4:" + mp4.string(), "--detections", detections.string()},
        "/dev/null", (kDir / "signal.err").string());
    REQUIRE(run.started());
    std::this_thread::sleep_for(std::chrono::milliseconds(waitMs));
    run.signal(signal);
    INFO("trial " << trial << ": " << strsignal(signal) << " after " << waitMs << " ms\n"
                  << test::readFile(kDir / "signal.err"));
    const int code = run.wait(15s);
    if (code == 128 + signal) {
      // The signal came before main() could install its handler (a slow start, e.g. under
      // ASan): nothing may have been written then.
      CHECK_FALSE(fs::exists(detections));
      CHECK_FALSE(fs::exists(mp4));
      continue;
    }
    CHECK(code == 0);
    std::vector<nlohmann::json> lines;
    REQUIRE_NOTHROW(lines = test::readJsonLines(detections));
    if (lines.empty()) {
      CHECK((!fs::exists(mp4) || test::probeFrames(mp4).empty()));
    } else {
      CHECK(test::probeFrames(mp4) == "h264," + std::to_string(lines.size()));
    }
  }
}

}  // namespace dockring
