#include "app/annotate_command.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <ostream>
#include <thread>

#include "app/annotate_job.h"
#include "app/archive_inputs.h"
#include "app/archive_summary.h"

namespace dockring {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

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

// Progress of the files being annotated, from several worker threads: on a terminal one line
// redrawn in place, otherwise a plain line per file every two seconds and at its end.
class ArchiveProgress {
 public:
  ArchiveProgress(bool terminal, size_t files, std::ostream& err)
      : terminal_(terminal), files_(files), err_(err) {}

  void started(const std::string& name) {
    std::lock_guard<std::mutex> lock(mutex_);
    running_[name] = {0, -1, Clock::now()};
  }
  void update(const std::string& name, int64_t done, int64_t total) {
    std::lock_guard<std::mutex> lock(mutex_);
    File& f = running_[name];
    f.done = done;
    f.total = total;
    const auto now = Clock::now();
    const bool last = done == total;
    if (!last && now - lastPrint_ < std::chrono::milliseconds(terminal_ ? 200 : 2000)) return;
    lastPrint_ = now;
    if (terminal_) {
      err_ << "\r" << terminalLine() << "\033[K" << std::flush;
    } else {
      err_ << progressLine(name, done, total, rate(f, now), 30) << "\n";
    }
  }
  // Says `line` (on its own line, the progress redrawn after it) once `name` is over.
  void finished(const std::string& name, const std::string& line, std::ostream& stream) {
    std::lock_guard<std::mutex> lock(mutex_);
    running_.erase(name);
    ++finished_;
    if (terminal_) err_ << "\r\033[K";
    stream << line << std::flush;
    if (terminal_ && !running_.empty()) err_ << terminalLine() << "\033[K" << std::flush;
  }

 private:
  struct File {
    int64_t done = 0, total = -1;
    Clock::time_point start;
  };
  static double rate(const File& f, Clock::time_point now) {
    const double s = std::chrono::duration<double>(now - f.start).count();
    return s > 0 ? f.done / s : 0;
  }
  std::string terminalLine() const {
    const auto now = Clock::now();
    if (running_.size() == 1) {
      const auto& [name, f] = *running_.begin();
      return progressLine(name, f.done, f.total, rate(f, now), 30);
    }
    std::string line = "[" + std::to_string(finished_) + "/" + std::to_string(files_) + " files]";
    for (const auto& [name, f] : running_) {
      char part[32];
      std::snprintf(part, sizeof part, " %.0f%%", f.total > 0 ? 100.0 * f.done / f.total : 0.0);
      line += "  " + name + part;
    }
    return line;
  }

  const bool terminal_;
  const size_t files_;
  std::ostream& err_;
  std::mutex mutex_;
  std::map<std::string, File> running_;
  size_t finished_ = 0;
  Clock::time_point lastPrint_ = Clock::now() - std::chrono::seconds(10);
};

void printTable(const std::vector<ArchiveRow>& rows, std::ostream& out) {
  char line[512];
  std::snprintf(line, sizeof line, "%-32s %8s %8s %10s %10s  %s\n", "video", "frames", "found",
                "mean ms", "worst ms", "result");
  out << line;
  for (const ArchiveRow& r : rows) {
    const double found = r.frames > 0 ? 100.0 * r.found / r.frames : 0.0;
    const std::string result =
        r.result == "ok" || r.result == "up to date" ? r.result : "FAILED: " + r.error;
    std::snprintf(line, sizeof line, "%-32s %8lld %7.1f%% %10.2f %10.2f  %s\n",
                  fs::path(r.input).filename().string().c_str(), static_cast<long long>(r.frames),
                  found, r.meanMs, r.worstMs, result.c_str());
    out << line;
  }
}

// Two inputs whose outputs would share a name (cam1/a.mp4 and cam2/a.mp4): refused up front.
bool outputsCollide(const std::vector<std::string>& videos, std::ostream& err) {
  std::map<std::string, std::string> byStem;
  for (const std::string& video : videos) {
    const std::string stem = fs::path(video).stem().string();
    const auto [it, fresh] = byStem.emplace(stem, video);
    if (!fresh && it->second != video) {
      err << "dockring annotate: " << it->second << " and " << video << " would both write " << stem
          << ".annotated.mp4; annotate them into separate --out "
          << "folders\n";
      return true;
    }
  }
  return false;
}

std::string summaryPath(const std::string& outDir, const AnnotateArgs& args, const Shard& s) {
  const std::string name = args.shard.empty() ? "annotate-summary.json"
                                              : "annotate-summary-" + std::to_string(s.index) +
                                                    "-of-" + std::to_string(s.count) + ".json";
  return (fs::path(outDir) / name).string();
}

}  // namespace

