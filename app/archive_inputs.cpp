#include "app/archive_inputs.h"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>

extern "C" {
#include <libavutil/mem.h>
#include <libavutil/sha.h>
}

namespace dockring {

namespace {

constexpr int64_t kMiB = 1 << 20;

struct ShaDeleter {
  void operator()(AVSHA* sha) const { av_free(sha); }
};

// Hashes the byte ranges [offset, offset + length) of `in` in order; false on a read error.
bool hashRanges(std::ifstream& in, const std::vector<std::pair<int64_t, int64_t>>& ranges,
                std::string* hex) {
  std::unique_ptr<AVSHA, ShaDeleter> sha(av_sha_alloc());
  if (!sha || av_sha_init(sha.get(), 256) != 0) return false;
  std::vector<char> buffer(kMiB);
  for (const auto& [offset, length] : ranges) {
    in.clear();
    in.seekg(offset);
    int64_t left = length;
    while (left > 0) {
      const int64_t chunk = std::min<int64_t>(left, kMiB);
      in.read(buffer.data(), chunk);
      if (in.gcount() != chunk) return false;
      av_sha_update(sha.get(), reinterpret_cast<const uint8_t*>(buffer.data()),
                    static_cast<size_t>(chunk));
      left -= chunk;
    }
  }
  uint8_t digest[32];
  av_sha_final(sha.get(), digest);
  hex->clear();
  char byte[3];
  for (uint8_t d : digest) {
    std::snprintf(byte, sizeof byte, "%02x", d);
    *hex += byte;
  }
  return true;
}

}  // namespace

bool parseShard(const std::string& text, Shard* shard, std::string* error) {
  int index = -1, count = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &index, &count, &tail) != 2 || count < 1 || index < 0 ||
      index >= count) {
    *error = "--shard " + text + ": expected K/N with 0 <= K < N";
    return false;
  }
  shard->index = index;
  shard->count = count;
  return true;
}

std::vector<std::string> shardInputs(std::vector<std::string> inputs, const Shard& shard) {
  std::sort(inputs.begin(), inputs.end());
  inputs.erase(std::unique(inputs.begin(), inputs.end()), inputs.end());
  std::vector<std::string> mine;
  for (size_t i = 0; i < inputs.size(); ++i) {
    if (static_cast<int>(i % shard.count) == shard.index) mine.push_back(inputs[i]);
  }
  return mine;
}

bool fingerprintInput(const std::string& path, nlohmann::json* fingerprint, std::string* error) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) {
    *error = errno == ENOENT ? "no such file" : std::strerror(errno);
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = std::strerror(errno);
    return false;
  }
  const int64_t size = st.st_size;
  std::vector<std::pair<int64_t, int64_t>> ranges;
  if (size <= 2 * kMiB) {
    ranges.push_back({0, size});
  } else {
    ranges.push_back({0, kMiB});
    ranges.push_back({size - kMiB, kMiB});
  }
  std::string hex;
  if (!hashRanges(in, ranges, &hex)) {
    *error = "cannot read it";
    return false;
  }
  (*fingerprint)["path"] = path;
  (*fingerprint)["size"] = size;
  (*fingerprint)["mtime_ns"] = static_cast<int64_t>(st.st_mtim.tv_sec) * 1000000000 +
                               static_cast<int64_t>(st.st_mtim.tv_nsec);
  (*fingerprint)["sha256"] = hex;
  return true;
}

std::string fileSha256(const std::string& path) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  std::ifstream in(path, std::ios::binary);
  std::string hex;
  if (ec || !in || !hashRanges(in, {{0, static_cast<int64_t>(size)}}, &hex)) return "";
  return hex;
}

bool writeFileAtomically(const std::string& path, const std::string& text, std::string* error) {
  const std::string temporary = path + ".part";
  {
    std::ofstream out(temporary, std::ios::out | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) {
      *error = "cannot write " + temporary + " (" + std::strerror(errno) + ")";
      return false;
    }
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    *error = "cannot rename " + temporary + " to " + path + " (" + ec.message() + ")";
    return false;
  }
  return true;
}

}  // namespace dockring
