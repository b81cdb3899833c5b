// Times the detector stage by stage beside the floor every edge-based detector pays (cv::Canny
// alone, same thresholds) and a public peer (EDCircles, cv::ximgproc::EdgeDrawing), on the same
// frames, single thread, several repetitions, medians per frame.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "detector/detector.h"

namespace dockring {

struct BenchOptions {
  int repetitions = 5;  // per frame; the median of them is kept
  DetectMode mode = DetectMode::Ring;
  DetectorOptions detector;
};

// Per-frame medians of every timed quantity, milliseconds.
struct FrameTimes {
  cv::Size size;
  std::map<std::string, double> ms;  // edges, arcs, grouping, fit, validate, refine, total,
                                     // canny, edcircles, tracked
};

// Mean and 95th percentile of each quantity over the frames of one size.
struct SizeSummary {
  cv::Size size;  // 0x0: all frames together
  int frames = 0;
  std::map<std::string, double> mean, p95;
};

// True when EDCircles was compiled in (OpenCV contrib's ximgproc found).
bool edCirclesAvailable();

std::vector<FrameTimes> timeFrames(const std::vector<cv::Mat>& frames, const BenchOptions& o);

// Adds "tracked": the RingTracker's time per frame, the frames taken in order as a video (a new
// sequence where the size changes), median over o.repetitions passes.
void addTrackingTimes(const std::vector<cv::Mat>& frames, const BenchOptions& o,
                      std::vector<FrameTimes>* times);

// One summary per image size; with more than kMaxSizeTables sizes, one over all frames.
constexpr size_t kMaxSizeTables = 6;
std::vector<SizeSummary> summarizeBySize(const std::vector<FrameTimes>& times);

// The report: a markdown table per size with the ratios, and the same as JSON.
std::string benchMarkdown(const std::vector<SizeSummary>& summary, const BenchOptions& o);
nlohmann::ordered_json benchJson(const std::vector<SizeSummary>& summary, const BenchOptions& o);

}  // namespace dockring
