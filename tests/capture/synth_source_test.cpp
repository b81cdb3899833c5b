#include "capture/synth_source.h"

#include <catch2/catch.hpp>

namespace dockring {

TEST_CASE("the simulator streams its approach at the frame rate, with truth", "[synth_source]") {
  SourceOptions o;
  o.width = 160;
  o.height = 120;
  o.fps = 50;
  std::string error;
  auto source = SynthSource::open("seed=3,frames=6,negatives=1", o, &error);
  REQUIRE(source);
  CHECK(source->live());
  CHECK(source->frameCount() == 6);
  const auto start = std::chrono::steady_clock::now();
  Frame f;
  int n = 0, withRing = 0;
  while (source->read(&f) == ReadStatus::Frame) {
    CHECK(f.image.size() == cv::Size(160, 120));
    CHECK(f.sequence == n);
    CHECK(f.timestamp == Approx(n / 50.0));
    if (source->truth(f.sequence)) ++withRing;
    ++n;
  }
  CHECK(n == 6);
  CHECK(withRing == 5);
  // Frame 5 is due 100 ms after frame 0.
  CHECK(std::chrono::steady_clock::now() - start >= std::chrono::milliseconds(100));
}

TEST_CASE("replay streams a few pre-rendered frames spread over the approach, with their truth",
          "[synth_source]") {
  SourceOptions o;
  o.width = 160;
  o.height = 120;
  o.fps = 200;
  std::string error;
  auto source = SynthSource::open("seed=3,frames=40,replay=4,loop", o, &error);
  REQUIRE(source);
  CHECK(source->frameCount() == -1);
  std::vector<cv::Mat> images;
  std::vector<double> radii;
  Frame f;
  for (int i = 0; i < 8; ++i) {
    REQUIRE(source->read(&f) == ReadStatus::Frame);
    CHECK(f.sequence == i);
    images.push_back(f.image);
    const std::optional<Ellipse> truth = source->truth(f.sequence);
    REQUIRE(truth);
    radii.push_back(truth->a);
  }
  // The cycle repeats every four frames, each a copy of its own (sinks may draw on theirs).
  for (int i = 0; i < 4; ++i) {
    CHECK(cv::norm(images[i], images[i + 4], cv::NORM_INF) == 0);
    CHECK(images[i].data != images[i + 4].data);
    CHECK(radii[i] == radii[i + 4]);
  }
  // The four are frames 0, 10, 20, 30 of the approach: the ring grows from one to the next.
  for (int i = 1; i < 4; ++i) CHECK(radii[i] > 1.3 * radii[i - 1]);
  CHECK(cv::norm(images[0], images[1], cv::NORM_INF) > 0);
}

TEST_CASE("bad simulator fields are refused", "[synth_source]") {
  std::string error;
  CHECK_FALSE(SynthSource::open("frames=0", {}, &error));
  CHECK(error.find("bad field 'frames=0'") == 0);
  CHECK_FALSE(SynthSource::open("colour=red", {}, &error));
  CHECK_FALSE(SynthSource::open("frames=3,negatives=4", {}, &error));
  CHECK(error == "negatives exceed frames");
  CHECK_FALSE(SynthSource::open("replay=0", {}, &error));
  CHECK(error.find("bad field 'replay=0'") == 0);
}

}  // namespace dockring
