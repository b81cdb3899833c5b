#include "bench/stage_bench.h"

#include "pose/pose_track.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "detector/tracking.h"
#ifdef DOCKRING_HAVE_XIMGPROC
#include <opencv2/ximgproc/edge_drawing.hpp>
#endif

namespace dockring {

namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

double quantile95(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[std::min(v.size() - 1, static_cast<size_t>(0.95 * v.size()))];
}

template <typename F>
double timeMs(F&& f) {
  const auto t = Clock::now();
  f();
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

// The frame as the detector and the tracker are timed on it: gray, converted outside the clock.
void toGray(const cv::Mat& frame, cv::Mat* gray) {
  if (frame.channels() == 3) {
    cv::cvtColor(frame, *gray, cv::COLOR_BGR2GRAY);
  } else {
    *gray = frame;
  }
}

const char* const kRows[] = {"edges", "arcs",  "grouping",  "fit",     "validate", "refine",
                             "total", "canny", "edcircles", "tracked", "pose"};

}  // namespace

bool edCirclesAvailable() {
#ifdef DOCKRING_HAVE_XIMGPROC
  return true;
#else
  return false;
#endif
}

std::vector<FrameTimes> timeFrames(const std::vector<cv::Mat>& frames,
                                   const std::vector<FrameTruth>& truths, const BenchOptions& o) {
  EllipseDetector detector(o.detector);
  std::vector<FrameTimes> out;
  cv::Mat gray, edges;
  // The floor at the thresholds the mode edges its frames with.
  const bool all = o.mode == DetectMode::All;
  const double cannyLow = all ? o.detector.all.cannyLow : o.detector.edges.cannyLow;
  const double cannyHigh = all ? o.detector.all.cannyHigh : o.detector.edges.cannyHigh;
#ifdef DOCKRING_HAVE_XIMGPROC
  cv::Ptr<cv::ximgproc::EdgeDrawing> ed = cv::ximgproc::createEdgeDrawing();
  std::vector<cv::Vec6d> ellipses;
#endif
  for (size_t i = 0; i < frames.size(); ++i) {
    toGray(frames[i], &gray);
    std::map<std::string, std::vector<double>> samples;
    FrameTimes ft;
    const Detection warm = detector.detect(gray, o.mode);  // also warms the buffers for this size
    if (!warm.ellipses.empty()) ft.full = warm.ellipses[0].ellipse;
    if (i < truths.size()) ft.truth = truths[i];
    for (int r = 0; r < o.repetitions; ++r) {
      const StageTimes t = detector.detect(gray, o.mode).ms;
      samples["edges"].push_back(t.edges);
      samples["arcs"].push_back(t.arcs);
      samples["grouping"].push_back(t.grouping);
      samples["fit"].push_back(t.fit);
      samples["validate"].push_back(t.validate);
      samples["refine"].push_back(t.refine);
      samples["total"].push_back(t.total);
      samples["canny"].push_back(
          timeMs([&] { cv::Canny(gray, edges, cannyLow, cannyHigh, 3, true); }));
#ifdef DOCKRING_HAVE_XIMGPROC
      samples["edcircles"].push_back(timeMs([&] {
        ed->detectEdges(gray);
        ed->detectEllipses(ellipses);
      }));
#endif
    }
    ft.size = gray.size();
    for (auto& [name, v] : samples) ft.ms[name] = median(v);
    out.push_back(ft);
  }
  return out;
}

namespace {

void countFound(const FrameTruth& truth, const std::optional<Ellipse>& answer, FoundCounts* c) {
  if (!truth.known) return;
  if (!truth.ring) {
    ++c->negatives;
    c->falseAlarms += answer.has_value();
    return;
  }
  ++c->positives;
  c->found += answer && ellipseIoU(*answer, *truth.ring) >= 0.8;
}

SizeSummary summarize(cv::Size size, const std::vector<const FrameTimes*>& list) {
  SizeSummary s;
  s.size = size;
  s.frames = static_cast<int>(list.size());
  for (const FrameTimes* t : list) {
    countFound(t->truth, t->full, &s.full);
    if (!t->ms.count("tracked")) continue;
    countFound(t->truth, t->tracked, &s.tracked);
    ++s.searches[static_cast<int>(t->search)];
  }
  {
    for (const char* row : kRows) {
      std::vector<double> v;
      for (const FrameTimes* t : list) {
        auto it = t->ms.find(row);
        if (it != t->ms.end()) v.push_back(it->second);
      }
      if (v.empty()) continue;
      double sum = 0;
      for (double x : v) sum += x;
      s.mean[row] = sum / v.size();
      s.p95[row] = quantile95(v);
    }
  }
  return s;
}

}  // namespace

void addTrackingTimes(const std::vector<cv::Mat>& frames, const BenchOptions& o,
                      std::vector<FrameTimes>* times) {
  cv::Mat gray;
  RingTracker tracker(o.detector);
  // One sequence (a run of frames of one size) at a time, all its repetitions in turn, each from
  // a reset: the first repetition warms the tracker's buffers for the size, as timeFrames' warm
  // detection does the full frame's, and the median keeps a warm one. The frames gray, as there.
  for (size_t begin = 0, end = 0; begin < frames.size(); begin = end) {
    end = begin + 1;
    while (end < frames.size() && frames[end].size() == frames[begin].size()) ++end;
    std::vector<std::vector<double>> samples(end - begin);
    for (int r = 0; r < o.repetitions; ++r) {
      tracker.reset();
      for (size_t i = begin; i < end; ++i) {
        toGray(frames[i], &gray);
        const Detection d = tracker.track(gray);
        samples[i - begin].push_back(d.ms.total);
        if (r == 0) {
          (*times)[i].tracked =
              d.ellipses.empty() ? std::nullopt : std::optional<Ellipse>(d.ellipses[0].ellipse);
          (*times)[i].search = tracker.answeredBy();
        }
      }
    }
    for (size_t i = begin; i < end; ++i) (*times)[i].ms["tracked"] = median(samples[i - begin]);
  }
}

void addPoseTimes(const std::vector<cv::Mat>& frames, const std::vector<CameraModel>& cameras,
                  double ringRadius, const BenchOptions& o, std::vector<FrameTimes>* times) {
  RingPoseOptions pose;
  pose.ringRadius = ringRadius;
  std::vector<std::vector<double>> samples(frames.size());
  for (int r = 0; r < o.repetitions; ++r) {
    std::optional<PoseTrack> track;
    for (size_t i = 0; i < frames.size() && i < cameras.size(); ++i) {
      if (!track || frames[i].size() != frames[i - 1].size()) track.emplace(cameras[i], pose);
      std::string reason;
      bool scaled = false;
      const std::optional<Ellipse>& ring = (*times)[i].full;
      if (!ring || !track->matchFrame(frames[i].size(), &reason, &scaled)) {
        samples[i].push_back(0);
        continue;
      }
      DetectedEllipse d;
      d.ellipse = *ring;
      samples[i].push_back(timeMs([&] { track->update(frames[i], d, i / 30.0); }));
    }
  }
  for (size_t i = 0; i < frames.size(); ++i) {
    if (!samples[i].empty()) (*times)[i].ms["pose"] = median(samples[i]);
  }
}

std::vector<SizeSummary> summarizeBySize(const std::vector<FrameTimes>& times) {
  std::map<std::pair<int, int>, std::vector<const FrameTimes*>> bySize;
  std::vector<const FrameTimes*> all;
  for (const auto& t : times) {
    bySize[{t.size.width, t.size.height}].push_back(&t);
    all.push_back(&t);
  }
  std::vector<SizeSummary> out;
  // Many sizes (a photo collection): one summary over all frames instead of one per size.
  if (bySize.size() > kMaxSizeTables) return {summarize(cv::Size(0, 0), all)};
  for (const auto& [wh, list] : bySize)
    out.push_back(summarize(cv::Size(wh.first, wh.second), list));
  return out;
}

std::string benchMarkdown(const std::vector<SizeSummary>& summary, const BenchOptions& o) {
  std::ostringstream md;
  char buf[160];
  md << (o.threads == 1 ? std::string("Single thread")
                        : std::to_string(o.threads) + " OpenCV threads")
     << ", " << o.repetitions << " repetitions per frame (median kept), "
     << (o.mode == DetectMode::Ring ? "ring" : "all-ellipses") << " mode.\n";
  for (const SizeSummary& s : summary) {
    if (s.size.area() > 0) {
      md << "\n### " << s.size.width << "x" << s.size.height;
    } else {
      md << "\n### all sizes";
    }
    md << " (" << s.frames << " frames)\n\n"
       << "| stage (paper's Table 1) | mean ms | p95 ms |\n|---|---|---|\n";
    const std::pair<const char*, const char*> labels[] = {
        {"edges", "edge detection"},
        {"arcs", "arc detection and classification"},
        {"grouping", "arc grouping"},
        {"fit", "parameter estimation"},
        {"validate", "validity verification"},
        {"refine", "sub-pixel refinement"},
        {"total", "**total**"},
        {"canny", "cv::Canny alone (floor)"},
        {"edcircles", "EDCircles (peer)"},
        {"tracked", "total, tracking (prediction first)"},
        {"pose", "ring pose (--camera), frames without a ring at 0"}};
    for (const auto& [key, label] : labels) {
      if (!s.mean.count(key)) continue;
      std::snprintf(buf, sizeof buf, "| %s | %.3f | %.3f |\n", label, s.mean.at(key),
                    s.p95.at(key));
      md << buf;
    }
    const double total = s.mean.at("total");
    std::snprintf(buf, sizeof buf, "\ndetector / Canny: mean %.2fx, p95 %.2fx\n",
                  total / s.mean.at("canny"), s.p95.at("total") / s.p95.at("canny"));
    md << buf;
    if (s.mean.count("edcircles")) {
      std::snprintf(buf, sizeof buf, "EDCircles / detector: mean %.2fx\n",
                    s.mean.at("edcircles") / total);
      md << buf;
    }
    if (s.mean.count("tracked")) {
      std::snprintf(buf, sizeof buf, "full frame / tracking: mean %.2fx\n",
                    total / s.mean.at("tracked"));
      md << buf;
      const double n = std::max(1, s.frames);
      std::snprintf(buf, sizeof buf,
                    "tracking's last search of a frame: along the normals %.1f %%, a window "
                    "%.1f %%, a quick look %.1f %%, the full frame %.1f %%\n",
                    100.0 * s.searches[2] / n, 100.0 * s.searches[1] / n, 100.0 * s.searches[3] / n,
                    100.0 * s.searches[0] / n);
      md << buf;
    }
    if (s.mean.count("pose")) {
      std::snprintf(buf, sizeof buf, "pose / detector: mean +%.1f %%",
                    100 * s.mean.at("pose") / total);
      md << buf;
      if (s.mean.count("tracked")) {
        std::snprintf(buf, sizeof buf, ", pose / tracking: mean +%.1f %%",
                      100 * s.mean.at("pose") / s.mean.at("tracked"));
        md << buf;
      }
      md << "\n";
    }
    if (s.full.positives > 0) {
      std::snprintf(buf, sizeof buf,
                    "found (IoU >= 0.8): full frame %d / %d (%.1f %%), %d false on %d negatives",
                    s.full.found, s.full.positives, s.full.rate(), s.full.falseAlarms,
                    s.full.negatives);
      md << buf;
      if (s.tracked.positives > 0) {
        std::snprintf(buf, sizeof buf, "; tracking %d (%.1f %%), %d false", s.tracked.found,
                      s.tracked.rate(), s.tracked.falseAlarms);
        md << buf;
      }
      md << "\n";
    }
  }
  return md.str();
}

nlohmann::ordered_json benchJson(const std::vector<SizeSummary>& summary, const BenchOptions& o) {
  nlohmann::ordered_json j;
  j["repetitions"] = o.repetitions;
  j["mode"] = o.mode == DetectMode::Ring ? "ring" : "all";
  j["threads"] = o.threads;
  j["sizes"] = nlohmann::ordered_json::array();
  for (const SizeSummary& s : summary) {
    nlohmann::ordered_json e;
    e["width"] = s.size.width;
    e["height"] = s.size.height;
    e["frames"] = s.frames;
    e["mean_ms"] = s.mean;
    e["p95_ms"] = s.p95;
    e["detector_over_canny"] = s.mean.at("total") / s.mean.at("canny");
    if (s.mean.count("edcircles")) {
      e["edcircles_over_detector"] = s.mean.at("edcircles") / s.mean.at("total");
    }
    if (s.mean.count("tracked")) {
      e["full_over_tracking"] = s.mean.at("total") / s.mean.at("tracked");
      e["tracking_searches"] = {{"profile", s.searches[2]},
                                {"window", s.searches[1]},
                                {"quick", s.searches[3]},
                                {"full", s.searches[0]}};
    }
    if (s.full.positives > 0) {
      e["found_percent"] = {{"full", s.full.rate()}};
      e["false_alarms"] = {{"full", s.full.falseAlarms}};
      if (s.tracked.positives > 0) {
        e["found_percent"]["tracking"] = s.tracked.rate();
        e["false_alarms"]["tracking"] = s.tracked.falseAlarms;
      }
    }
    j["sizes"].push_back(e);
  }
  return j;
}

}  // namespace dockring
