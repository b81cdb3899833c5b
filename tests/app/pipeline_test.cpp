#include "app/pipeline.h"

#include <algorithm>
#include <thread>

#include <catch2/catch.hpp>

#include "tests/test_scenes.h"

namespace dockring {

namespace {

// A source that yields `count` numbered frames of a drawn ring (each `period` apart when live),
// then ends or fails.
class ScriptedSource : public FrameSource {
 public:
  ScriptedSource(int count, bool isLive, std::chrono::microseconds period, bool failAtEnd = false)
      : count_(count), live_(isLive), period_(period), failAtEnd_(failAtEnd) {
    image_ = test::ellipseImage({160, 120}, {80, 60, 30, 22, 0.2}, 40, 200);
  }
  ReadStatus read(Frame* frame) override {
    if (next_ == count_) return failAtEnd_ ? fail("camera unplugged") : ReadStatus::End;
    if (live_) std::this_thread::sleep_for(period_);
    frame->image = next_ == badFrame ? cv::Mat(120, 160, CV_8UC2, cv::Scalar(0, 0)) : image_;
    frame->sequence = next_;
    // Every 10th frame the "driver" lost one before it.
    frame->droppedBefore = next_ > 0 && next_ % 10 == 0 ? 1 : 0;
    frame->received = std::chrono::steady_clock::now();
    ++next_;
    return ReadStatus::Frame;
  }
  bool live() const override { return live_; }
  double fps() const override { return 0; }

  int badFrame = -1;  // this frame has two channels, which the detector refuses

 private:
  int count_, next_ = 0;
  bool live_;
  std::chrono::microseconds period_;
  bool failAtEnd_;
  cv::Mat image_;
};

}  // namespace

TEST_CASE("a file-like source has every frame processed, in order", "[pipeline]") {
  ScriptedSource source(60, false, {});
  std::vector<int64_t> sequences;
  const RunSummary s = runPipeline(source, {}, [&](const FrameResult& r) {
    sequences.push_back(r.frame.sequence);
    CHECK(r.index == static_cast<int64_t>(sequences.size()) - 1);
    CHECK(r.latencyMs >= 0);
    return true;
  });
  REQUIRE(sequences.size() == 60);
  for (int i = 0; i < 60; ++i) CHECK(sequences[i] == i);
  CHECK(s.framesIn == 60);
  CHECK(s.framesProcessed == 60);
  CHECK(s.found == 60);
  CHECK(s.droppedPipeline == 0);
  CHECK(s.droppedSource == 5);
  CHECK_FALSE(s.sourceFailed);
}

TEST_CASE("a live source and a slow consumer: the newest frame wins, drops are counted",
          "[pipeline]") {
  ScriptedSource source(80, true, std::chrono::microseconds(1000));
  int64_t lastSequence = -1, lastDropped = 0;
  const RunSummary s = runPipeline(source, {}, [&](const FrameResult& r) {
    CHECK(r.frame.sequence > lastSequence);
    lastSequence = r.frame.sequence;
    lastDropped = r.droppedPipeline;
    std::this_thread::sleep_for(std::chrono::milliseconds(8));
    return true;
  });
  CHECK(s.framesIn == 80);
  CHECK(s.framesProcessed < 40);
  // Every frame read was either processed or overwritten, give or take those in flight at the end.
  CHECK(s.droppedPipeline + s.framesProcessed <= 80);
  CHECK(s.droppedPipeline + s.framesProcessed >= 80 - 4);
  CHECK(lastDropped <= s.droppedPipeline);
}

TEST_CASE("a source failure ends the run after every frame before it", "[pipeline]") {
  ScriptedSource source(25, false, {}, /*failAtEnd=*/true);
  int n = 0;
  const RunSummary s = runPipeline(source, {}, [&](const FrameResult&) { return ++n, true; });
  CHECK(n == 25);
  CHECK(s.sourceFailed);
  CHECK(s.error == "camera unplugged");
}

TEST_CASE("a frame the detector refuses ends the run with its reason", "[pipeline]") {
  ScriptedSource source(20, false, {});
  source.badFrame = 4;
  int64_t delivered = 0;
  const RunSummary s = runPipeline(source, {}, [&](const FrameResult&) {
    ++delivered;
    return true;
  });
  CHECK(delivered == 4);
  CHECK(s.framesProcessed == 4);
  CHECK(s.sourceFailed);
  CHECK(s.error.rfind("frame 4: ", 0) == 0);
  CHECK(s.error.find("channels") != std::string::npos);
}

TEST_CASE("the frame bound, the stop flag and the consumer each end a run", "[pipeline]") {
  {
    ScriptedSource source(100, false, {});
    PipelineOptions o;
    o.maxFrames = 7;
    int n = 0;
    const RunSummary s = runPipeline(source, o, [&](const FrameResult&) { return ++n, true; });
    CHECK(n == 7);
    CHECK(s.framesProcessed == 7);
  }
  {
    ScriptedSource source(100000, true, std::chrono::microseconds(500));
    std::atomic<bool> stop{false};
    PipelineOptions o;
    o.stop = &stop;
    int n = 0;
    const RunSummary s = runPipeline(source, o, [&](const FrameResult&) {
      if (++n == 5) stop = true;
      return true;
    });
    CHECK(s.interrupted);
    CHECK(s.framesProcessed < 100);
  }
  {
    ScriptedSource source(100, false, {});
    int n = 0;
    runPipeline(source, {}, [&](const FrameResult&) { return ++n < 3; });
    CHECK(n == 3);
  }
}

TEST_CASE("stats come once a second on the caller's thread", "[pipeline]") {
  ScriptedSource source(1000000, true, std::chrono::microseconds(2000));
  PipelineOptions o;
  o.maxSeconds = 2.3;
  std::vector<PipelineStats> stats;
  const auto caller = std::this_thread::get_id();
  runPipeline(
      source, o, [](const FrameResult&) { return true; },
      [&](const PipelineStats& st) {
        CHECK(std::this_thread::get_id() == caller);
        stats.push_back(st);
      });
  REQUIRE(stats.size() == 2);
  CHECK(stats[0].fpsIn > 50);
  CHECK(stats[0].fpsProcessed > 0);
}

TEST_CASE("detector options set during a run are taken from the worker's next frame",
          "[pipeline]") {
  ScriptedSource source(60, false, {});
  PipelineOptions options;
  options.track = false;  // every frame a full detection, which T_d governs
  LiveDetectorOptions live;
  options.liveDetector = &live;
  std::vector<bool> found;
  runPipeline(source, options, [&](const FrameResult& r) {
    found.push_back(!r.detection.ellipses.empty());
    if (r.index == 10) {
      DetectorOptions strict;
      strict.validation.inlierDistance = 0.01;  // no arc point is an inlier
      live.set(strict);
    }
    return true;
  });
  REQUIRE(found.size() == 60);
  // Found up to the change and a few frames the worker had done ahead of the consumer, never
  // after.
  const size_t firstMiss = std::find(found.begin(), found.end(), false) - found.begin();
  CHECK(firstMiss > 10);
  CHECK(firstMiss < 20);
  CHECK(std::find(found.begin() + firstMiss, found.end(), true) == found.end());
}

}  // namespace dockring
