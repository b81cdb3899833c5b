#include "app/run_command.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <ostream>

#include "app/camera_file.h"
#include "app/config_file.h"
#include "app/detection_json.h"
#include "app/detections_datagrams.h"
#include "app/pose_json.h"
#include "app/synth_command.h"
#include "capture/reconnecting_source.h"

namespace dockring {

namespace {

double secondsSince(std::chrono::steady_clock::time_point start,
                    std::chrono::steady_clock::time_point t) {
  return std::round(std::chrono::duration<double>(t - start).count() * 1e6) / 1e6;
}

// The name a frame goes by in the detections file: the path of a still image, else the frame's
// number as the name `dockring synth` gives the same frame, so `eval --truth` can score a run.
std::string frameName(const FrameResult& r) {
  if (!r.frame.name.empty()) return r.frame.name;
  char name[32];
  std::snprintf(name, sizeof name, "%04lld.png", static_cast<long long>(r.frame.sequence));
  return name;
}

bool parseControls(const std::vector<std::string>& texts, SourceOptions* o, std::string* error) {
  for (const std::string& t : texts) {
    const size_t eq = t.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == t.size()) {
      *error = "--ctrl " + t + ": expected name=value";
      return false;
    }
    o->controls.push_back({t.substr(0, eq), t.substr(eq + 1)});
  }
  return true;
}

void printStats(const std::string& source, const PipelineStats& s, std::ostream& err) {
  char line[256];
  std::snprintf(line, sizeof line,
                "%s: %.1f fps in, %.1f fps processed, dropped %lld at source, %lld in pipeline, "
                "latency median %.1f ms\n",
                source.c_str(), s.fpsIn, s.fpsProcessed, static_cast<long long>(s.droppedSource),
                static_cast<long long>(s.droppedPipeline), s.latencyMedianMs);
  err << line << std::flush;
}

}  // namespace

nlohmann::ordered_json runResultToJson(const FrameResult& r,
                                       std::chrono::steady_clock::time_point start) {
  nlohmann::ordered_json j;
  j["frame"] = r.index;
  j["sequence"] = r.frame.sequence;
  j["t_source"] = r.frame.timestamp;
  j["clock"] = frameClockName(r.frame.clock);
  j["t_capture"] = secondsSince(start, r.frame.received);
  j["t_done"] = secondsSince(start, r.done);
  j["latency_ms"] = std::round(r.latencyMs * 1000) / 1000;
  j["dropped_source"] = r.droppedSource;
  j["dropped_pipeline"] = r.droppedPipeline;
  j["search"] = trackSearchName(r.search);
  const nlohmann::ordered_json detection =
      detectionToJson(frameName(r), r.frame.image.cols, r.frame.image.rows, r.detection);
  for (auto it = detection.begin(); it != detection.end(); ++it) j[it.key()] = it.value();
  addPosesToJson(r.poses, r.closingSpeed, &j);
  return j;
}

