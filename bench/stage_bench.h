// Times the detector stage by stage beside the floor every edge-based detector pays (cv::Canny
// alone, same thresholds) and a public peer (EDCircles, cv::ximgproc::EdgeDrawing), on the same
// frames, single thread, several repetitions, medians per frame.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "detector/detector.h"
#include "detector/tracking.h"
#include "pose/camera_model.h"

namespace dockring {

struct BenchOptions {
  int repetitions = 5;  // per frame; the median of them is kept
  DetectMode mode = DetectMode::Ring;
  DetectorOptions detector;
  int threads = 1;  // OpenCV threads the caller set for the timings (reported, not set here)
};

// What is known of a frame's ring: synth frames know it (or its absence), images do not.
struct FrameTruth {
  bool known = false;
  std::optional<Ellipse> ring;  // none on a negative frame
};

// Per-frame medians of every timed quantity, milliseconds, and what each way answered.
struct FrameTimes {
  cv::Size size;
  std::map<std::string, double> ms;        // edges, arcs, grouping, fit, validate, refine, total,
                                           // canny, edcircles, tracked, pose
  std::optional<Ellipse> full;             // the ring of the full-frame detection
  std::optional<Ellipse> tracked;          // the ring the tracker gave (with tracking times)
  TrackSearch search = TrackSearch::Full;  // how the tracker found it
  FrameTruth truth;
};

// Found rates against the truth (IoU >= 0.8), over the frames whose truth is known.
struct FoundCounts {
  int positives = 0, negatives = 0;  // frames with and without the ring
  int found = 0, falseAlarms = 0;    // right rings; rings reported on negative frames
  double rate() const { return positives ? 100.0 * found / positives : 0.0; }
};

// Mean and 95th percentile of each quantity over the frames of one size.
struct SizeSummary {
  cv::Size size;  // 0x0: all frames together
  int frames = 0;
  std::map<std::string, double> mean, p95;
  FoundCounts full, tracked;                   // positives == 0: no truth known
  std::array<int, 4> searches = {0, 0, 0, 0};  // frames by the tracker's last search (TrackSearch)
};

// True when EDCircles was compiled in (OpenCV contrib's ximgproc found).
bool edCirclesAvailable();

// Times every frame; truths (empty, or one per frame) are kept for the found rates.
std::vector<FrameTimes> timeFrames(const std::vector<cv::Mat>& frames,
                                   const std::vector<FrameTruth>& truths, const BenchOptions& o);

// Adds "tracked": the RingTracker's time per frame on the gray frames, taken in order as a video
// (a new sequence where the size changes), median over o.repetitions passes of each sequence from
// a reset, the tracker's buffers kept between them (as a live tracker's are).
void addTrackingTimes(const std::vector<cv::Mat>& frames, const BenchOptions& o,
                      std::vector<FrameTimes>* times);

// Adds "pose": the ring pose's time per frame (pose/pose_track.h) on the full-frame detection's
// ring, the frames in order as a video with the camera `cameras[i]` (frames without one or
// without a ring cost 0), median over o.repetitions passes.
void addPoseTimes(const std::vector<cv::Mat>& frames, const std::vector<CameraModel>& cameras,
                  double ringRadius, const BenchOptions& o, std::vector<FrameTimes>* times);

// One summary per image size; with more than kMaxSizeTables sizes, one over all frames.
constexpr size_t kMaxSizeTables = 6;
std::vector<SizeSummary> summarizeBySize(const std::vector<FrameTimes>& times);

// The report: a markdown table per size with the ratios, and the same as JSON.
std::string benchMarkdown(const std::vector<SizeSummary>& summary, const BenchOptions& o);
nlohmann::ordered_json benchJson(const std::vector<SizeSummary>& summary, const BenchOptions& o);

}  // namespace dockring
