// One video of an annotate run: its outputs written under temporary names and renamed when
// whole, and the record beside them that lets a later run see they are up to date.
#pragma once

#include <atomic>
#include <functional>
#include <iosfwd>
#include <string>

#include <nlohmann/json.hpp>

#include "app/archive_summary.h"

namespace dockring {

struct AnnotateArgs;

// Where a video's outputs go in the output folder.
struct AnnotateOutputs {
  std::string mp4;     // <stem>.annotated.mp4
  std::string jsonl;   // <stem>.jsonl
  std::string record;  // <stem>.annotate.json: the input's fingerprint, the settings, the row
  std::string partialMp4, partialJsonl;  // what an interrupted or failed run leaves
};

AnnotateOutputs annotateOutputs(const std::string& video, const std::string& outDir);

// What the outputs depend on besides the input: the program's version, the detector options
// (after --config), tracking, the camera file's hash and the ring radius. False after writing
// the reason to `err` (a bad config or camera file).
bool annotateSettings(const AnnotateArgs& args, nlohmann::json* settings, std::ostream& err);

// True when `o` holds whole outputs of this very input (size, mtime, first and last MiB) made
// with `settings`; `row` then gets the earlier run's figures.
bool annotationUpToDate(const std::string& video, const AnnotateOutputs& o,
                        const nlohmann::json& settings, ArchiveRow* row);

// Annotates one video to `o`. `progress(done, total)` after each frame. The row's result is
// "ok", "failed" (with the reason) or "interrupted" (when *stop was raised).
ArchiveRow annotateVideo(const std::string& video, const AnnotateOutputs& o,
                         const AnnotateArgs& args, const nlohmann::json& settings,
                         const std::atomic<bool>* stop,
                         const std::function<void(int64_t, int64_t)>& progress);

}  // namespace dockring