int runRun(const RunArgs& args, const std::atomic<bool>* stop, std::ostream& out, std::ostream& err,
           RunOutcome* outcome) {
  RunOutcome unused;
  RunOutcome& o = outcome ? *outcome : unused;
  SourceOptions sourceOptions = args.sourceOptions;
  std::string error;
  if (!args.size.empty() && !parseSize(args.size, &sourceOptions.width, &sourceOptions.height)) {
    err << "dockring run: --size " << args.size << ": expected WxH, 16..8192 each\n";
    return 2;
  }
  if (!parseControls(args.controls, &sourceOptions, &error)) {
    err << "dockring run: " << error << "\n";
    return 2;
  }
  PipelineOptions pipeline;
  if (!loadCommandConfig("run", args.config, &pipeline.detector, err)) return 2;
  if (!openPoseTrack("run", args.camera, args.ringRadius, err, &pipeline.pose)) return 2;
  pipeline.mode = args.all ? DetectMode::All : DetectMode::Ring;
  pipeline.track = !args.all && !args.noTrack;
  pipeline.maxFrames = args.frames;
  pipeline.maxSeconds = args.duration;
  pipeline.stop = stop;
  if (const std::string problem = pipeline.Check(); !problem.empty()) {
    err << "dockring run: " << problem << "\n";
    return 2;
  }
  // Outputs are opened before the source, so a bad path costs no capture.
  std::string detectionsFile = args.detections;
  std::vector<std::unique_ptr<DetectionsDatagrams>> datagrams;
  for (const std::string& target : args.detectionsTo) {
    if (target.rfind("udp://", 0) == 0) {
      datagrams.push_back(DetectionsDatagrams::open(target, &error));
      if (!datagrams.back()) {
        err << "dockring run: --detections " << error << "\n";
        return 2;
      }
    } else if (detectionsFile.empty()) {
      detectionsFile = target;
    } else {
      err << "dockring run: --detections " << target << ": one file at most (and any udp://)\n";
      return 2;
    }
  }
  std::string reason;
  if (!detectionsFile.empty() && !outputPathWritable(detectionsFile, &reason)) {
    err << "dockring run: cannot write " << detectionsFile << " (" << reason << ")\n";
    return 2;
  }
  RenderOptions render;
  render.sinks = args.sinks;
  render.rtspAuthFile = args.rtspAuth;
  render.layers.allArcs = args.allArcs;
  render.layers.hud = !args.noHud;
  render.overlay = !args.noOverlay;
  render.snapshotDir = args.snapshotDir;
  render.recordDir = args.recordDir;
  render.sourceName = args.source;
  render.panel = !args.noPanel;
  render.detector = pipeline.detector;
  LiveDetectorOptions liveDetector;
  pipeline.liveDetector = &liveDetector;
  render.liveDetector = &liveDetector;
  render.coastFrames = pipeline.tracking.coastFrames;
  render.configPath = (std::filesystem::path(args.snapshotDir) / "dockring_config.json").string();
  // For scripts that click the panel (the window test): where each control lies.
  if (const char* map = std::getenv("DOCKRING_WIDGET_MAP")) render.widgetMapPath = map;
  for (std::string spec : args.sinks) {
    if (spec.rfind("raw:", 0) == 0) spec = spec.substr(4);
    const bool file = spec.rfind("mp4:", 0) == 0 || spec.rfind("mkv:", 0) == 0;
    if (file && !outputPathWritable(spec.substr(4), &reason)) {
      err << "dockring run: cannot write " << spec.substr(4) << " (" << reason << ")\n";
      return 2;
    }
  }
  std::unique_ptr<FrameSource> source = openSource(args.source, sourceOptions, &error);
  if (!source) {
    o.error = error;
    err << "dockring run: " << args.source << ": " << error << "\n";
    return 1;
  }
  for (const std::string& note : source->notes()) err << args.source << ": " << note << "\n";
  // The capture thread tells of losses and reconnections; the stats lines come from this one.
  std::mutex errMutex;
  if (args.reconnect > 0 && source->live()) {
    auto reopen = [uri = args.source, sourceOptions](std::string* why) {
      return openSource(uri, sourceOptions, why);
    };
    auto tell = [&err, &errMutex, uri = args.source](const std::string& event) {
      std::lock_guard<std::mutex> lock(errMutex);
      err << uri << ": " << event << "\n" << std::flush;
    };
    source = std::make_unique<ReconnectingSource>(std::move(source), reopen, args.reconnect, tell);
  }
  // Files play in the window at their own rate; MP4s keep the source's rate.
  render.fps = source->fps() > 0 ? source->fps() : 30.0;
  render.paceWindow = !source->live();
  render.camera = source->cameraControls();
  render.sourceNotes = source->notes();
  std::unique_ptr<RenderSession> session = RenderSession::open(render, &error);
  if (!session) {
    err << "dockring run: " << error << "\n";
    return 2;
  }
  pipeline.keepArcs = session->wantsArcs();
  std::ofstream detections;
  if (!detectionsFile.empty()) {
    detections.open(detectionsFile, std::ios::out | std::ios::trunc);
    if (!detections) {
      err << "dockring run: cannot write " << detectionsFile << " (" << std::strerror(errno)
          << ")\n";
      return 2;
    }
  }
  bool sinkFailed = false;
  double totalMs = 0;

  const auto start = std::chrono::steady_clock::now();
  bool writeFailed = false;
  int writeError = 0;
  uintmax_t wholeBytes = 0;  // the detections file's size after its last whole line
  const RunSummary summary = runPipeline(
      *source, pipeline,
      [&](const FrameResult& r) {
        if (r.poseScaled) err << "note: --camera: intrinsics scaled to the frames' size\n";
        // Built only when something takes it: a run without outputs pays nothing per frame.
        const nlohmann::ordered_json json = detections.is_open() || !datagrams.empty()
                                                ? runResultToJson(r, start)
                                                : nlohmann::ordered_json();
        for (auto& sender : datagrams) {
          if (const std::string note = sender->send(json); !note.empty()) {
            std::lock_guard<std::mutex> lock(errMutex);
            err << note << "\n";
          }
        }
        if (detections.is_open()) {
          // Flushed per line: a crash or a kill later still leaves whole lines.
          detections << json.dump() << "\n" << std::flush;
          if (!detections) {
            writeError = errno;
            writeFailed = true;
            return false;
          }
          wholeBytes = static_cast<uintmax_t>(detections.tellp());
        }
        totalMs += r.detection.ms.total;
        o.worstMs = std::max(o.worstMs, r.detection.ms.total);
        if (args.onProgress) args.onProgress(r.index + 1, source->frameCount());
        if (!session->present(r)) {
          sinkFailed = !session->error().empty();
          return false;
        }
        return true;
      },
      [&](const PipelineStats& s) {
        session->setStats(s);
        std::lock_guard<std::mutex> lock(errMutex);
        if (!args.quiet) printStats(args.source, s, err);
      });

  char line[320];
  std::snprintf(
      line, sizeof line,
      "%s: %lld frames in, %lld processed, ring found in %lld, %.1f s (%.1f fps), dropped "
      "%lld at source, %lld in pipeline, latency median %.1f ms\n",
      args.source.c_str(), static_cast<long long>(summary.framesIn),
      static_cast<long long>(summary.framesProcessed), static_cast<long long>(summary.found),
      summary.seconds, summary.seconds > 0 ? summary.framesProcessed / summary.seconds : 0.0,
      static_cast<long long>(summary.droppedSource),
      static_cast<long long>(summary.droppedPipeline), summary.latencyMedianMs);
  out << line;
  const bool closed = session->close();
  o.frames = summary.framesProcessed;
  o.found = summary.found;
  o.seconds = summary.seconds;
  o.meanMs = summary.framesProcessed > 0 ? totalMs / summary.framesProcessed : 0;
  for (const std::string& note : session->notes()) err << note << "\n";
  for (const std::string& output : session->outputs()) out << "output: " << output << "\n";
  for (const auto& sender : datagrams) out << "output: " << sender->summary() << "\n";
  if (const std::string stats = source->statistics(); !stats.empty()) {
    out << args.source << ": " << stats << "\n";
  }
  if (writeFailed) {
    // A full disk can take half a line: cut back to the last whole one.
    detections.close();
    std::error_code ec;
    std::filesystem::resize_file(detectionsFile, wholeBytes, ec);
    o.error = "writing " + detectionsFile + " failed (" + std::strerror(writeError) + ")";
    err << "dockring run: " << o.error << "; the lines before it are whole\n";
    return 1;
  }
  if (sinkFailed || !closed) {
    o.error = sinkFailed ? session->error() : "an output could not be finished";
    err << "dockring run: " << o.error << "\n";
    return 1;
  }
  if (summary.sourceFailed) {
    o.error = summary.error;
    err << "dockring run: " << args.source << ": " << summary.error << "\n";
    return 1;
  }
  return 0;
}

}  // namespace dockring
