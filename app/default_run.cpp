#include "app/default_run.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <ostream>
#include <sstream>
#include <vector>

#include "app/run_command.h"

namespace dockring {

namespace fs = std::filesystem;

std::string bundledClip() {
  std::vector<fs::path> folders;
  if (const char* dir = std::getenv("DOCKRING_RECORDINGS")) folders.emplace_back(dir);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) folders.push_back(exe.parent_path().parent_path() / "share" / "dockring");
  folders.emplace_back(DOCKRING_RECORDINGS_DIR);
  for (const fs::path& folder : folders) {
    if (fs::exists(folder / "approach.mp4", ec)) return (folder / "approach.mp4").string();
  }
  return "";
}

int runDefault(bool forceHeadless, const std::string& outDir, const std::atomic<bool>* stop,
               std::ostream& out, std::ostream& err) {
  RunArgs args;
  const std::string clip = bundledClip();
  // Without the clip, the live simulator stands in.
  args.source = !clip.empty() ? "file:" + clip : "synth:frames=180";
  const char* display = std::getenv("DISPLAY");
  const bool window = !forceHeadless && display != nullptr && *display != '\0';
  const fs::path dir = outDir.empty() ? fs::path(".") : fs::path(outDir);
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
