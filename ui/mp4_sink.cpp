#include "ui/mp4_sink.h"

#include <opencv2/imgproc.hpp>

namespace dockring {

std::unique_ptr<Mp4Sink> Mp4Sink::open(const std::string& path, double fps, std::string* error) {
  std::string reason;
  if (!outputPathWritable(path, &reason)) {
    *error = "cannot write " + path + " (" + reason + ")";
    return nullptr;
  }
  auto sink = std::unique_ptr<Mp4Sink>(new Mp4Sink);
  sink->path_ = path;
  sink->fps_ = fps > 0 ? fps : 30.0;
  return sink;
}

bool Mp4Sink::write(const cv::Mat& frame) {
  if (!writer_.isOpened()) {
    // H.264 in 4:2:0 needs even sizes.
    size_ = {frame.cols + frame.cols % 2, frame.rows + frame.rows % 2};
    if (size_ != frame.size()) {
      note_ = std::to_string(frame.cols) + "x" + std::to_string(frame.rows) + " padded to " +
              std::to_string(size_.width) + "x" + std::to_string(size_.height) + " for H.264";
    }
    writer_.open(path_, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('a', 'v', 'c', '1'), fps_, size_);
    if (!writer_.isOpened()) {
      error_ = "cannot open " + path_ + " for H.264 (no encoder, or the path went away)";
      return false;
    }
  }
  if (frame.size() == size_) {
    writer_.write(frame);
  } else if (frame.cols <= size_.width && frame.rows <= size_.height) {
    cv::Mat padded;
    cv::copyMakeBorder(frame, padded, 0, size_.height - frame.rows, 0, size_.width - frame.cols,
                       cv::BORDER_REPLICATE);
    writer_.write(padded);
  } else {
    cv::Mat fitted;
    cv::resize(frame, fitted, size_, 0, 0, cv::INTER_AREA);
    writer_.write(fitted);
  }
  ++frames_;
  return true;
}

bool Mp4Sink::close() {
  if (writer_.isOpened()) writer_.release();
  return true;
}

}  // namespace dockring
