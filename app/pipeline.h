// The live pipeline: a capture thread reads the source and hands frames through a one-slot
// mailbox to a detector worker; results come back, in order, to the caller's thread (the
// render and record side).
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "capture/frame_source.h"
#include "detector/detector.h"
#include "detector/tracking.h"
#include "pose/pose_track.h"

namespace dockring {

// Detector options changed during a run (the operator's panel), handed to the worker, which
// takes them before its next frame.
class LiveDetectorOptions {
 public:
  void set(const DetectorOptions& options);
  // The options set since version `*seen` into `out`, and true; false when none are newer.
  bool takeNewer(uint64_t* seen, DetectorOptions* out) const;

 private:
  mutable std::mutex mutex_;
  DetectorOptions options_;
  std::atomic<uint64_t> version_{0};  // read without the lock: the worker asks every frame
};

struct PipelineOptions {
  DetectMode mode = DetectMode::Ring;
  bool track = true;  // ring mode: search around the last ring first (RingTracker)
  DetectorOptions detector;
  TrackingOptions tracking;
  int64_t maxFrames = 0;  // stop after this many processed frames, 0 = no bound
  double maxSeconds = 0;  // stop after this long, 0 = no bound
  bool keepArcs = true;   // copy the frame's arcs into each result (for drawing)
  // Live sources: frames that may wait for the detector. Two ride out one slow frame (a first
  // frame, a fallback to the full search) at a cost of one frame period of latency, and only then.
  int liveSlots = 2;
  const std::atomic<bool>* stop = nullptr;  // set elsewhere (a signal) to end the run
  // When set, newer detector options found here replace `detector` from the next frame on.
  const LiveDetectorOptions* liveDetector = nullptr;
  // With a calibrated camera (--camera, --ring-radius): each reported ellipse's pose, computed
  // on the worker by a copy of this track. A frame the calibration does not fit ends the run.
  std::optional<PoseTrack> pose;

  std::string Check() const;
};

// One processed frame.
struct FrameResult {
  int64_t index = 0;  // processed frames before this one
  Frame frame;
  Detection detection;
  ArcSet arcs;                             // in frame coordinates; empty unless keepArcs
  TrackSearch search = TrackSearch::Full;  // how the tracker found its answer
  std::chrono::steady_clock::time_point done;
  double latencyMs = 0;         // from leaving the source to the detection's end
  int64_t droppedSource = 0;    // frames the source lost so far (sequence gaps)
  int64_t droppedPipeline = 0;  // frames dropped unread from the mailbox so far
  // With options.pose: one per reported ellipse (none where the cone gave no pose), the ring's
  // closing speed, and whether this frame first scaled the intrinsics to the frame's size.
  std::vector<std::optional<RingPose>> poses;
  std::optional<double> closingSpeed;
  bool poseScaled = false;
};

// Once a second, over that second.
struct PipelineStats {
  double fpsIn = 0, fpsProcessed = 0;
  int64_t droppedSource = 0, droppedPipeline = 0;  // totals
  double latencyMedianMs = 0;
};

struct RunSummary {
  int64_t framesIn = 0, framesProcessed = 0, found = 0;
  int64_t droppedSource = 0, droppedPipeline = 0;
  double seconds = 0;
  double latencyMedianMs = 0;
  bool sourceFailed = false;  // ended on a source error or a frame the detector refused
  std::string error;
  bool interrupted = false;  // ended by the stop flag, a bound, or the consumer
};

// Runs `source` through the detector until it ends, fails, a bound is reached, the stop flag is
// set or `onResult` returns false. `onResult` and `onStats` run on the calling thread.
RunSummary runPipeline(FrameSource& source, const PipelineOptions& options,
                       const std::function<bool(const FrameResult&)>& onResult,
                       const std::function<void(const PipelineStats&)>& onStats = {});

}  // namespace dockring
