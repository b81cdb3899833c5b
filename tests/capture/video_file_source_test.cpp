#include "capture/video_file_source.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include <catch2/catch.hpp>

#include "detector/detector.h"
#include "tests/capture/test_video.h"
#include "tests/scratch_dir.h"

namespace dockring {

namespace fs = std::filesystem;

namespace {
const fs::path kDir = dockring::test::scratchDir() / "dockring_video_source";

std::string synthMp4() {
  static const std::string path = [] {
    fs::create_directories(kDir);
    const std::string p = (kDir / "approach.mp4").string();
    REQUIRE(test::writeSynthMp4(p, 24, 320, 240));
    return p;
  }();
  return path;
}

// Reads to the end; the frames must be numbered on from `first`.
int64_t countFrames(VideoFileSource& source, int64_t first) {
  Frame f;
  int64_t n = 0;
  while (source.read(&f) == ReadStatus::Frame) {
    REQUIRE(f.sequence == first + n);
    REQUIRE(f.clock == FrameClock::Container);
    ++n;
  }
  return n;
}
}  // namespace

TEST_CASE("every frame of an MP4 is read, in order, with container times", "[video]") {
  std::string error;
  auto source = VideoFileSource::open(synthMp4(), {}, &error);
  REQUIRE(source);
  CHECK(source->frameCount() == 24);
  CHECK(source->fps() == Approx(30));
  CHECK_FALSE(source->live());
  Frame f;
  REQUIRE(source->read(&f) == ReadStatus::Frame);
  CHECK(f.image.size() == cv::Size(320, 240));
  REQUIRE(source->read(&f) == ReadStatus::Frame);
  CHECK(f.timestamp == Approx(1 / 30.0).margin(1e-3));
  CHECK(countFrames(*source, 2) + 2 == 24);
  CHECK(source->read(&f) == ReadStatus::End);
}

TEST_CASE("seeking with --start begins there", "[video]") {
  SourceOptions o;
  o.startSeconds = 0.5;
  std::string error;
  auto source = VideoFileSource::open(synthMp4(), o, &error);
  REQUIRE(source);
  Frame f;
  REQUIRE(source->read(&f) == ReadStatus::Frame);
  CHECK(f.timestamp == Approx(0.5).margin(0.05));
}

TEST_CASE("missing, unreadable and non-video files are clear errors", "[video]") {
  std::string error;
  CHECK_FALSE(VideoFileSource::open((kDir / "none.mp4").string(), {}, &error));
  CHECK(error == "no such file");
  fs::create_directories(kDir);
  const std::string text = (kDir / "text.mp4").string();
  std::ofstream(text) << "this is not a video";
  CHECK_FALSE(VideoFileSource::open(text, {}, &error));
  CHECK(error.find("not a video") == 0);
}

TEST_CASE("a truncated MP4 ends with an error, never a silent short read", "[video]") {
  // OpenCV writes the index at the end: cut, the file has none.
  const std::string cut = (kDir / "cut.mp4").string();
  test::truncatedCopy(synthMp4(), cut, 0.6);
  std::string error;
  CHECK_FALSE(VideoFileSource::open(cut, {}, &error));
  CHECK(error.find("truncated") != std::string::npos);

  // With the index first (faststart), the cut file opens and stops early.
  const std::string fast = (kDir / "fast.mp4").string();
  const std::string cmd =
      "ffmpeg -v error -y -i " + synthMp4() + " -c copy -movflags +faststart " + fast;
  REQUIRE(std::system(cmd.c_str()) == 0);
  const std::string fastCut = (kDir / "fast_cut.mp4").string();
  test::truncatedCopy(fast, fastCut, 0.5);
  auto source = VideoFileSource::open(fastCut, {}, &error);
  REQUIRE(source);
  Frame f;
  int64_t n = 0;
  ReadStatus status;
  while ((status = source->read(&f)) == ReadStatus::Frame) ++n;
  CHECK(n < 24);
  REQUIRE(status == ReadStatus::Error);
  CHECK(source->error() ==
        "the stream ends after " + std::to_string(n) + " of 24 frames (truncated or corrupt)");
}

TEST_CASE("bit-flipped MP4s: an answer or a clear error, never a crash or a hang", "[video]") {
  const std::string original = test::readFile(synthMp4());
  REQUIRE(original.size() > 10000);
  EllipseDetector detector;
  std::mt19937 random(11);
  int opened = 0, failedCleanly = 0;
  for (int trial = 0; trial < 12; ++trial) {
    // Flips in the whole file, in the frames only, and in the index at the end.
    std::string bytes = original;
    const size_t from = trial % 3 == 2 ? bytes.size() * 9 / 10 : (trial % 3 == 1 ? 4096 : 0);
    std::uniform_int_distribution<size_t> where(from, bytes.size() - 1);
    for (int k = 0; k < 40; ++k) bytes[where(random)] ^= static_cast<char>(1 << (k % 8));
    const std::string path = (kDir / ("flipped_" + std::to_string(trial) + ".mp4")).string();
    std::ofstream(path, std::ios::binary).write(bytes.data(), bytes.size());
    INFO("trial " << trial);
    std::string error;
    auto source = VideoFileSource::open(path, {}, &error);
    if (!source) {
      CHECK_FALSE(error.empty());
      CHECK(error.find('\n') == std::string::npos);
      ++failedCleanly;
      continue;
    }
    ++opened;
    Frame f;
    ReadStatus status = ReadStatus::Frame;
    int n = 0;
    while (n < 100 && (status = source->read(&f)) == ReadStatus::Frame) {
      ++n;
      REQUIRE_FALSE(f.image.empty());
      detector.detect(f.image, DetectMode::Ring);
    }
    CHECK(n < 100);  // it ends
    if (status == ReadStatus::Error) {
      CHECK_FALSE(source->error().empty());
      ++failedCleanly;
    }
  }
  CHECK(opened + failedCleanly >= 12);
}

}  // namespace dockring
