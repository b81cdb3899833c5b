#include "app/annotate_command.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <sstream>

#include "app/run_command.h"

namespace dockring {

namespace fs = std::filesystem;

std::string progressLine(const std::string& name, int64_t done, int64_t total, double fps,
                         int width) {
  char tail[96];
  std::string bar;
  if (total > 0) {
    const int filled = static_cast<int>(width * std::min<int64_t>(done, total) / total);
    bar = "[" + std::string(filled, '#') + std::string(width - filled, '.') + "]  ";
    const double left = fps > 0 ? (total - done) / fps : 0;
    std::snprintf(tail, sizeof tail, "%lld/%lld frames  %.1f fps  %d:%02d left",
                  static_cast<long long>(done), static_cast<long long>(total), fps,
                  static_cast<int>(left) / 60, static_cast<int>(left) % 60);
  } else {
    std::snprintf(tail, sizeof tail, "%lld frames  %.1f fps", static_cast<long long>(done), fps);
  }
  return name + "  " + bar + tail;
}

namespace {

struct Row {
  std::string name;
  RunOutcome outcome;
  bool ok = false;
};

void printTable(const std::vector<Row>& rows, std::ostream& out) {
  char line[256];
  std::snprintf(line, sizeof line, "%-32s %8s %8s %10s %10s  %s\n", "video", "frames", "found",
                "mean ms", "worst ms", "result");
  out << line;
  for (const Row& r : rows) {
    const RunOutcome& o = r.outcome;
    const double found = o.frames > 0 ? 100.0 * o.found / o.frames : 0.0;
    std::snprintf(line, sizeof line, "%-32s %8lld %7.1f%% %10.2f %10.2f  %s\n", r.name.c_str(),
                  static_cast<long long>(o.frames), found, o.meanMs, o.worstMs,
                  r.ok ? "ok" : ("FAILED: " + o.error).c_str());
    out << line;
  }
}

}  // namespace

int runAnnotate(const AnnotateArgs& args, const std::atomic<bool>* stop, std::ostream& out,
                std::ostream& err) {
  if (args.videos.empty()) {
    err << "dockring annotate: no videos given (see --help)\n";
    return 2;
  }
  std::error_code ec;
  fs::create_directories(args.outDir, ec);
  if (!fs::is_directory(args.outDir, ec) || access(args.outDir.c_str(), W_OK) != 0) {
    err << "dockring annotate: cannot write into " << args.outDir << " ("
        << (ec ? ec.message() : "not a writable folder") << ")\n";
    return 2;
  }
  const bool terminal = args.progressBar && isatty(STDERR_FILENO);
  std::vector<Row> rows;
  for (const std::string& video : args.videos) {
    if (stop != nullptr && *stop) break;
    const std::string stem = fs::path(video).stem().string();
    RunArgs run;
    run.source = "file:" + video;
    run.detections = (fs::path(args.outDir) / (stem + ".jsonl")).string();
    run.sinks = {"mp4:" + (fs::path(args.outDir) / (stem + ".annotated.mp4")).string()};
    run.config = args.config;
    run.camera = args.camera;
    run.ringRadius = args.ringRadius;
    run.noTrack = args.noTrack;
    run.quiet = true;
    rows.emplace_back();
    rows.back().name = fs::path(video).filename().string();
    const auto start = std::chrono::steady_clock::now();
    auto lastPrint = start - std::chrono::seconds(10);
    run.onProgress = [&](int64_t done, int64_t total) {
      const auto now = std::chrono::steady_clock::now();
      const bool last = done == total;
      if (!last && now - lastPrint < std::chrono::milliseconds(terminal ? 200 : 2000)) return;
      lastPrint = now;
      const double seconds = std::chrono::duration<double>(now - start).count();
      const std::string line =
          progressLine(rows.back().name, done, total, seconds > 0 ? done / seconds : 0, 30);
      if (terminal) {
        err << "\r" << line << "\033[K" << std::flush;
      } else {
        err << line << "\n";
      }
    };
    std::ostringstream quietOut;
    std::ostringstream runErr;
    const int code = runRun(run, stop, quietOut, runErr, &rows.back().outcome);
    if (terminal) err << "\n";
    rows.back().ok = code == 0;
    if (code != 0) {
      if (rows.back().outcome.error.empty()) {
        std::string text = runErr.str();
        while (!text.empty() && text.back() == '\n') text.pop_back();
        rows.back().outcome.error = text.substr(text.rfind('\n') + 1);
      }
      err << "dockring annotate: " << video << ": " << rows.back().outcome.error << "\n";
    } else {
      out << video << " -> " << run.sinks[0].substr(4) << ", " << run.detections << "\n";
    }
  }
  printTable(rows, out);
  for (const Row& r : rows) {
    if (!r.ok) return 1;
  }
  return 0;
}

}  // namespace dockring
