// `dockring annotate VIDEO... --out DIR`: each mission video through the detector, every frame,
// as fast as the machine allows, to DIR/<name>.annotated.mp4 and DIR/<name>.jsonl, several
// files at once. Outputs appear under their names only when whole; DIR/<name>.annotate.json
// records what made them, so `--resume` skips what an earlier (killed) run finished, and
// DIR/annotate-summary.json and .csv say where the archive stands while it runs.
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
  int jobs = 0;             // files annotated at once; 0 = the machine's cores
  bool resume = false;      // skip files an earlier run finished with the same settings
  std::string shard;        // "K/N": only this task's share of the sorted inputs
};

// A progress line: "name  [#####.....]  120/300 frames  85.2 fps  0:02 left".
std::string progressLine(const std::string& name, int64_t done, int64_t total, double fps,
                         int width);

// Returns 0 when every video was annotated (or was up to date), 1 when any failed or was
// interrupted (each failure said on `err`, the others still run), 2 for bad arguments.
int runAnnotate(const AnnotateArgs& args, const std::atomic<bool>* stop, std::ostream& out,
                std::ostream& err);

// `dockring annotate-merge SUMMARY... --out PATH`: the shards' summaries as one (JSON at PATH,
// CSV beside it). 0, or 1 with the reason when a summary is unreadable or they disagree.
int runAnnotateMerge(const std::vector<std::string>& summaries, const std::string& outPath,
                     std::ostream& out, std::ostream& err);

}  // namespace dockring
