// `dockring synth`: renders a simulated docking approach with exact truth.
#pragma once

#include <fstream>
#include <iosfwd>
#include <string>

#include "synth/approach.h"

namespace dockring {

struct SynthArgs {
  std::string outDir;        // PNG frames and truth.jsonl go here (created if missing)
  std::string mp4;           // optional: the sequence as an H.264 MP4 too
  std::string cameraOut;     // optional: the simulated camera as OpenCV's calibration file
  ApproachOptions approach;  // frames, negatives, seed, size
  // > 0: the hard yardstick instead: this many ring stills (conditions in turn) and
  // approach.negatives ring-free stills, of mixed sizes (--size is ignored).
  int hardRings = 0;
};

// Parses "WxH" (both 16..8192); false otherwise.
bool parseSize(const std::string& text, int* width, int* height);

// Creates `outDir` and opens its truth.jsonl into `truth`; false with a one-line error naming
// the file and the reason.
bool openTruthFile(const std::string& outDir, std::ofstream* truth, std::ostream& err);

// Writes DIR/NNNN.png, DIR/truth.jsonl and the MP4; returns 0, or 1 with a one-line error when
// an output cannot be written (checked before any frame is rendered).
int runSynth(const SynthArgs& args, std::ostream& out, std::ostream& err);

}  // namespace dockring
