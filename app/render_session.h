// The render and record side of a run: draws each result's overlay once and hands the frame to
// every sink; with a window, it also acts on the operator's keys (pause, step, snapshot,
// record, quit).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "app/panel_feed.h"
#include "app/pipeline.h"
#include "ui/frame_sink.h"
#include "ui/window_input.h"

namespace dockring {

class WindowSink;

struct RenderOptions {
  // window, mp4:PATH, mkv:PATH, png:DIR, rtsp://HOST:PORT/PATH, none; "raw:" before one: the
  // frames as captured
  std::vector<std::string> sinks;
  std::string rtspAuthFile;       // USER:PASSWORD that rtsp:// sinks require of clients
  double fps = 30;                // the rate MP4s play at and the window is paced to
  bool paceWindow = true;         // wait out each frame period in the window (files at speed)
  OverlayLayers layers;           // what is drawn at the start
  bool overlay = true;            // draw any overlay at all
  std::string snapshotDir = ".";  // where 's' writes PNGs
  std::string recordDir = ".";    // where 'r' starts MP4s
  std::string sourceName;         // for the HUD and the panel
  std::vector<std::string> sourceNotes;  // the source's own (mode chosen), for the panel
  // The window's panel: shown at the start, the detector options its thresholds start from and
  // are handed to (null: the thresholds are not offered), where "save config" writes, the
  // tracker's coast length (misses shown as COASTING), and the widget map for scripts.
  bool panel = true;
  DetectorOptions detector;
  LiveDetectorOptions* liveDetector = nullptr;
  std::string configPath = "dockring_config.json";
  int coastFrames = 2;
  std::string widgetMapPath;
  CameraControls* camera = nullptr;  // the source's settings the panel offers, or null
};

class RenderSession {
 public:
  // Opens every sink; null with `error` naming the sink and the reason when one cannot be
  // opened (nothing has been captured yet then).
  static std::unique_ptr<RenderSession> open(const RenderOptions& options, std::string* error);
  ~RenderSession();

  // Draws and shows one result. False when the run should stop: the operator quit or a sink
  // failed (error() says which and why).
  bool present(const FrameResult& result);

  // The pipeline's once-a-second figures, for the panel.
  void setStats(const PipelineStats& stats);

  // Closes every sink; false when one failed to finish.
  bool close();

  bool wantsArcs() const { return !sinks_.empty() || window_ != nullptr; }
  const std::string& error() const { return error_; }
  // What the sinks wrote, for the summary ("mp4:out.mp4 (300 frames)").
  std::vector<std::string> outputs() const;
  // Notes said once (padding to even sizes).
  std::vector<std::string> notes() const;

 private:
  RenderSession() = default;
  std::vector<std::string> hudLines(const FrameResult& r) const;
  bool handleRequests(const FrameResult& r);
  void applyThresholds(DisplayControls* controls);
  void applyCameraRequests(DisplayControls* controls);
  // The panel's values for the frame `panelFeed_` was given last.
  PanelView panelView() const;
  void saveConfig();
  void annotate(const FrameResult& r, const OverlayLayers& layers);

  RenderOptions options_;
  std::vector<std::unique_ptr<FrameSink>> sinks_;
  std::vector<bool> rawSinks_;             // per sink: the frames as captured, not annotated
  std::unique_ptr<FrameSink> windowSink_;  // owns the window
  WindowSink* window_ = nullptr;           // the same, for its controls
  std::unique_ptr<FrameSink> recording_;   // started with 'r'
  DisplayControls headless_;               // the controls when there is no window
  cv::Mat annotated_;
  double fps_ = 0;  // processed frames per second, smoothed
  std::chrono::steady_clock::time_point lastDone_;
  int64_t framesShown_ = 0;
  std::string error_;
  std::unique_ptr<PanelFeed> panelFeed_;  // with a window
  DetectorOptions detector_;              // the options the panel last handed over
  std::string lastSaved_;
  std::string windowSummary_;  // kept past the window's close, for outputs()
};

}  // namespace dockring
