// Strange frames the detector must answer quickly and without crashing.
#include <chrono>
#include <stdexcept>

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include "detector/detector.h"
#include "tests/test_scenes.h"

namespace dockring {

namespace {
const Ellipse kRing{160, 120, 60, 45, 0.4};

// The ring drawn at 8 bits, converted to `type` with `scale`.
cv::Mat ringAs(int type, double scale) {
  const cv::Mat gray = test::ellipseImage({320, 240}, kRing, 40, 200);
  cv::Mat out;
  gray.convertTo(out, type, scale);
  return out;
}

bool foundRing(const Detection& d) {
  return !d.ellipses.empty() &&
         std::hypot(d.ellipses[0].ellipse.x - kRing.x, d.ellipses[0].ellipse.y - kRing.y) < 1.5;
}
}  // namespace

TEST_CASE("tiny and degenerate frames give no ellipse", "[hostile]") {
  EllipseDetector detector;
  for (const cv::Size s :
       {cv::Size(0, 0), cv::Size(1, 1), cv::Size(1, 100000), cv::Size(100000, 1), cv::Size(7, 7)}) {
    const cv::Mat img = s.area() > 0 ? cv::Mat(s, CV_8UC1, cv::Scalar(128)) : cv::Mat();
    CHECK(detector.detect(img, DetectMode::All).ellipses.empty());
  }
  for (int value : {0, 255}) {
    CHECK(detector.detect(cv::Mat(480, 640, CV_8UC1, cv::Scalar(value)), DetectMode::All)
              .ellipses.empty());
  }
}

TEST_CASE("a 20000x20000 frame is refused with the pixel limit, before any buffer", "[hostile]") {
  EllipseDetector detector;
  const cv::Mat huge(20000, 20000, CV_8UC1);  // never touched: the refusal comes first
  try {
    detector.detect(huge, DetectMode::Ring);
    FAIL("no exception");
  } catch (const std::length_error& e) {
    CHECK(std::string(e.what()) == "frame too large (20000x20000, the limit is 100000000 pixels)");
  }
  CHECK(detector.edges().gray.total() < 1000u * 1000u);
  CHECK(oversizeReason({20000, 20000}) == "20000x20000, the limit is 100000000 pixels");
  // The largest frame a camera may be asked for (8192x8192, 67 Mpixels) is under the limit.
  CHECK(oversizeReason({8192, 8192}).empty());
}

TEST_CASE("16-bit, float, signed and 4-channel frames are converted and detected", "[hostile]") {
  EllipseDetector detector;
  CHECK(foundRing(detector.detect(ringAs(CV_16U, 256), DetectMode::Ring)));
  CHECK(foundRing(detector.detect(ringAs(CV_32F, 1 / 255.0), DetectMode::Ring)));
  CHECK(foundRing(detector.detect(ringAs(CV_64F, 1000), DetectMode::Ring)));
  CHECK(
      foundRing(detector.detect(ringAs(CV_16S, -1), DetectMode::All)));  // inverted: bright inside
  cv::Mat bgra;
  cv::cvtColor(ringAs(CV_8U, 1), bgra, cv::COLOR_GRAY2BGRA);
  CHECK(foundRing(detector.detect(bgra, DetectMode::Ring)));
  cv::Mat nan(240, 320, CV_32F, cv::Scalar(std::nan("")));
  CHECK(detector.detect(nan, DetectMode::All).ellipses.empty());
  CHECK_THROWS_AS(detector.detect(cv::Mat(240, 320, CV_8UC2, cv::Scalar(1, 2)), DetectMode::Ring),
                  cv::Exception);
}

TEST_CASE("noise, a 1-pixel checkerboard and a raw Bayer mosaic get an answer", "[hostile]") {
  EllipseDetector detector;
  cv::Mat noise(720, 1280, CV_8UC1);
  cv::randu(noise, 0, 256);
  cv::Mat checker(720, 1280, CV_8UC1);
  for (int y = 0; y < checker.rows; ++y) {
    for (int x = 0; x < checker.cols; ++x) checker.at<uint8_t>(y, x) = ((x + y) % 2) ? 255 : 0;
  }
  cv::Mat bayer = ringAs(CV_8U, 1);
  for (int y = 0; y < bayer.rows; y += 2) {
    for (int x = 0; x < bayer.cols; x += 2) bayer.at<uint8_t>(y, x) /= 2;
  }
  for (const cv::Mat* img : {&noise, &checker, &bayer}) {
    const auto start = std::chrono::steady_clock::now();
    const Detection d = detector.detect(*img, DetectMode::All);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // A bound against blow-ups (seconds per frame), not a speed figure: those are `dockring
    // bench`'s.
    CHECK(seconds < 5.0);
    CHECK(d.ellipses.size() < 200);
  }
}

}  // namespace dockring
