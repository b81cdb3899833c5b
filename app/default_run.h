// `dockring` with no arguments: the bundled docking approach clip through the detector, to the
// window when there is a display, else to an annotated MP4 beside the clip.
#pragma once

#include <atomic>
#include <iosfwd>
#include <string>

namespace dockring {

// The bundled clip: recordings/approach.mp4 of the source tree (or $DOCKRING_RECORDINGS).
std::string bundledClip();

// Runs the default; prints the summary (frames, found rate, fps, where the output went).
// `forceHeadless` writes the MP4 even when a display exists. Returns the run's exit code.
int runDefault(bool forceHeadless, const std::atomic<bool>* stop, std::ostream& out,
               std::ostream& err);

}  // namespace dockring
