// `dockring yardstick DIR`: the hard yardstick (`synth --hard`) scored for dockring's ring mode
// and for EDCircles with the same dark-inside pick, on the same frames, side by side, per
// condition and per bin of visible share, contrast, blur and size.
#pragma once

#include <iosfwd>
#include <string>

namespace dockring {

struct YardstickArgs {
  std::string dir;         // a folder written by `dockring synth --hard`
  std::string config;      // optional JSON file of detector options
  std::string detections;  // optional: dockring's detections as JSON lines, for `eval`
  std::string markdown;    // optional: the report as a markdown file too
};

// Prints the report; returns 0, or 2 with a one-line error on bad input.
int runYardstick(const YardstickArgs& args, std::ostream& out, std::ostream& err);

}  // namespace dockring
