#include "capture/reconnecting_source.h"

#include <catch2/catch.hpp>

namespace dockring {

namespace {

// A camera that gives `frames` frames, then is lost.
class FlakyCamera : public FrameSource {
 public:
  explicit FlakyCamera(int frames, int firstSequence) : left_(frames), next_(firstSequence) {}
  ReadStatus read(Frame* frame) override {
    if (left_-- <= 0) return fail("camera lost (control channel lost)");
    frame->image = cv::Mat(8, 8, CV_8UC1, cv::Scalar(next_));
    frame->sequence = next_++;
    return ReadStatus::Frame;
  }
  bool live() const override { return true; }
  double fps() const override { return 25; }
  std::string statistics() const override { return "completed " + std::to_string(next_); }

 private:
  int left_, next_;
};

// Reads until `n` frames with pixels came, or the source fails; the sequences seen.
std::vector<int64_t> readFrames(FrameSource& source, int n, ReadStatus* last) {
  std::vector<int64_t> seen;
  Frame f;
  for (int calls = 0; calls < 10000 && static_cast<int>(seen.size()) < n; ++calls) {
    *last = source.read(&f);
    if (*last == ReadStatus::Error) break;
    if (!f.image.empty()) seen.push_back(f.sequence);
  }
  return seen;
}

}  // namespace

TEST_CASE("a lost camera is opened again and the frames go on") {
  int attempts = 0;
  std::vector<std::string> events;
  ReconnectingSource source(
      std::make_unique<FlakyCamera>(3, 0),
      [&](std::string* error) -> std::unique_ptr<FrameSource> {
        if (++attempts < 3) {
          *error = "no such camera";
          return nullptr;
        }
        return std::make_unique<FlakyCamera>(100, 1000);
      },
      10.0, [&](const std::string& e) { events.push_back(e); }, std::chrono::milliseconds(10));
  ReadStatus last = ReadStatus::End;
  const std::vector<int64_t> seen = readFrames(source, 6, &last);
  CHECK(seen == std::vector<int64_t>{0, 1, 2, 1000, 1001, 1002});
  CHECK(attempts == 3);
  CHECK(source.reconnections() == 1);
  REQUIRE(events.size() == 2);
  CHECK(events[0] == "camera lost (control channel lost); reconnecting for up to 10.0 s");
  CHECK(events[1].rfind("reconnected after ", 0) == 0);
  CHECK(source.statistics() == "completed 1003, reconnections 1");
  CHECK(source.fps() == 25);
}

TEST_CASE("a camera that does not come back ends the run after the give-up time") {
  int attempts = 0;
  ReconnectingSource source(
      std::make_unique<FlakyCamera>(2, 0),
      [&](std::string* error) -> std::unique_ptr<FrameSource> {
        ++attempts;
        *error = "no such camera";
        return nullptr;
      },
      0.3, [](const std::string&) {}, std::chrono::milliseconds(50));
  ReadStatus last = ReadStatus::End;
  const auto start = std::chrono::steady_clock::now();
  const std::vector<int64_t> seen = readFrames(source, 100, &last);
  const double took =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  CHECK(seen.size() == 2);
  REQUIRE(last == ReadStatus::Error);
  CHECK(source.error() == "camera lost (control channel lost); not back within 0.3 s");
  CHECK(attempts >= 3);  // one every 50 ms for 0.3 s
  CHECK(took >= 0.3);
  CHECK(took < 5.0);
  CHECK(source.statistics() == "completed 2, reconnections 0");
}

}  // namespace dockring
