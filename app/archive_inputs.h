// Which inputs one annotate task takes (a shard of the archive), and the facts that tell
// whether an earlier run already annotated an input with the same settings.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace dockring {

// Task K of N tasks: `index` in [0, count).
struct Shard {
  int index = 0;
  int count = 1;
};

// Parses "K/N" (0 <= K < N, N >= 1); false with a one-line reason.
bool parseShard(const std::string& text, Shard* shard, std::string* error);

// The inputs sorted by path, each once, then every count-th from the shard's index: the N
// shards of one list cover each input exactly once, whatever order the list came in.
std::vector<std::string> shardInputs(std::vector<std::string> inputs, const Shard& shard);

// An input's identity without reading all of it: {"path", "size", "mtime_ns", "sha256"} with
// the SHA-256 of its first and last MiB. False with the reason when it cannot be read.
bool fingerprintInput(const std::string& path, nlohmann::json* fingerprint, std::string* error);

// The SHA-256 of a whole (small) file, as hex; empty when it cannot be read.
std::string fileSha256(const std::string& path);

// Writes `text` to `path` through a temporary name beside it and a rename, so a reader (or a
// crash) never sees it half written. False with the reason.
bool writeFileAtomically(const std::string& path, const std::string& text, std::string* error);

}  // namespace dockring
