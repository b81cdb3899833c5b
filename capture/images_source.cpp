#include "capture/images_source.h"

#include <glob.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <thread>

#include <opencv2/imgcodecs.hpp>

#include "detector/detector.h"

namespace dockring {

namespace fs = std::filesystem;

namespace {

bool isImageName(const fs::path& p) {
  static const std::set<std::string> kExtensions = {".png",  ".jpg", ".jpeg", ".bmp", ".tif",
                                                    ".tiff", ".pgm", ".ppm",  ".pnm", ".webp"};
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return kExtensions.count(ext) > 0;
}

}  // namespace

std::vector<std::string> listImages(const std::string& pattern) {
  std::vector<std::string> paths;
  std::error_code ec;
  if (fs::is_directory(pattern, ec)) {
    for (const auto& entry : fs::directory_iterator(pattern, ec)) {
      if (entry.is_regular_file(ec) && isImageName(entry.path())) {
        paths.push_back(entry.path().string());
      }
    }
  } else {
    glob_t matches{};
    if (glob(pattern.c_str(), 0, nullptr, &matches) == 0) {
      for (size_t i = 0; i < matches.gl_pathc; ++i) {
        const fs::path p(matches.gl_pathv[i]);
        if (fs::is_regular_file(p, ec) && isImageName(p)) paths.push_back(p.string());
      }
    }
    globfree(&matches);
  }
  std::sort(paths.begin(), paths.end());
  return paths;
}

std::unique_ptr<ImagesSource> ImagesSource::open(const std::string& pattern,
                                                 const SourceOptions& options, std::string* error) {
  auto source = std::unique_ptr<ImagesSource>(new ImagesSource);
  source->paths_ = listImages(pattern);
  if (source->paths_.empty()) {
    std::error_code ec;
    *error = fs::exists(pattern, ec) || pattern.find_first_of("*?[") != std::string::npos
                 ? "no images there (png, jpg, bmp, tif, pnm, webp)"
                 : "no such folder";
    return nullptr;
  }
  source->realtime_ = options.realtime;
  source->fps_ = options.fps > 0 ? options.fps : (options.realtime ? 30.0 : 0.0);
  source->notes_.push_back(std::to_string(source->paths_.size()) + " images");
  return source;
}

ReadStatus ImagesSource::read(Frame* frame) {
  if (next_ >= paths_.size()) return ReadStatus::End;
  const int64_t index = static_cast<int64_t>(next_);
  current_ = paths_[next_++];
  cv::Mat image;
  try {
    image = cv::imread(current_, cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    return fail(current_ + ": cannot decode (" + e.msg + ")");
  }
  if (image.empty()) return fail(current_ + ": cannot decode (unknown format or truncated)");
  if (const std::string reason = oversizeReason(image.size()); !reason.empty()) {
    return fail(current_ + ": image too large (" + reason + ")");
  }
  if (realtime_ && fps_ > 0) std::this_thread::sleep_for(std::chrono::duration<double>(1.0 / fps_));
  frame->image = image;
  frame->sequence = index;
  frame->timestamp = fps_ > 0 ? index / fps_ : static_cast<double>(index);
  frame->clock = FrameClock::Simulated;
  frame->received = std::chrono::steady_clock::now();
  frame->droppedBefore = 0;
  frame->name = current_;
  return ReadStatus::Frame;
}

}  // namespace dockring
