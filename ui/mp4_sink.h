// An H.264 MP4 written through FFmpeg's libraries. The MP4 is fragmented (an index per
// second of video), so what was written stays playable when the run is killed, the disk fills
// or the machine stops before the end. The size is fixed by the first frame; odd sizes are
// padded by a pixel (said once), later frames of another size are fitted to it.
#pragma once

#include <memory>
#include <string>

#include <opencv2/core.hpp>

#include "ui/frame_sink.h"

namespace dockring {

class Mp4Sink : public FrameSink {
 public:
  // Null with `error` when `path` cannot be written.
  static std::unique_ptr<Mp4Sink> open(const std::string& path, double fps, std::string* error);
  ~Mp4Sink() override;

  // False with error() set when the encoder or the file refuses ("No space left on device").
  bool write(const cv::Mat& frame) override;
  bool close() override;
  std::string describe() const override { return "mp4:" + path_; }

  int64_t framesWritten() const { return frames_; }
  // Set once when the frame size had to be padded to even.
  const std::string& note() const { return note_; }

 private:
  struct Encoder;  // the FFmpeg contexts

  Mp4Sink();
  bool start(cv::Size size);
  bool encode(const cv::Mat& bgr);
  bool drain();
  bool failed(const std::string& what, int code);

  std::string path_;
  double fps_ = 30;
  std::unique_ptr<Encoder> encoder_;
  cv::Size size_;
  cv::Mat fitted_;
  int64_t frames_ = 0;
  bool closed_ = false;
  std::string note_;
};

}  // namespace dockring
