// `dockring eval`: scores detection JSON lines against truth.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace dockring {

struct EvalArgs {
  std::string truth;       // truth.jsonl of a synth sequence or of docking_lab
  std::string dataset;     // or: prasad | prasad_plus | tableware ...
  std::string datasetDir;  // ... and its folder
  std::string detections;  // JSON lines of `dockring detect` / `dockring run`
  std::string plot;        // optional PNG of found rate by size and centre error by frame
  bool json = false;       // print the metrics as one JSON object
  // With --dataset: added to every true centre before matching, two values (x, y) or none. A
  // set annotated with another pixel origin shows as a constant offset in the matches; Prasad's
  // truth was clicked in MATLAB, whose first pixel is 1, so -1,-1 scores it 0-based.
  std::vector<double> truthOffset;
};

// Prints the metrics; returns 0, or 2 with a one-line error on bad input.
int runEval(const EvalArgs& args, std::ostream& out, std::ostream& err);

}  // namespace dockring
