#include "detector/edges.h"

#include <cmath>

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

namespace {

// 8-bit gray of any depth: 16-bit scaled by 1/256 (the high byte), signed and floating-point
// images stretched from their minimum to their maximum (their range is not known). Returns
// `image` itself when it already is 8-bit gray, else the converted copy in `gray`.
const cv::Mat& toGray8(const cv::Mat& image, cv::Mat* gray, cv::Mat* scratch) {
  const int channels = image.channels();
  if (channels != 1 && channels != 3 && channels != 4) {
    CV_Error(cv::Error::BadNumChannels, "detectEdges: 1, 3 or 4 channels expected");
  }
  const cv::Mat* src = &image;
  if (image.depth() != CV_8U) {
    if (image.depth() == CV_16U) {
      image.convertTo(*scratch, CV_8U, 1.0 / 256);
    } else {
      cv::Mat flat = image.reshape(1);
      double lo = 0, hi = 0;
      cv::minMaxLoc(flat, &lo, &hi);  // NaNs are skipped
      const double scale = hi > lo && std::isfinite(hi - lo) ? 255.0 / (hi - lo) : 0.0;
      image.convertTo(*scratch, CV_8U, scale, -lo * scale);
    }
    src = scratch;
  }
  if (channels == 1) return *src;
  cv::cvtColor(*src, *gray, channels == 3 ? cv::COLOR_BGR2GRAY : cv::COLOR_BGRA2GRAY);
  return *gray;
}

}  // namespace

void detectEdges(const cv::Mat& image, const EdgeOptions& options, EdgeMap* out) {
  const cv::Mat& gray = toGray8(image, &out->gray, &out->converted);
  if (options.blurKernel > 0) {
    // Blurred straight into out->gray: an 8-bit gray input is read in place, not copied.
    cv::GaussianBlur(gray, out->gray, cv::Size(options.blurKernel, options.blurKernel),
                     options.blurSigma, options.blurSigma, cv::BORDER_REPLICATE);
  } else if (&gray != &out->gray) {
    gray.copyTo(out->gray);
  }
  // Both 3x3 Sobel derivatives in one pass (the same values as two cv::Sobel calls).
  cv::spatialGradient(out->gray, out->dx, out->dy, 3, cv::BORDER_REPLICATE);
  cv::Canny(out->dx, out->dy, out->edges, options.cannyLow, options.cannyHigh, true);
}

}  // namespace dockring
