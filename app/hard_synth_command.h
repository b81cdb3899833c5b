// `dockring synth --hard N`: writes the hard yardstick (synth/hard_scene.h) with its truth.
#pragma once

#include <iosfwd>

#include "app/synth_command.h"

namespace dockring {

// Writes DIR/NNNN.png and DIR/truth.jsonl for args.hardRings ring stills and
// args.approach.negatives ring-free ones; 0, or 1 with a one-line error.
int runHardSynth(const SynthArgs& args, std::ostream& out, std::ostream& err);

}  // namespace dockring
