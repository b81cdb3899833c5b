#include "ui/png_sink.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>

namespace dockring {

namespace fs = std::filesystem;

std::unique_ptr<PngSink> PngSink::open(const std::string& dir, std::string* error) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir, ec)) {
    *error = "cannot create the folder " + dir + " (" + (ec ? ec.message() : "not a folder") + ")";
    return nullptr;
  }
  if (access(dir.c_str(), W_OK) != 0) {
    *error = "cannot write into " + dir + " (" + std::strerror(errno) + ")";
    return nullptr;
  }
  auto sink = std::unique_ptr<PngSink>(new PngSink);
  sink->dir_ = dir;
  return sink;
}

bool PngSink::write(const cv::Mat& frame) {
  char name[32];
  std::snprintf(name, sizeof name, "%06lld.png", static_cast<long long>(next_));
  const std::string path = (fs::path(dir_) / name).string();
  bool ok = false;
  try {
    ok = cv::imwrite(path, frame);
  } catch (const cv::Exception& e) {
    error_ = "cannot write " + path + " (" + e.msg + ")";
    return false;
  }
  if (!ok) {
    error_ = "cannot write " + path + " (disk full or not writable)";
    return false;
  }
  ++next_;
  return true;
}

}  // namespace dockring
