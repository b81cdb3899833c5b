#include "app/panel_feed.h"

#include <catch2/catch.hpp>

namespace dockring {

namespace {

FrameResult result(int64_t index, bool found, double latencyMs,
                   std::chrono::steady_clock::time_point at) {
  FrameResult r;
  r.index = index;
  r.frame.image = cv::Mat(120, 160, CV_8UC3, cv::Scalar::all(0));
  r.done = at;
  r.latencyMs = latencyMs;
  if (found) {
    DetectedEllipse d;
    d.ellipse = {80, 60, 20 + index * 0.1, 15, 0.2};
    d.quality = 0.9;
    d.support = 0.95;
    r.detection.ellipses.push_back(d);
  }
  return r;
}

}  // namespace

TEST_CASE("the lamp: searching, locked, coasting for the tracker's coast, then lost", "[panel]") {
  PanelFeed feed("synth:", 2);
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<bool> found = {false, false, true, true, false, false, false, true};
  const std::vector<LockState> expected = {
      LockState::Searching, LockState::Searching, LockState::Locked, LockState::Locked,
      LockState::Coasting,  LockState::Coasting,  LockState::Lost,   LockState::Locked};
  const std::vector<int64_t> since = {-1, -1, 0, 0, 1, 2, 3, 0};
  for (size_t i = 0; i < found.size(); ++i) {
    feed.add(result(static_cast<int64_t>(i), found[i], 1, t0 + std::chrono::milliseconds(33 * i)));
    const PanelView v = feed.view("", "");
    INFO("frame " << i);
    CHECK(v.lock == expected[i]);
    CHECK(v.framesSinceRing == since[i]);
    CHECK(v.hasRing == found[i]);
  }
  CHECK(std::string(lockStateName(LockState::Coasting)) == "COASTING");
}

TEST_CASE("the history keeps the last seconds; latency percentiles over it", "[panel]") {
  PanelFeed feed("synth:", 2, 1.0);
  const auto t0 = std::chrono::steady_clock::now();
  // 3 s at 100 fps; the latency is the frame's index within its second.
  for (int i = 0; i < 300; ++i)
    feed.add(result(i, i % 4 != 0, i % 100, t0 + std::chrono::milliseconds(10 * i)));
  const PanelView v = feed.view("mp4:rec.mp4", "snap.png");
  CHECK(v.history.found.size() == 101);  // the frames within 1 s of the last
  CHECK(v.history.seconds == Approx(1.0));
  CHECK(v.latencyMedianMs == Approx(50).margin(1));
  CHECK(v.latency95Ms == Approx(95).margin(1));
  CHECK(v.recording == "mp4:rec.mp4");
  CHECK(v.lastSaved == "snap.png");
  // A frame without the ring keeps the last centre in the plot, and 0 in the found strip.
  CHECK(v.history.found.back() == 1.f);
  CHECK(v.history.centreX.back() == 80.f);
}

}  // namespace dockring
