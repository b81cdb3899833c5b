#include "app/annotate_job.h"

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "app/annotate_command.h"
#include "app/archive_inputs.h"
#include "app/camera_file.h"
#include "app/config_file.h"
#include "app/run_command.h"

namespace dockring {

namespace fs = std::filesystem;

namespace {

std::string temporaryName(const std::string& path) {
  return path + ".part";
}

// The last line of a command's error output: its one-line reason.
std::string lastLine(std::string text) {
  while (!text.empty() && text.back() == '\n') text.pop_back();
  return text.substr(text.rfind('\n') + 1);
}

// Keeps what a stopped or failed run wrote under the partial names; true when there was any.
bool keepPartial(const std::string& temporary, const std::string& partial) {
  std::error_code ec;
  if (!fs::exists(temporary, ec)) return false;
  if (fs::file_size(temporary, ec) == 0) {
    fs::remove(temporary, ec);
    return false;
  }
  fs::rename(temporary, partial, ec);
  return !ec;
}

}  // namespace

AnnotateOutputs annotateOutputs(const std::string& video, const std::string& outDir) {
  const std::string stem = fs::path(video).stem().string();
  const fs::path dir(outDir);
  AnnotateOutputs o;
  o.mp4 = (dir / (stem + ".annotated.mp4")).string();
  o.jsonl = (dir / (stem + ".jsonl")).string();
  o.record = (dir / (stem + ".annotate.json")).string();
  o.partialMp4 = (dir / (stem + ".partial.annotated.mp4")).string();
  o.partialJsonl = (dir / (stem + ".partial.jsonl")).string();
  return o;
}

bool annotateSettings(const AnnotateArgs& args, nlohmann::json* settings, std::ostream& err) {
  DetectorOptions options;
  if (!loadCommandConfig("annotate", args.config, &options, err)) return false;
  std::optional<PoseTrack> pose;
  if (!openPoseTrack("annotate", args.camera, args.ringRadius, err, &pose)) return false;
  (*settings)["version"] = DOCKRING_VERSION;
  (*settings)["detector"] = optionsToJson(options);
  (*settings)["track"] = !args.noTrack;
  if (!args.camera.empty()) {
    (*settings)["camera_sha256"] = fileSha256(args.camera);
    (*settings)["ring_radius"] = args.ringRadius;
  }
  return true;
}

bool annotationUpToDate(const std::string& video, const AnnotateOutputs& o,
                        const nlohmann::json& settings, ArchiveRow* row) {
  std::error_code ec;
  if (!fs::exists(o.mp4, ec) || !fs::exists(o.jsonl, ec)) return false;
  std::ifstream in(o.record);
  if (!in) return false;
  nlohmann::json fingerprint;
  std::string error;
  if (!fingerprintInput(video, &fingerprint, &error)) return false;
  try {
    const nlohmann::json record = nlohmann::json::parse(in);
    if (record.at("input") != fingerprint || record.at("settings") != settings) return false;
    *row = rowFromJson(record.at("row"));
  } catch (const nlohmann::json::exception&) {
    return false;
  }
  row->result = "up to date";
  return true;
}

ArchiveRow annotateVideo(const std::string& video, const AnnotateOutputs& o,
                         const AnnotateArgs& args, const nlohmann::json& settings,
                         const std::atomic<bool>* stop,
                         const std::function<void(int64_t, int64_t)>& progress) {
  ArchiveRow row;
  row.input = video;
  row.mp4 = o.mp4;
  row.jsonl = o.jsonl;
  nlohmann::json fingerprint;
  std::string error;
  const bool identified = fingerprintInput(video, &fingerprint, &error);
  // An earlier record no longer speaks for these outputs once they are being replaced.
  std::error_code ec;
  fs::remove(o.record, ec);
  fs::remove(o.partialMp4, ec);
  fs::remove(o.partialJsonl, ec);

  RunArgs run;
  run.source = "file:" + video;
  run.detections = temporaryName(o.jsonl);
  run.sinks = {"mp4:" + temporaryName(o.mp4)};
  run.config = args.config;
  run.camera = args.camera;
  run.ringRadius = args.ringRadius;
  run.noTrack = args.noTrack;
  run.quiet = true;
  run.onProgress = progress;
  RunOutcome outcome;
  std::ostringstream runOut, runErr;
  const int code = runRun(run, stop, runOut, runErr, &outcome);
  row.frames = outcome.frames;
  row.found = outcome.found;
  row.meanMs = outcome.meanMs;
  row.worstMs = outcome.worstMs;
  row.seconds = outcome.seconds;
  const bool stopped = stop != nullptr && *stop;
  if (code == 0 && !stopped) {
    fs::rename(temporaryName(o.mp4), o.mp4, ec);
    if (!ec) fs::rename(temporaryName(o.jsonl), o.jsonl, ec);
    if (ec) {
      row.result = "failed";
      row.error = "cannot rename its outputs (" + ec.message() + ")";
      return row;
    }
    row.result = "ok";
    if (identified) {
      const nlohmann::ordered_json record = {
          {"input", fingerprint}, {"settings", settings}, {"row", rowToJson(row)}};
      if (!writeFileAtomically(o.record, record.dump(2) + "\n", &error)) {
        row.result = "failed";
        row.error = error;
      }
    }
    return row;
  }
  row.result = stopped ? "interrupted" : "failed";
  row.error =
      stopped ? "stopped" : (outcome.error.empty() ? lastLine(runErr.str()) : outcome.error);
  const bool keptMp4 = keepPartial(temporaryName(o.mp4), o.partialMp4);
  const bool keptJsonl = keepPartial(temporaryName(o.jsonl), o.partialJsonl);
  if (keptMp4 || keptJsonl) {
    row.error += "; what was done is in " + (keptMp4 ? o.partialMp4 : std::string()) +
                 (keptMp4 && keptJsonl ? " and " : "") + (keptJsonl ? o.partialJsonl : "");
  }
  return row;
}

}  // namespace dockring
