// A video file written through FFmpeg's libraries, in one of two formats:
// - H.264 in a fragmented MP4 (an index per second of video), so what was written stays
//   playable when the run is killed, the disk fills or the machine stops before the end;
// - FFV1 in Matroska, lossless BGR: a recording that reads back to the very pixels written, so
//   `run --source file:` on it detects exactly what the live run did. Every frame is a key
//   frame and Matroska needs no index to play, so a cut file plays up to its last frame.
// The size is fixed by the first frame; for H.264 odd sizes are padded by a pixel (said once);
// later frames of another size are fitted to it.
#pragma once

#include <memory>
#include <string>

#include <opencv2/core.hpp>

#include "ui/frame_sink.h"

namespace dockring {

enum class VideoFileFormat {
  H264Mp4,       // "mp4:": small, for watching
  Ffv1Matroska,  // "mkv:": lossless, for replaying into the detector
};

class VideoFileSink : public FrameSink {
 public:
  // Null with `error` when `path` cannot be written.
  static std::unique_ptr<VideoFileSink> open(const std::string& path, double fps,
                                             std::string* error,
                                             VideoFileFormat format = VideoFileFormat::H264Mp4);
  ~VideoFileSink() override;

  // False with error() set when the encoder or the file refuses ("No space left on device").
  bool write(const cv::Mat& frame) override;
  bool close() override;
  std::string describe() const override {
    return (format_ == VideoFileFormat::H264Mp4 ? "mp4:" : "mkv:") + path_;
  }

  int64_t framesWritten() const { return frames_; }
  // Set once when the frame size had to be padded to even.
  const std::string& note() const { return note_; }

 private:
  struct Encoder;  // the FFmpeg contexts

  VideoFileSink();
  bool start(cv::Size size);
  bool encode(const cv::Mat& bgr);
  bool drain();
  bool failed(const std::string& what, int code);

  std::string path_;
  VideoFileFormat format_ = VideoFileFormat::H264Mp4;
  double fps_ = 30;
  std::unique_ptr<Encoder> encoder_;
  cv::Size size_;
  cv::Mat fitted_;
  cv::Mat planar_;  // the frame in I420, for H.264
  int64_t frames_ = 0;
  bool closed_ = false;
  std::string note_;
};

}  // namespace dockring
