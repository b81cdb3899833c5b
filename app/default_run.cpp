#include "app/default_run.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <ostream>
#include <sstream>

#include "app/run_command.h"

namespace dockring {

namespace fs = std::filesystem;

std::string bundledClip() {
  const char* dir = std::getenv("DOCKRING_RECORDINGS");
  return (fs::path(dir != nullptr ? dir : DOCKRING_RECORDINGS_DIR) / "approach.mp4").string();
}

int runDefault(bool forceHeadless, const std::atomic<bool>* stop, std::ostream& out,
               std::ostream& err) {
  RunArgs args;
  std::error_code ec;
  const std::string clip = bundledClip();
  // Without the clip (an installed binary), the live simulator stands in.
  args.source = fs::exists(clip, ec) ? "file:" + clip : "synth:frames=180";
  const char* display = std::getenv("DISPLAY");
  const bool window = !forceHeadless && display != nullptr && *display != '\0';
  const fs::path dir = fs::exists(clip, ec) ? fs::path(clip).parent_path() : fs::current_path();
  const std::string mp4 = (dir / "approach.annotated.mp4").string();
  const std::string detections = (dir / "approach.detections.jsonl").string();
  args.sinks = {window ? "window" : "mp4:" + mp4};
  args.detections = detections;
  args.quiet = true;
  args.recordDir = dir.string();
  args.snapshotDir = dir.string();
  err << "dockring: " << args.source << " -> " << (window ? "window (q quits)" : args.sinks[0])
      << "\n";
  RunOutcome outcome;
  std::ostringstream runOut;
  const int code = runRun(args, stop, runOut, err, &outcome);
  if (code != 0) return code;
  char line[256];
  std::snprintf(line, sizeof line,
                "%lld frames, ring found in %.1f%%, %.1f fps, detector %.2f ms a frame\n",
                static_cast<long long>(outcome.frames),
                outcome.frames ? 100.0 * outcome.found / outcome.frames : 0.0,
                outcome.seconds > 0 ? outcome.frames / outcome.seconds : 0.0, outcome.meanMs);
  out << line;
  if (!window) out << "annotated video: " << mp4 << "\n";
  out << "detections: " << detections << "\n";
  return 0;
}

}  // namespace dockring
