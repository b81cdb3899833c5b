// ffprobe's view of a video file, for the tests that write MP4s.
#pragma once

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

namespace dockring::test {

// ffprobe's `entries` (e.g. "codec_name,nb_read_frames") of the first video stream, frames
// counted by decoding, as one CSV line ("h264,25"); "" when there is no video stream.
inline std::string probeStream(const std::filesystem::path& video, const std::string& entries) {
  const std::string cmd =
      "ffprobe -v quiet -count_frames -select_streams v:0 -show_entries stream=" + entries +
      " -of csv=p=0 '" + video.string() + "'";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  char buffer[256] = {0};
  if (!pipe || !fgets(buffer, sizeof buffer, pipe.get())) return "";
  std::string s(buffer);
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s;
}

// The codec and decoded frame count, as "h264,25".
inline std::string probeFrames(const std::filesystem::path& video) {
  return probeStream(video, "codec_name,nb_read_frames");
}

}  // namespace dockring::test
