// What the window's panel shows, gathered from the run's results: the track's state, the last
// seconds' history and the latency percentiles. Runs on the render thread.
#pragma once

#include <chrono>
#include <deque>
#include <string>

#include "app/pipeline.h"
#include "ui/window_panel.h"

namespace dockring {

class PanelFeed {
 public:
  // `coastFrames`: the tracker's (TrackingOptions::coastFrames): misses up to it are COASTING.
  PanelFeed(std::string source, int coastFrames, double historySeconds = 20);

  // Adds a shown frame's result.
  void add(const FrameResult& r);
  // The once-a-second figures of the pipeline.
  void setStats(const PipelineStats& stats);

  // The panel's values for the last result added; `recording` and `lastSaved` as given.
  PanelView view(const std::string& recording, const std::string& lastSaved) const;

 private:
  struct Sample {
    std::chrono::steady_clock::time_point at;
    bool found = false;
    float x = 0, y = 0, size = 0, latencyMs = 0;
  };

  std::string source_;
  int coastFrames_ = 2;
  std::chrono::duration<double> span_;
  std::deque<Sample> samples_;
  PanelView last_;
  bool sizeIsRange_ = false;
  int64_t sinceRing_ = -1;  // frames since the last ring, -1 before the first
  PipelineStats stats_;
};

}  // namespace dockring
