// Numbered PNGs in a folder: 000000.png, 000001.png, ...
#pragma once

#include <memory>
#include <string>

#include "ui/frame_sink.h"

namespace dockring {

class PngSink : public FrameSink {
 public:
  // Creates the folder; null with `error` when it cannot be written.
  static std::unique_ptr<PngSink> open(const std::string& dir, std::string* error);

  bool write(const cv::Mat& frame) override;
  bool close() override { return true; }
  std::string describe() const override { return "png:" + dir_; }

 private:
  std::string dir_;
  int64_t next_ = 0;
};

// The sink that drops every frame ("none"): the detections file alone.
class NullSink : public FrameSink {
 public:
  bool write(const cv::Mat&) override { return true; }
  bool close() override { return true; }
  std::string describe() const override { return "none"; }
};

}  // namespace dockring
