// `dockring` with no arguments: the bundled docking approach clip through the detector, to the
// window when there is a display, else to an annotated MP4; outputs go to the working folder
// (or --out-dir), never beside the clip (an installed clip lies in the read-only prefix).
#pragma once

#include <atomic>
#include <iosfwd>
#include <string>

namespace dockring {

// The bundled clip, approach.mp4, from the first folder that holds it: $DOCKRING_RECORDINGS,
// the install's share/dockring (beside the binary's bin/), the source tree's recordings/.
std::string bundledClip();

// Runs the default; prints the summary (frames, found rate, fps, where the output went).
// `forceHeadless` writes the MP4 even when a display exists. Returns the run's exit code.
int runDefault(bool forceHeadless, const std::string& outDir, const std::atomic<bool>* stop,
               std::ostream& out, std::ostream& err);

}  // namespace dockring
