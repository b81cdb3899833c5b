// An H.264 MP4 through OpenCV's FFmpeg writer. The size is fixed by the first frame; odd sizes
// are padded by a pixel (said once), later frames of another size are fitted to it.
#pragma once

#include <memory>
#include <string>

#include <opencv2/videoio.hpp>

#include "ui/frame_sink.h"

namespace dockring {

class Mp4Sink : public FrameSink {
 public:
  // Null with `error` when `path` cannot be written.
  static std::unique_ptr<Mp4Sink> open(const std::string& path, double fps, std::string* error);
  ~Mp4Sink() override { close(); }

  bool write(const cv::Mat& frame) override;
  bool close() override;
  std::string describe() const override { return "mp4:" + path_; }

  int64_t framesWritten() const { return frames_; }
  // Set once when the frame size had to be padded to even.
  const std::string& note() const { return note_; }

 private:
  std::string path_;
  double fps_ = 30;
  cv::VideoWriter writer_;
  cv::Size size_;
  int64_t frames_ = 0;
  std::string note_;
};

}  // namespace dockring
