#include "ui/frame_sink.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "ui/png_sink.h"
#include "ui/video_file_sink.h"

namespace dockring {

namespace fs = std::filesystem;

bool outputPathWritable(const std::string& path, std::string* reason) {
  std::error_code ec;
  const fs::path p(path);
  if (fs::is_directory(p, ec)) {
    *reason = "is a folder";
    return false;
  }
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec)) {
    *reason = "no folder " + dir.string();
    return false;
  }
  if (access(dir.c_str(), W_OK) != 0 || (fs::exists(p, ec) && access(p.c_str(), W_OK) != 0)) {
    *reason = std::strerror(errno);
    return false;
  }
  return true;
}

std::unique_ptr<FrameSink> makeFileSink(const std::string& spec, double fps, std::string* error) {
  if (spec == "none") return std::make_unique<NullSink>();
  if (spec.rfind("mp4:", 0) == 0 && spec.size() > 4)
    return VideoFileSink::open(spec.substr(4), fps, error);
  if (spec.rfind("mkv:", 0) == 0 && spec.size() > 4)
    return VideoFileSink::open(spec.substr(4), fps, error, VideoFileFormat::Ffv1Matroska);
  if (spec.rfind("png:", 0) == 0 && spec.size() > 4) return PngSink::open(spec.substr(4), error);
  *error = "unknown sink '" + spec + "' (window, mp4:PATH, mkv:PATH, png:DIR, rtsp://..., none)";
  return nullptr;
}

}  // namespace dockring