int runAnnotate(const AnnotateArgs& args, const std::atomic<bool>* stop, std::ostream& out,
                std::ostream& err) {
  if (args.videos.empty()) {
    err << "dockring annotate: no videos given (see --help)\n";
    return 2;
  }
  Shard shard;
  std::string error;
  if (!args.shard.empty() && !parseShard(args.shard, &shard, &error)) {
    err << "dockring annotate: " << error << "\n";
    return 2;
  }
  if (args.jobs < 0) {
    err << "dockring annotate: --jobs " << args.jobs << ": expected 1 or more (0: every core)\n";
    return 2;
  }
  std::error_code ec;
  fs::create_directories(args.outDir, ec);
  if (!fs::is_directory(args.outDir, ec) || access(args.outDir.c_str(), W_OK) != 0) {
    err << "dockring annotate: cannot write into " << args.outDir << " ("
        << (ec ? ec.message() : "not a writable folder") << ")\n";
    return 2;
  }
  // Collisions are checked over the whole archive: every shard writes into the same folder.
  if (outputsCollide(shardInputs(args.videos, Shard{}), err)) return 2;
  ArchiveSummary summary;
  if (!annotateSettings(args, &summary.settings, err)) return 2;
  summary.shard = args.shard.empty() ? "" : args.shard;
  const std::vector<std::string> videos = shardInputs(args.videos, shard);
  const std::string summaryFile = summaryPath(args.outDir, args, shard);

  std::vector<AnnotateOutputs> outputs;
  std::vector<size_t> pending;
  for (size_t i = 0; i < videos.size(); ++i) {
    outputs.push_back(annotateOutputs(videos[i], args.outDir));
    ArchiveRow row;
    row.input = videos[i];
    row.mp4 = outputs[i].mp4;
    row.jsonl = outputs[i].jsonl;
    if (args.resume && annotationUpToDate(videos[i], outputs[i], summary.settings, &row)) {
      out << videos[i] << ": up to date, skipped\n";
    } else {
      pending.push_back(i);
    }
    summary.rows.push_back(row);
  }

  std::mutex mutex;  // guards summary, out and summaryError
  std::string summaryError;
  auto saveSummary = [&] {
    std::string why;
    if (!writeSummary(summary, summaryFile, &why) && summaryError.empty()) summaryError = why;
  };
  saveSummary();
  ArchiveProgress progress(args.progressBar && isatty(STDERR_FILENO), videos.size(), err);
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t k = next++; k < pending.size(); k = next++) {
      if (stop != nullptr && *stop) return;
      const size_t i = pending[k];
      const std::string name = fs::path(videos[i]).filename().string();
      {
        std::lock_guard<std::mutex> lock(mutex);
        summary.rows[i].result = "running";
        saveSummary();
      }
      progress.started(name);
      ArchiveRow row =
          annotateVideo(videos[i], outputs[i], args, summary.settings, stop,
                        [&](int64_t done, int64_t total) { progress.update(name, done, total); });
      std::lock_guard<std::mutex> lock(mutex);
      summary.rows[i] = row;
      saveSummary();
      if (row.result == "ok") {
        progress.finished(name, videos[i] + " -> " + row.mp4 + ", " + row.jsonl + "\n", out);
      } else {
        progress.finished(name, "dockring annotate: " + videos[i] + ": " + row.error + "\n", err);
      }
    }
  };
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const size_t jobs = std::min<size_t>(args.jobs > 0 ? args.jobs : cores, pending.size());
  std::vector<std::thread> workers;
  for (size_t j = 1; j < jobs; ++j) workers.emplace_back(work);
  if (jobs > 0) work();
  for (std::thread& w : workers) w.join();

  printTable(summary.rows, out);
  out << "summary: " << summaryFile << "\n";
  if (!summaryError.empty()) {
    err << "dockring annotate: " << summaryError << "\n";
    return 1;
  }
  for (const ArchiveRow& r : summary.rows) {
    if (r.result != "ok" && r.result != "up to date") return 1;
  }
  return 0;
}

int runAnnotateMerge(const std::vector<std::string>& summaries, const std::string& outPath,
                     std::ostream& out, std::ostream& err) {
  ArchiveSummary merged;
  std::string error;
  if (summaries.empty()) {
    err << "dockring annotate-merge: no summaries given\n";
    return 2;
  }
  if (!mergeSummaries(summaries, &merged, &error) || !writeSummary(merged, outPath, &error)) {
    err << "dockring annotate-merge: " << error << "\n";
    return 1;
  }
  printTable(merged.rows, out);
  out << "summary: " << outPath << "\n";
  for (const ArchiveRow& r : merged.rows) {
    if (r.result != "ok" && r.result != "up to date") return 1;
  }
  return 0;
}

}  // namespace dockring
