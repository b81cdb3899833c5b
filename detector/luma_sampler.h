// Bilinear luminance of an image at sub-pixel places: what the searches along a ring's normals
// (profile_search, blur_correction) read their profiles from.
#pragma once

#include <opencv2/core.hpp>

namespace dockring {

// Bilinear luminance of an 8-bit gray, BGR or BGRA image; the caller keeps (x, y) at least one
// pixel inside the last row and column.
class LumaSampler {
 public:
  explicit LumaSampler(const cv::Mat& image) : image_(image), channels_(image.channels()) {}

  float at(double x, double y) const {
    const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
    const float fx = static_cast<float>(x - x0), fy = static_cast<float>(y - y0);
    const uchar* r0 = image_.ptr<uchar>(y0) + x0 * channels_;
    const uchar* r1 = image_.ptr<uchar>(y0 + 1) + x0 * channels_;
    const float top = (1 - fx) * luma(r0) + fx * luma(r0 + channels_);
    const float bottom = (1 - fx) * luma(r1) + fx * luma(r1 + channels_);
    return (1 - fy) * top + fy * bottom;
  }

 private:
  float luma(const uchar* p) const {
    if (channels_ == 1) return p[0];
    return 0.114f * p[0] + 0.587f * p[1] + 0.299f * p[2];  // BGR, as cv::cvtColor weighs them
  }

  const cv::Mat& image_;
  int channels_;
};

}  // namespace dockring
