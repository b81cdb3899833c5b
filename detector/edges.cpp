#include "detector/edges.h"

#include <opencv2/imgproc.hpp>

namespace dockring {

std::string EdgeOptions::Check() const {
  if (blurKernel != 0 && (blurKernel < 3 || blurKernel % 2 == 0 || blurKernel > 31)) {
    return "edges.blur_kernel must be 0 or an odd number in [3, 31]";
  }
  if (blurSigma < 0) return "edges.blur_sigma must be >= 0";
  if (!(cannyLow > 0)) return "edges.canny_low must be > 0";
  if (!(cannyHigh >= cannyLow)) return "edges.canny_high must be >= edges.canny_low";
  return "";
}

void detectEdges(const cv::Mat& image, const EdgeOptions& options, EdgeMap* out) {
  CV_Assert(image.depth() == CV_8U);
  const int channels = image.channels();
  if (channels == 1) {
    image.copyTo(out->gray);
  } else if (channels == 3) {
    cv::cvtColor(image, out->gray, cv::COLOR_BGR2GRAY);
  } else if (channels == 4) {
    cv::cvtColor(image, out->gray, cv::COLOR_BGRA2GRAY);
  } else {
    CV_Error(cv::Error::BadNumChannels, "detectEdges: 1, 3 or 4 channels expected");
  }
  if (options.blurKernel > 0) {
    cv::GaussianBlur(out->gray, out->gray, cv::Size(options.blurKernel, options.blurKernel),
                     options.blurSigma, options.blurSigma, cv::BORDER_REPLICATE);
  }
  // Both 3x3 Sobel derivatives in one pass (the same values as two cv::Sobel calls).
  cv::spatialGradient(out->gray, out->dx, out->dy, 3, cv::BORDER_REPLICATE);
  cv::Canny(out->dx, out->dy, out->edges, options.cannyLow, options.cannyHigh, true);
}

}  // namespace dockring
