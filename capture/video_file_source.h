// A recorded video through OpenCV's FFmpeg backend (MP4, MKV, AVI...): every frame in order,
// or paced at the file's rate with SourceOptions::realtime.
#pragma once

#include <memory>
#include <string>

#include <opencv2/videoio.hpp>

#include "capture/frame_source.h"

namespace dockring {

class VideoFileSource : public FrameSource {
 public:
  static std::unique_ptr<VideoFileSource> open(const std::string& path,
                                               const SourceOptions& options, std::string* error);

  // Ends with Error when the stream stops before the frame count its container declares
  // (a truncated or corrupt file) or a frame cannot be decoded.
  ReadStatus read(Frame* frame) override;
  bool live() const override { return realtime_; }
  double fps() const override { return fps_; }
  int64_t frameCount() const override { return frameCount_; }

 private:
  cv::VideoCapture capture_;
  std::string path_;
  bool realtime_ = false;
  double fps_ = 0;
  int64_t frameCount_ = -1;
  int64_t firstFrame_ = 0;  // index of the first frame read (after --start)
  int64_t read_ = 0;
  std::chrono::steady_clock::time_point started_;
};

}  // namespace dockring
