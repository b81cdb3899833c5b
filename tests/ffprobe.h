// ffprobe's view of a video file, for the tests that write MP4s.
#pragma once

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

namespace dockring::test {

// The first video stream's codec and decoded frame count, as "h264,25"; "" when ffprobe finds
// no video stream.
inline std::string probeFrames(const std::filesystem::path& video) {
  const std::string cmd =
      "ffprobe -v quiet -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,nb_read_frames -of csv=p=0 '" +
      video.string() + "'";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  char buffer[128] = {0};
  if (!pipe || !fgets(buffer, sizeof buffer, pipe.get())) return "";
  std::string s(buffer);
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s;
}

}  // namespace dockring::test
