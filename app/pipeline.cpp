#include "app/pipeline.h"

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <optional>
#include <stdexcept>
#include <thread>

#include "capture/frame_mailbox.h"

namespace dockring {

std::string PipelineOptions::Check() const {
  if (maxFrames < 0) return "the frame bound must not be negative";
  if (maxSeconds < 0) return "the duration must not be negative";
  if (liveSlots < 1) return "the live mailbox needs at least one slot";
  if (track && mode != DetectMode::Ring) return "tracking follows the ring; it needs ring mode";
  const std::string problem = detector.Check();
  return problem.empty() ? tracking.Check() : problem;
}

namespace {

using Clock = std::chrono::steady_clock;

struct Captured {
  Frame frame;
  int64_t droppedSource = 0;  // total so far
};

// Opened once by one thread, waited for by another: the live capture's hold until the
// detector has seen the first frame.
class Gate {
 public:
  void open() {
    std::lock_guard<std::mutex> lock(mutex_);
    open_ = true;
    opened_.notify_all();
  }
  // Returns when the gate is open or `stopping` is set (checked every 100 ms).
  void wait(const std::atomic<bool>& stopping) {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!open_ && !stopping) opened_.wait_for(lock, std::chrono::milliseconds(100));
  }

 private:
  std::mutex mutex_;
  std::condition_variable opened_;
  bool open_ = false;
};

// Results on their way to the caller: bounded so a slow sink holds the detector back (live
// sources then drop in the mailbox, where it is counted).
class ResultQueue {
 public:
  bool push(FrameResult r) {
    std::unique_lock<std::mutex> lock(mutex_);
    space_.wait(lock, [&] { return items_.size() < kCapacity || closed_; });
    if (closed_) return false;
    items_.push_back(std::move(r));
    ready_.notify_one();
    return true;
  }
  // Waits up to `timeout`; nullopt on timeout or when closed and empty (see drained()).
  std::optional<FrameResult> pop(std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    ready_.wait_for(lock, timeout, [&] { return !items_.empty() || closed_; });
    if (items_.empty()) return std::nullopt;
    FrameResult r = std::move(items_.front());
    items_.pop_front();
    space_.notify_one();
    return r;
  }
  bool drained() {
    std::lock_guard<std::mutex> lock(mutex_);
    return closed_ && items_.empty();
  }
  void close() {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
    ready_.notify_all();
    space_.notify_all();
  }

