#include "app/archive_summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include "app/archive_inputs.h"

namespace dockring {

namespace {

double rounded(double v, double scale) {
  return std::round(v * scale) / scale;
}

double foundShare(const ArchiveRow& r) {
  return r.frames > 0 ? static_cast<double>(r.found) / r.frames : 0.0;
}

// A CSV field: quoted when it holds a comma, quote or line break.
std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

// The summaries of shards K/N must be all N of one split, each once.
bool shardsComplete(const std::vector<std::string>& paths, const std::vector<std::string>& shards,
                    std::string* error) {
  std::set<int> present;
  int count = 0;
  for (size_t i = 0; i < shards.size(); ++i) {
    Shard s;
    if (shards[i].empty() || !parseShard(shards[i], &s, error)) {
      *error = paths[i] + ": not the summary of an annotate --shard task";
      return false;
    }
    if (count != 0 && s.count != count) {
      *error = paths[i] + ": shard " + shards[i] + " is of another split than " + paths[0];
      return false;
    }
    count = s.count;
    if (!present.insert(s.index).second) {
      *error = paths[i] + ": shard " + shards[i] + " is given twice";
      return false;
    }
  }
  for (int k = 0; k < count; ++k) {
    if (present.count(k) == 0) {
      *error = "shard " + std::to_string(k) + "/" + std::to_string(count) + "'s summary is missing";
      return false;
    }
  }
  return true;
}

}  // namespace

nlohmann::ordered_json rowToJson(const ArchiveRow& row) {
  nlohmann::ordered_json j;
  j["input"] = row.input;
  j["mp4"] = row.mp4;
  j["jsonl"] = row.jsonl;
  j["frames"] = row.frames;
  j["found"] = row.found;
  j["found_share"] = rounded(foundShare(row), 1e4);
  j["mean_ms"] = rounded(row.meanMs, 1e3);
  j["worst_ms"] = rounded(row.worstMs, 1e3);
  j["seconds"] = rounded(row.seconds, 1e3);
  j["result"] = row.result;
  if (!row.error.empty()) j["error"] = row.error;
  return j;
}

ArchiveRow rowFromJson(const nlohmann::json& j) {
  ArchiveRow row;
  row.input = j.at("input").get<std::string>();
  row.mp4 = j.at("mp4").get<std::string>();
  row.jsonl = j.at("jsonl").get<std::string>();
  row.frames = j.at("frames").get<int64_t>();
  row.found = j.at("found").get<int64_t>();
  row.meanMs = j.at("mean_ms").get<double>();
  row.worstMs = j.at("worst_ms").get<double>();
  row.seconds = j.at("seconds").get<double>();
  row.result = j.at("result").get<std::string>();
  row.error = j.value("error", "");
  return row;
}

nlohmann::ordered_json summaryToJson(const ArchiveSummary& summary) {
  nlohmann::ordered_json j;
  j["dockring_archive_summary"] = 1;
  j["shard"] = summary.shard.empty() ? nlohmann::json() : nlohmann::json(summary.shard);
  j["settings"] = summary.settings;
  int64_t frames = 0, found = 0, finished = 0, failed = 0;
  j["files"] = nlohmann::ordered_json::array();
  for (const ArchiveRow& r : summary.rows) {
    j["files"].push_back(rowToJson(r));
    frames += r.frames;
    found += r.found;
    finished += r.result == "ok" || r.result == "up to date";
    failed += r.result == "failed" || r.result == "interrupted";
  }
  j["totals"] = {{"files", summary.rows.size()},
                 {"finished", finished},
                 {"failed", failed},
                 {"frames", frames},
                 {"found", found}};
  return j;
}

std::string summaryToCsv(const ArchiveSummary& summary) {
  std::string csv = "input,frames,found_share,mean_ms,worst_ms,seconds,result\n";
  char numbers[160];
  for (const ArchiveRow& r : summary.rows) {
    std::snprintf(numbers, sizeof numbers, ",%lld,%.4f,%.3f,%.3f,%.3f,",
                  static_cast<long long>(r.frames), foundShare(r), r.meanMs, r.worstMs, r.seconds);
    const std::string result = r.error.empty() ? r.result : r.result + ": " + r.error;
    csv += csvField(r.input) + numbers + csvField(result) + "\n";
  }
  return csv;
}

bool writeSummary(const ArchiveSummary& summary, const std::string& jsonPath, std::string* error) {
  const std::string csvPath = std::filesystem::path(jsonPath).replace_extension(".csv").string();
  return writeFileAtomically(jsonPath, summaryToJson(summary).dump(2) + "\n", error) &&
         writeFileAtomically(csvPath, summaryToCsv(summary), error);
}

bool mergeSummaries(const std::vector<std::string>& paths, ArchiveSummary* merged,
                    std::string* error) {
  merged->rows.clear();
  std::set<std::string> seen;
  std::vector<std::string> shards;
  for (size_t i = 0; i < paths.size(); ++i) {
    const std::string& path = paths[i];
    std::ifstream in(path);
    if (!in) {
      *error = path + ": cannot read it";
      return false;
    }
    try {
      const nlohmann::json j = nlohmann::json::parse(in);
      if (!j.contains("dockring_archive_summary")) {
        *error = path + ": not an annotate summary";
        return false;
      }
      if (i == 0) merged->settings = j.at("settings");
      shards.push_back(j.at("shard").is_string() ? j.at("shard").get<std::string>() : "");
      if (j.at("settings") != merged->settings) {
        *error = path + ": made with other settings than " + paths[0];
        return false;
      }
      for (const nlohmann::json& file : j.at("files")) {
        ArchiveRow row = rowFromJson(file);
        if (!seen.insert(row.input).second) {
          *error = path + ": " + row.input + " is in another summary too";
          return false;
        }
        merged->rows.push_back(std::move(row));
      }
    } catch (const nlohmann::json::exception& e) {
      *error = path + ": " + e.what();
      return false;
    }
  }
  if (!shardsComplete(paths, shards, error)) return false;
  std::sort(merged->rows.begin(), merged->rows.end(),
            [](const ArchiveRow& a, const ArchiveRow& b) { return a.input < b.input; });
  merged->shard.clear();
  return true;
}

}  // namespace dockring
