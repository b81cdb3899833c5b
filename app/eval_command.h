// `dockring eval`: scores detection JSON lines against truth.
#pragma once

#include <iosfwd>
#include <string>

namespace dockring {

struct EvalArgs {
  std::string truth;       // truth.jsonl of a synth sequence or of docking_lab
  std::string dataset;     // or: prasad | prasad_plus | tableware ...
  std::string datasetDir;  // ... and its folder
  std::string detections;  // JSON lines of `dockring detect` / `dockring run`
  std::string plot;        // optional PNG of found rate by size and centre error by frame
  bool json = false;       // print the metrics as one JSON object
};

// Prints the metrics; returns 0, or 2 with a one-line error on bad input.
int runEval(const EvalArgs& args, std::ostream& out, std::ostream& err);

}  // namespace dockring