 private:
  static constexpr size_t kCapacity = 3;
  std::mutex mutex_;
  std::condition_variable ready_, space_;
  std::deque<FrameResult> items_;
  bool closed_ = false;
};

// The poses of r's ellipses; false with `error` when the camera does not fit the frame. Only a
// tracked ring keeps continuity (and a closing speed) from frame to frame.
bool addPoses(PoseTrack* pose, bool tracking, FrameResult* r, std::string* error) {
  std::string reason;
  if (!pose->matchFrame(r->frame.image.size(), &reason, &r->poseScaled)) {
    *error = "frame " + std::to_string(r->frame.sequence) + ": --camera: " + reason;
    return false;
  }
  const double seconds =
      r->frame.clock != FrameClock::None
          ? r->frame.timestamp
          : std::chrono::duration<double>(r->frame.received.time_since_epoch()).count();
  r->poses = pose->updateAll(r->frame.image, r->detection.ellipses, seconds, tracking);
  if (tracking && !r->poses.empty() && r->poses[0]) r->closingSpeed = pose->closingSpeed();
  return true;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

void LiveDetectorOptions::set(const DetectorOptions& options) {
  std::lock_guard<std::mutex> lock(mutex_);
  options_ = options;
  ++version_;
}

bool LiveDetectorOptions::takeNewer(uint64_t* seen, DetectorOptions* out) const {
  if (version_.load() == *seen) return false;
  std::lock_guard<std::mutex> lock(mutex_);
  *seen = version_;
  *out = options_;
  return true;
}

RunSummary runPipeline(FrameSource& source, const PipelineOptions& options,
                       const std::function<bool(const FrameResult&)>& onResult,
                       const std::function<void(const PipelineStats&)>& onStats) {
  RunSummary summary;
  Mailbox<Captured> mailbox(source.live(), static_cast<size_t>(options.liveSlots));
  ResultQueue results;
  std::atomic<bool> stopping{false};
  std::atomic<int64_t> framesIn{0}, droppedSource{0};
  std::string sourceError, detectError;
  bool sourceFailed = false;
  // The detector's first frame sizes its buffers, and the first touch of that memory costs far
  // more than a frame period on large frames (about 60 ms at 5 MP here), so a live source's next
  // frame is read only once the first is done: the camera's own buffers hold what arrives
  // meanwhile, where the mailbox would count the wait as a drop.
  Gate firstFrameDone;

  std::thread capture([&] {
    while (!stopping) {
      Captured c;
      const ReadStatus status = source.read(&c.frame);
      if (status == ReadStatus::Error) {
        sourceFailed = true;
        sourceError = source.error();
        break;
      }
      if (status == ReadStatus::End) break;
      if (c.frame.image.empty()) continue;  // a live source with nothing yet
      c.droppedSource = droppedSource += c.frame.droppedBefore;
      const int64_t n = ++framesIn;
      if (!mailbox.put(std::move(c))) break;
      if (n == 1 && source.live()) firstFrameDone.wait(stopping);
      if (!source.live() && options.maxFrames > 0 && n >= options.maxFrames) break;
    }
    mailbox.close();
  });

  std::thread worker([&] {
    EllipseDetector detector(options.detector);
    RingTracker tracker(options.detector, options.tracking);
    std::optional<PoseTrack> pose = options.pose;
    int64_t index = 0;
    uint64_t optionsSeen = 0;
    while (std::optional<Captured> c = mailbox.take()) {
      if (DetectorOptions changed;
          options.liveDetector && options.liveDetector->takeNewer(&optionsSeen, &changed)) {
        detector = EllipseDetector(changed);
        tracker.setDetectorOptions(changed);
      }
      FrameResult r;
      r.index = index++;
      r.frame = std::move(c->frame);
      r.droppedSource = c->droppedSource;
      const bool tracking = options.track && options.mode == DetectMode::Ring;
      try {
        r.detection =
            tracking ? tracker.track(r.frame.image) : detector.detect(r.frame.image, options.mode);
      } catch (const std::exception& e) {
        // A frame the detector refuses (too large, an odd channel count) ends the run with the
        // reason; the capture thread stops on the closed mailbox.
        detectError = "frame " + std::to_string(r.frame.sequence) + ": " + e.what();
        mailbox.close();
        break;
      }
      r.search = tracking ? tracker.answeredBy() : TrackSearch::Full;
      if (pose && !addPoses(&*pose, tracking, &r, &detectError)) {
        mailbox.close();
        break;
      }
      if (options.keepArcs) {
        copyArcsShifted(tracking ? tracker.arcs() : detector.arcs(),
                        tracking ? tracker.arcsOffset() : cv::Point(), &r.arcs);
      }
      r.done = Clock::now();
      r.latencyMs = std::chrono::duration<double, std::milli>(r.done - r.frame.received).count();
      r.droppedPipeline = mailbox.overwritten();
      if (!results.push(std::move(r))) break;
      if (index == 1) firstFrameDone.open();
    }
    firstFrameDone.open();
    results.close();
  });

  const Clock::time_point start = Clock::now();
  Clock::time_point statsAt = start;
  int64_t inAtStats = 0, processedAtStats = 0;
  std::vector<double> latencies, secondLatencies;
  bool consumerDone = false;
  auto stop = [&] {
    stopping = true;
    summary.interrupted = true;
    mailbox.close();
    results.close();
  };
  while (!results.drained()) {
    if (options.stop != nullptr && *options.stop && !stopping) stop();
    if (options.maxSeconds > 0 && !stopping &&
        Clock::now() - start > std::chrono::duration<double>(options.maxSeconds)) {
      stop();
    }
    std::optional<FrameResult> r = results.pop(std::chrono::milliseconds(100));
    // After a stop, what the worker had finished is still delivered, up to the frame bound.
    const bool overBound = options.maxFrames > 0 && summary.framesProcessed >= options.maxFrames;
    if (r && !overBound && !consumerDone) {
      ++summary.framesProcessed;
      if (!r->detection.ellipses.empty()) ++summary.found;
      latencies.push_back(r->latencyMs);
      secondLatencies.push_back(r->latencyMs);
      summary.droppedPipeline = r->droppedPipeline;
      if (!onResult(*r)) {
        consumerDone = true;
        if (!stopping) stop();
      }
      if (options.maxFrames > 0 && summary.framesProcessed >= options.maxFrames && !stopping)
        stop();
    }
    const Clock::time_point now = Clock::now();
    if (onStats && now - statsAt >= std::chrono::seconds(1)) {
      const double dt = std::chrono::duration<double>(now - statsAt).count();
      PipelineStats s;
      s.fpsIn = (framesIn - inAtStats) / dt;
      s.fpsProcessed = (summary.framesProcessed - processedAtStats) / dt;
      s.droppedSource = droppedSource;
      s.droppedPipeline = mailbox.overwritten();
      s.latencyMedianMs = median(secondLatencies);
      onStats(s);
      statsAt = now;
      inAtStats = framesIn;
      processedAtStats = summary.framesProcessed;
      secondLatencies.clear();
    }
  }
  stopping = true;
  mailbox.close();
  capture.join();
  worker.join();
  summary.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  summary.framesIn = framesIn;
  summary.droppedSource = droppedSource;
  summary.droppedPipeline = mailbox.overwritten();
  summary.latencyMedianMs = median(latencies);
  summary.sourceFailed = sourceFailed || !detectError.empty();
  summary.error = detectError.empty() ? sourceError : detectError;
  return summary;
}

}  // namespace dockring
