#include "capture/video_file_source.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <thread>

namespace dockring {

std::unique_ptr<VideoFileSource> VideoFileSource::open(const std::string& path,
                                                       const SourceOptions& options,
                                                       std::string* error) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    *error = "no such file";
    return nullptr;
  }
  if (std::filesystem::is_directory(path, ec)) {
    *error = "is a folder (use images:" + path + " for a folder of images)";
    return nullptr;
  }
  if (std::FILE* f = std::fopen(path.c_str(), "rb")) {
    std::fclose(f);
  } else {
    *error = "cannot read the file (permission denied)";
    return nullptr;
  }
  auto source = std::unique_ptr<VideoFileSource>(new VideoFileSource);
  source->path_ = path;
  try {
    source->capture_.open(path, cv::CAP_FFMPEG);
  } catch (const cv::Exception& e) {
    *error = "cannot open the video (" + e.msg + ")";
    return nullptr;
  }
  if (!source->capture_.isOpened()) {
    *error = "not a video FFmpeg can read, or truncated before its index";
    return nullptr;
  }
  source->realtime_ = options.realtime;
  const double fps = source->capture_.get(cv::CAP_PROP_FPS);
  source->fps_ = std::isfinite(fps) && fps > 0 ? fps : 0;
  const double count = source->capture_.get(cv::CAP_PROP_FRAME_COUNT);
  source->frameCount_ = std::isfinite(count) && count > 0 ? static_cast<int64_t>(count) : -1;
  if (options.startSeconds > 0) {
    source->capture_.set(cv::CAP_PROP_POS_MSEC, options.startSeconds * 1000.0);
    const double pos = source->capture_.get(cv::CAP_PROP_POS_FRAMES);
    source->firstFrame_ = std::isfinite(pos) && pos > 0 ? static_cast<int64_t>(pos) : 0;
  }
  char note[160];
  std::snprintf(note, sizeof note, "%dx%d, %.3g fps, %lld frames",
                static_cast<int>(source->capture_.get(cv::CAP_PROP_FRAME_WIDTH)),
                static_cast<int>(source->capture_.get(cv::CAP_PROP_FRAME_HEIGHT)), source->fps_,
                static_cast<long long>(source->frameCount_));
  source->notes_.push_back(note);
  source->started_ = std::chrono::steady_clock::now();
  return source;
}

ReadStatus VideoFileSource::read(Frame* frame) {
  cv::Mat image;
  bool ok = false;
  try {
    ok = capture_.read(image);
  } catch (const cv::Exception& e) {
    return fail("frame " + std::to_string(firstFrame_ + read_) + " cannot be decoded (" + e.msg +
                ")");
  }
  if (!ok || image.empty()) {
    const int64_t reached = firstFrame_ + read_;
    if (frameCount_ > 0 && reached < frameCount_) {
      return fail("the stream ends after " + std::to_string(reached) + " of " +
                  std::to_string(frameCount_) + " frames (truncated or corrupt)");
    }
    return ReadStatus::End;
  }
  const double ms = capture_.get(cv::CAP_PROP_POS_MSEC);
  frame->sequence = firstFrame_ + read_;
  frame->timestamp = std::isfinite(ms) ? ms / 1000.0 : fps_ > 0 ? frame->sequence / fps_ : 0.0;
  frame->clock = FrameClock::Container;
  ++read_;
  if (realtime_ && fps_ > 0) {
    std::this_thread::sleep_until(started_ + std::chrono::duration_cast<std::chrono::nanoseconds>(
                                                 std::chrono::duration<double>(read_ / fps_)));
  }
  frame->image = image;
  frame->received = std::chrono::steady_clock::now();
  frame->droppedBefore = 0;
  return ReadStatus::Frame;
}

}  // namespace dockring
