#pragma once

#include <opencv2/core.hpp>

struct SwsContext;

namespace dockring {

// Converts I420 frames to BGR with FFmpeg's swscale, called as OpenCV's FFmpeg reader calls it
// (bicubic, the default BT.601 tables), so that the element sees the pixels `dockring run
// --source file:` sees from the same decoded frames and finds the same ellipses.
class I420ToBgr {
 public:
  I420ToBgr() = default;
  I420ToBgr(const I420ToBgr&) = delete;
  I420ToBgr& operator=(const I420ToBgr&) = delete;
  ~I420ToBgr();

  // Fills *bgr (w x h, CV_8UC3) from the three planes and their strides in bytes.
  void convert(const unsigned char* const planes[3], const int strides[3], int width, int height,
               cv::Mat* bgr);

 private:
  SwsContext* context_ = nullptr;
};

}  // namespace dockring
