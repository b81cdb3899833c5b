#include "app/render_session.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <opencv2/imgproc.hpp>

#include "app/config_file.h"
#include "app/detect_command.h"
#include "ui/video_file_sink.h"
#ifdef DOCKRING_HAVE_RTSP
#include "ui/rtsp_sink.h"
#endif
#include "ui/window_sink.h"

namespace dockring {

namespace {

// The rtsp:// sink, serving from now on; null with `error` when it cannot (no credentials, a
// port in use, a build without gst-rtsp-server).
std::unique_ptr<FrameSink> openRtspSink(const std::string& spec, const RenderOptions& options,
                                        std::string* error) {
#ifdef DOCKRING_HAVE_RTSP
  if (options.rtspAuthFile.empty()) {
    *error = spec + ": needs --rtsp-auth FILE (one line USER:PASSWORD): no stream without a login";
    return nullptr;
  }
  RtspCredentials credentials;
  if (!readRtspCredentials(options.rtspAuthFile, &credentials, error)) return nullptr;
  std::unique_ptr<RtspSink> sink = RtspSink::open(spec, options.fps, credentials, error);
  if (sink) {
    std::fprintf(stderr, "%s: serving H.264 to clients that log in as %s\n",
                 sink->describe().c_str(), credentials.user.c_str());
  }
  return sink;
#else
  (void)options;
  *error = spec + ": this build has no RTSP sink (gst-rtsp-server was not found)";
  return nullptr;
#endif
}

}  // namespace

std::unique_ptr<RenderSession> RenderSession::open(const RenderOptions& options,
                                                   std::string* error) {
  auto session = std::unique_ptr<RenderSession>(new RenderSession);
  session->options_ = options;
  session->headless_.layers = options.layers;
  session->headless_.overlay = options.overlay;
  for (const std::string& sinkSpec : options.sinks) {
    // "raw:" in front: this sink gets the frames as captured, whatever the overlay.
    const bool raw = sinkSpec.rfind("raw:", 0) == 0;
    const std::string spec = raw ? sinkSpec.substr(4) : sinkSpec;
    if (raw && (spec == "window" || spec == "none")) {
      *error = sinkSpec + ": raw: goes before mp4:, mkv:, png: or rtsp://";
      return nullptr;
    }
    if (spec == "window") {
#ifdef DOCKRING_HAVE_WINDOW
      std::string why;
      WindowOptions windowOptions;
      windowOptions.title = "dockring: " + options.sourceName;
      windowOptions.fps = options.paceWindow ? options.fps : 0.0;
      windowOptions.panel = options.panel;
      windowOptions.widgetMapPath = options.widgetMapPath;
      std::unique_ptr<WindowSink> window = WindowSink::open(windowOptions, &why);
      if (!window) {
        *error = "window: " + why;
        return nullptr;
      }
      session->window_ = window.get();
      session->windowSink_ = std::move(window);
      session->window_->controls().layers = options.layers;
      session->window_->controls().overlay = options.overlay;
      session->window_->controls().thresholds = thresholdsOf(options.detector);
      session->detector_ = options.detector;
      session->panelFeed_ = std::make_unique<PanelFeed>(options.sourceName, options.coastFrames);
      continue;
#else
      *error = "window: this build has no window sink (GLFW was not found)";
      return nullptr;
#endif
    }
    if (spec.rfind("rtsp://", 0) == 0) {
      std::unique_ptr<FrameSink> rtsp = openRtspSink(spec, options, error);
      if (!rtsp) return nullptr;
      session->sinks_.push_back(std::move(rtsp));
      session->rawSinks_.push_back(raw);
      continue;
    }
    std::unique_ptr<FrameSink> sink = makeFileSink(spec, options.fps, error);
    if (!sink) return nullptr;
    if (spec != "none") {
      session->sinks_.push_back(std::move(sink));
      session->rawSinks_.push_back(raw);
    }
  }
  return session;
}

RenderSession::~RenderSession() {
  close();
}

std::vector<std::string> RenderSession::hudLines(const FrameResult& r) const {
  char line[200];
  std::vector<std::string> lines;
  std::snprintf(line, sizeof line, "%s  frame %lld (seq %lld)", options_.sourceName.c_str(),
                static_cast<long long>(r.index), static_cast<long long>(r.frame.sequence));
  lines.push_back(line);
  std::snprintf(line, sizeof line, "%.1f fps  latency %.1f ms  dropped %lld source / %lld pipeline",
                fps_, r.latencyMs, static_cast<long long>(r.droppedSource),
                static_cast<long long>(r.droppedPipeline));
  lines.push_back(line);
  if (r.detection.ellipses.empty()) {
    lines.push_back("no ring");
  } else {
    const DetectedEllipse& d = r.detection.ellipses[0];
    const Ellipse e = canonicalEllipse(d.ellipse);
    std::snprintf(line, sizeof line, "ring (%.1f, %.1f)  a %.1f  b %.1f  %.1f deg  score %.2f  %s",
                  e.x, e.y, e.a, e.b, e.angleRad * 180 / M_PI, d.quality,
                  trackSearchName(r.search));
    lines.push_back(line);
  }
  if (!r.poses.empty() && r.poses[0]) {
    const RingPose& p = *r.poses[0];
    const CirclePose& best = p.solutions[0].pose;
    char closing[32] = "-";
    if (r.closingSpeed) std::snprintf(closing, sizeof closing, "%.2f m/s", *r.closingSpeed);
    std::snprintf(line, sizeof line, "range %.3f m  tilt %.1f deg  closing %s  %s",
                  best.position.norm(), tiltDegrees(best), closing,
                  p.ambiguous ? "ambiguous" : poseChoiceName(p.choice));
    lines.push_back(line);
  }
  const StageTimes& ms = r.detection.ms;
  std::snprintf(line, sizeof line,
                "ms: edges %.2f arcs %.2f group %.2f fit %.2f valid %.2f refine %.2f = %.2f",
                ms.edges, ms.arcs, ms.grouping, ms.fit, ms.validate, ms.refine, ms.total);
  lines.push_back(line);
  return lines;
}

namespace {
bool sameLayers(const OverlayLayers& a, const OverlayLayers& b) {
  return a.ellipse == b.ellipse && a.chosenArcs == b.chosenArcs && a.allArcs == b.allArcs &&
         a.hud == b.hud;
}
}  // namespace

void RenderSession::annotate(const FrameResult& r, const OverlayLayers& layers) {
  if (r.frame.image.channels() == 1) {
    cv::cvtColor(r.frame.image, annotated_, cv::COLOR_GRAY2BGR);
  } else {
    r.frame.image.copyTo(annotated_);
  }
  drawOverlay(r.detection, r.arcs, layers, hudLines(r), &annotated_);
  if (layers.ellipse && !r.poses.empty() && r.poses[0]) {
    const PoseSolution& s = r.poses[0]->solutions[0];
    drawPoseMarks(
        {{s.centrePixel.x(), s.centrePixel.y()}, {s.normalTipPixel.x(), s.normalTipPixel.y()}},
        &annotated_);
  }
}

bool RenderSession::present(const FrameResult& r) {
  if (framesShown_ > 0) {
    const double dt = std::chrono::duration<double>(r.done - lastDone_).count();
    if (dt > 0) fps_ = fps_ == 0 ? 1 / dt : 0.9 * fps_ + 0.1 / dt;
  }
  lastDone_ = r.done;
  ++framesShown_;
  DisplayControls& controls = window_ ? window_->controls() : headless_;
  annotate(r, effectiveLayers(controls));
  for (size_t i = 0; i < sinks_.size(); ++i) {
    if (!sinks_[i]->write(rawSinks_[i] ? r.frame.image : annotated_)) {
      error_ = sinks_[i]->describe() + ": " + sinks_[i]->error();
      return false;
    }
    const std::string notice = sinks_[i]->takeNotice();
    if (!notice.empty()) std::fprintf(stderr, "%s\n", notice.c_str());
  }
  if (recording_ && !recording_->write(annotated_)) {
    error_ = recording_->describe() + ": " + recording_->error();
    return false;
  }
#ifdef DOCKRING_HAVE_WINDOW
  if (window_) {
    panelFeed_->add(r);
    window_->setPanel(panelView());
    window_->write(annotated_);
    if (!handleRequests(r)) return false;
    // Paused: the pipeline waits here (files: nothing is read; live: the newest frame wins).
    OverlayLayers drawn = effectiveLayers(controls);
    while (controls.paused && !controls.stepOne && !controls.quit) {
      window_->waitEvents(0.05);
      if (!handleRequests(r)) return false;
      window_->setPanel(panelView());
      // A layer toggled while paused redraws the paused frame.
      if (!sameLayers(effectiveLayers(controls), drawn)) {
        drawn = effectiveLayers(controls);
        annotate(r, drawn);
        window_->show(annotated_);
      }
    }
    controls.stepOne = false;
    return !controls.quit;
  }
#endif
  return true;
}

PanelView RenderSession::panelView() const {
  PanelView view = panelFeed_->view(recording_ ? recording_->describe() : "", lastSaved_);
  view.sourceNotes = options_.sourceNotes;
  if (options_.camera) {
    for (const CameraControl& c : options_.camera->list())
      view.camera.push_back({c.name, c.minimum, c.maximum, c.step, c.value, c.onOff});
  }
  return view;
}

void RenderSession::applyCameraRequests(DisplayControls* controls) {
  if (options_.camera) {
    for (const auto& [name, value] : controls->cameraRequests)
      options_.camera->request(name, value);
    for (const std::string& problem : options_.camera->takeProblems())
      std::fprintf(stderr, "camera: %s\n", problem.c_str());
  }
  controls->cameraRequests.clear();
}

void RenderSession::setStats(const PipelineStats& stats) {
  if (panelFeed_) panelFeed_->setStats(stats);
}

void RenderSession::applyThresholds(DisplayControls* controls) {
  controls->thresholdsChanged = false;
  DetectorOptions changed = detector_;
  dockring::applyThresholds(controls->thresholds, &changed);
  // Enter both commits and leaves the field: the second commit is the same values.
  const DetectorThresholds now = thresholdsOf(detector_), asked = thresholdsOf(changed);
  if (now.cannyLow == asked.cannyLow && now.cannyHigh == asked.cannyHigh &&
      now.inlierDistance == asked.inlierDistance && now.minSupport == asked.minSupport) {
    return;
  }
  if (const std::string problem = changed.Check(); !problem.empty() || !options_.liveDetector) {
    std::fprintf(stderr, "thresholds not changed: %s\n",
                 problem.empty() ? "this run's detector takes none" : problem.c_str());
    controls->thresholds = thresholdsOf(detector_);
    return;
  }
  detector_ = changed;
  options_.liveDetector->set(detector_);
  const DetectorThresholds& t = controls->thresholds;
  std::fprintf(stderr, "thresholds from the next frame: canny %.1f/%.1f, T_d %.2f, support %.2f\n",
               t.cannyLow, t.cannyHigh, t.inlierDistance, t.minSupport);
}

void RenderSession::saveConfig() {
  std::ofstream out(options_.configPath, std::ios::trunc);
  out << optionsToJson(detector_).dump(2) << "\n";
  out.flush();
  const bool ok = static_cast<bool>(out);
  lastSaved_ = ok ? options_.configPath : "";
  std::fprintf(stderr, "%s %s\n", ok ? "config saved:" : "cannot write config",
               options_.configPath.c_str());
}

bool RenderSession::handleRequests(const FrameResult& r) {
  DisplayControls& controls = window_ ? window_->controls() : headless_;
  if (controls.thresholdsChanged) applyThresholds(&controls);
  applyCameraRequests(&controls);
  if (controls.saveConfig) {
    controls.saveConfig = false;
    saveConfig();
  }
  namespace fs = std::filesystem;
  char name[64];
  if (controls.snapshot) {
    controls.snapshot = false;
    std::snprintf(name, sizeof name, "dockring_snapshot_%06lld.png",
                  static_cast<long long>(r.index));
    const std::string path = (fs::path(options_.snapshotDir) / name).string();
    const bool written = writeImageFile(path, annotated_);
    if (written) lastSaved_ = path;
    std::fprintf(stderr, "%s %s\n", written ? "snapshot:" : "cannot write snapshot", path.c_str());
  }
  if (controls.toggleRecord) {
    controls.toggleRecord = false;
    if (recording_) {
      recording_->close();
      std::fprintf(stderr, "recording stopped: %s\n", recording_->describe().c_str());
      recording_.reset();
    } else {
      std::snprintf(name, sizeof name, "dockring_recording_%06lld.mp4",
                    static_cast<long long>(r.index));
      std::string why;
      recording_ =
          VideoFileSink::open((fs::path(options_.recordDir) / name).string(), options_.fps, &why);
      std::fprintf(stderr, "%s%s\n", recording_ ? "recording: " : "cannot record: ",
                   recording_ ? recording_->describe().c_str() : why.c_str());
    }
  }
  return !controls.quit;
}

bool RenderSession::close() {
  bool ok = true;
  for (auto& sink : sinks_) ok = sink->close() && ok;
  if (recording_) ok = recording_->close() && ok;
  if (window_ && windowSummary_.empty()) {
    char summary[96];
    std::snprintf(summary, sizeof summary, "window (%lld frames drawn, median %.2f ms each)",
                  static_cast<long long>(window_->framesDrawn()), window_->medianDrawMs());
    windowSummary_ = summary;
  }
  if (windowSink_) windowSink_->close();
  return ok;
}

std::vector<std::string> RenderSession::outputs() const {
  std::vector<std::string> out;
  for (size_t i = 0; i < sinks_.size(); ++i) {
    const std::string raw = rawSinks_[i] ? "raw:" : "";
#ifdef DOCKRING_HAVE_RTSP
    if (const auto* rtsp = dynamic_cast<const RtspSink*>(sinks_[i].get())) {
      out.push_back(raw + rtsp->summary());
      continue;
    }
#endif
    out.push_back(raw + sinks_[i]->describe());
  }
  if (window_) out.push_back(windowSummary_.empty() ? "window" : windowSummary_);
  return out;
}

std::vector<std::string> RenderSession::notes() const {
  std::vector<std::string> out;
  for (const auto& sink : sinks_) {
    if (const auto* mp4 = dynamic_cast<const VideoFileSink*>(sink.get());
        mp4 && !mp4->note().empty()) {
      out.push_back(mp4->describe() + ": " + mp4->note());
    }
  }
  return out;
}

}  // namespace dockring
