#include "gst/i420_to_bgr.h"

#include <stdexcept>

extern "C" {
#include <libswscale/swscale.h>
}

namespace dockring {

I420ToBgr::~I420ToBgr() {
  sws_freeContext(context_);
}

void I420ToBgr::convert(const unsigned char* const planes[3], const int strides[3], int width,
                        int height, cv::Mat* bgr) {
  context_ = sws_getCachedContext(context_, width, height, AV_PIX_FMT_YUV420P, width, height,
                                  AV_PIX_FMT_BGR24, SWS_BICUBIC, nullptr, nullptr, nullptr);
  if (context_ == nullptr) throw std::runtime_error("swscale cannot convert I420 to BGR");
  bgr->create(height, width, CV_8UC3);
  unsigned char* out[1] = {bgr->data};
  const int outStride[1] = {static_cast<int>(bgr->step[0])};
  sws_scale(context_, planes, strides, 0, height, out, outStride);
}

}  // namespace dockring
