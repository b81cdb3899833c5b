// The archive summary an annotate run keeps up to date: one row per input (frames, found
// share, detector ms, result), as JSON and CSV; the summaries of shards merge into one.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace dockring {

struct ArchiveRow {
  std::string input;       // the video's path as given
  std::string mp4, jsonl;  // its outputs (final names)
  int64_t frames = 0, found = 0;
  double meanMs = 0, worstMs = 0;  // detector time per frame
  double seconds = 0;              // wall time of its run
  // "pending", "running", "ok", "up to date" (made by an earlier run), "failed", "interrupted"
  std::string result = "pending";
  std::string error;  // why it failed
};

struct ArchiveSummary {
  std::string shard;        // "K/N", empty for a whole archive
  nlohmann::json settings;  // what the outputs depend on besides the input (detector options...)
  std::vector<ArchiveRow> rows;
};

nlohmann::ordered_json rowToJson(const ArchiveRow& row);
ArchiveRow rowFromJson(const nlohmann::json& j);  // throws nlohmann::json::exception

nlohmann::ordered_json summaryToJson(const ArchiveSummary& summary);

// One header line, then a row per input: input,frames,found_share,mean_ms,worst_ms,seconds,result.
std::string summaryToCsv(const ArchiveSummary& summary);

// Writes `jsonPath` and the CSV beside it (same name, .csv), each atomically.
bool writeSummary(const ArchiveSummary& summary, const std::string& jsonPath, std::string* error);

// Reads the summary files of the N shards of one split into one, rows sorted by input. Refused
// (false, the reason naming the file): an unreadable file, a summary of no shard, settings that
// differ between shards, a shard missing or twice, an input twice.
bool mergeSummaries(const std::vector<std::string>& paths, ArchiveSummary* merged,
                    std::string* error);

}  // namespace dockring
