// `dockring run`: a source through the pipeline to the sinks and the detections file.
#pragma once

#include <atomic>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/pipeline.h"
#include "app/render_session.h"
#include "capture/frame_source.h"

namespace dockring {

struct RunArgs {
  std::string source = "synth:";  // the source URI
  SourceOptions sourceOptions;
  std::vector<std::string> controls;      // "name=value" V4L2 controls
  std::string size;                       // "WxH", empty = the source's default
  std::string detections;                 // JSON lines file, one per processed frame
  std::vector<std::string> detectionsTo;  // --detections: a file and/or udp://HOST:PORT
  std::vector<std::string> sinks;         // window, mp4:PATH, png:DIR, rtsp://HOST:PORT/PATH, none
  std::string rtspAuth;                   // the file of USER:PASSWORD rtsp:// sinks require
  int64_t frames = 0;                     // bound on processed frames, 0 = none
  double duration = 0;                    // bound in seconds, 0 = none
  double reconnect = 0;           // live sources: reopen a lost camera for this long, 0 = off
  bool all = false;               // every ellipse instead of the ring
  bool noTrack = false;           // full-frame search on every frame
  std::string config;             // JSON file of detector options
  std::string camera;             // calibration file: each ellipse gains its pose
  double ringRadius = 0;          // the ring's inner radius, metres (with camera)
  bool quiet = false;             // no stats line each second
  bool noOverlay = false;         // sinks get the bare frames
  bool allArcs = false;           // draw every arc, not only the ring's
  bool noHud = false;             // no text lines
  bool noPanel = false;           // the window starts without its panel
  std::string snapshotDir = ".";  // window key 's' writes here
  std::string recordDir = ".";    // window key 'r' records here
  // Called after each processed frame with the count so far and the source's frame count
  // (-1 when unknown), for annotate's progress bar.
  std::function<void(int64_t done, int64_t total)> onProgress;
};

// What a run did, for callers that summarize several (annotate).
struct RunOutcome {
  int64_t frames = 0, found = 0;
  double meanMs = 0, worstMs = 0;  // detector time per frame
  double seconds = 0;
  std::string error;  // empty when the run succeeded
};

// The detections line of one processed frame: the `detect` fields and frame, sequence,
// t_source, clock, t_capture, t_done (seconds since `start`), latency_ms, dropped_source,
// dropped_pipeline, search.
nlohmann::ordered_json runResultToJson(const FrameResult& r,
                                       std::chrono::steady_clock::time_point start);

// Runs until the source ends or fails, a bound, or *stop. Returns the exit code: 0, 1 when the
// source failed or an output could not be written, 2 for bad arguments (refused before work).
int runRun(const RunArgs& args, const std::atomic<bool>* stop, std::ostream& out, std::ostream& err,
           RunOutcome* outcome = nullptr);

}  // namespace dockring
