// libFuzzer target: the detector on arbitrary bytes, decoded as an image file or taken as a raw
// buffer of fuzzer-chosen size, depth and channels. Any crash, hang or sanitizer report fails.
#include <cstddef>
#include <cstdint>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>

#include "detector/detector.h"
#include "detector/tracking.h"

namespace {

// The raw layout: byte 0 = 'R', 1-2 = cols, 3-4 = rows (each up to 1023), 5 = depth,
// 6 = channels; the pixels repeat the rest of the input.
cv::Mat rawImage(const uint8_t* data, size_t size) {
  if (size < 8) return {};
  const int cols = (data[1] | data[2] << 8) % 1024, rows = (data[3] | data[4] << 8) % 1024;
  const int depth = data[5] % 7, channels = 1 + data[6] % 4;
  if (cols == 0 || rows == 0) return {};
  cv::Mat image(rows, cols, CV_MAKETYPE(depth, channels));
  uint8_t* out = image.data;
  const size_t bytes = image.total() * image.elemSize(), payload = size - 7;
  for (size_t i = 0; i < bytes; ++i) out[i] = data[7 + i % payload];
  return image;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  cv::Mat image;
  if (size > 0 && data[0] == 'R') {
    image = rawImage(data, size);
  } else {
    try {
      image = cv::imdecode(cv::Mat(1, static_cast<int>(size), CV_8UC1, const_cast<uint8_t*>(data)),
                           cv::IMREAD_UNCHANGED);
    } catch (const cv::Exception&) {
      return 0;  // OpenCV's decoders refuse some inputs by throwing
    }
  }
  static dockring::EllipseDetector detector;
  static dockring::RingTracker tracker;
  try {
    detector.detect(image, dockring::DetectMode::All);
    detector.detect(image, dockring::DetectMode::Ring);
    tracker.track(image);
    tracker.track(image);  // the second call searches the window around the first answer
  } catch (const cv::Exception&) {
    // two channels: refused by design (see EllipseDetector::detect)
  } catch (const std::length_error&) {
    // above kMaxDetectPixels
  }
  return 0;
}
