// `dockring annotate VIDEO... --out DIR`: each mission video through the detector, every frame,
// as fast as the machine allows, to DIR/<name>.annotated.mp4 and DIR/<name>.jsonl.
#pragma once

#include <atomic>
#include <iosfwd>
#include <string>
#include <vector>

namespace dockring {

struct AnnotateArgs {
  std::vector<std::string> videos;
  std::string outDir;
  std::string config;       // JSON file of detector options
  std::string camera;       // calibration file: each ellipse gains its pose
  double ringRadius = 0;    // the ring's inner radius, metres (with camera)
  bool noTrack = false;     // full-frame search every frame
  bool progressBar = true;  // on a terminal; plain lines otherwise
};

// A progress line: "name  [#####.....]  120/300 frames  85.2 fps  0:02 left".
std::string progressLine(const std::string& name, int64_t done, int64_t total, double fps,
                         int width);

// Returns 0 when every video was annotated, 1 when any failed (each failure said on `err`,
// the others still run), 2 for bad arguments.
int runAnnotate(const AnnotateArgs& args, const std::atomic<bool>* stop, std::ostream& out,
                std::ostream& err);

}  // namespace dockring
