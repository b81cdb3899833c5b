// The coarse path's reduction of a large frame to gray (reduceToGray).
#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include "detector/gray_reduction.h"

namespace dockring {

namespace {

// The largest difference between `a` and `b`, in grey levels.
double maxDifference(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat d;
  cv::absdiff(a, b, d);
  double most = 0;
  cv::minMaxLoc(d, nullptr, &most);
  return most;
}

// OpenCV's pair: the block average, then the colour weights.
cv::Mat openCvGray(const cv::Mat& bgr, int f) {
  cv::Mat reduced, gray;
  cv::resize(bgr, reduced, cv::Size(bgr.cols / f, bgr.rows / f), 0, 0, cv::INTER_AREA);
  cv::cvtColor(reduced, gray, cv::COLOR_BGR2GRAY);
  return gray;
}

}  // namespace

TEST_CASE("a BGR frame reduced to gray matches OpenCV's resize and cvtColor", "[gray_reduction]") {
  // 1000 columns: 500 out, 31 runs of 16 and a tail of 4 for the plain loop.
  cv::Mat bgr(604, 1000, CV_8UC3);
  cv::randu(bgr, 0, 256);
  cv::Mat gray;
  reduceToGray(bgr, 2, &gray);
  REQUIRE(gray.type() == CV_8UC1);
  REQUIRE(gray.size() == cv::Size(500, 302));
  CHECK(maxDifference(gray, openCvGray(bgr, 2)) <= 1);
  // Each channel counts: a pure blue, green and red frame.
  for (int c = 0; c < 3; ++c) {
    cv::Scalar colour(0, 0, 0);
    colour[c] = 255;
    const cv::Mat plain(64, 64, CV_8UC3, colour);
    reduceToGray(plain, 2, &gray);
    CHECK(maxDifference(gray, openCvGray(plain, 2)) <= 1);
  }
  reduceToGray(bgr, 4, &gray);
  REQUIRE(gray.size() == cv::Size(250, 151));
  CHECK(maxDifference(gray, openCvGray(bgr, 4)) <= 1);
}

TEST_CASE("other images are averaged and keep their type", "[gray_reduction]") {
  cv::Mat mono(300, 400, CV_8UC1), deep(300, 400, CV_16UC3);
  cv::randu(mono, 0, 256);
  cv::randu(deep, 0, 65536);
  cv::Mat out, expected;
  reduceToGray(mono, 2, &out);
  cv::resize(mono, expected, cv::Size(200, 150), 0, 0, cv::INTER_AREA);
  CHECK(maxDifference(out, expected) == 0);
  reduceToGray(deep, 2, &out);
  CHECK(out.type() == CV_16UC3);
  CHECK(out.size() == cv::Size(200, 150));
}

TEST_CASE("larger factors, reached by halving, stay within a grey level of one average",
          "[gray_reduction]") {
  cv::RNG rng(11);
  // Sizes both factors divide, so that one cv::resize averages whole 4 x 4 or 8 x 8 blocks.
  cv::Mat mono(600, 1000, CV_8UC1), bgr(600, 1000, CV_8UC3), deep(600, 1000, CV_16UC1);
  rng.fill(mono, cv::RNG::UNIFORM, 0, 256);
  rng.fill(bgr, cv::RNG::UNIFORM, 0, 256);
  rng.fill(deep, cv::RNG::UNIFORM, 0, 65536);
  cv::Mat out, expected, scratch;
  for (int f : {4, 8}) {
    const cv::Size size(1000 / f, 600 / f);
    reduceToGray(mono, f, &out, &scratch);
    cv::resize(mono, expected, size, 0, 0, cv::INTER_AREA);
    REQUIRE(out.size() == size);
    CHECK(maxDifference(out, expected) <= 1);
    reduceToGray(bgr, f, &out, &scratch);
    REQUIRE(out.size() == size);
    CHECK(out.type() == CV_8UC1);
    CHECK(maxDifference(out, openCvGray(bgr, f)) <= 1);
    reduceToGray(deep, f, &out);
    cv::resize(deep, expected, size, 0, 0, cv::INTER_AREA);
    CHECK(out.type() == CV_16UC1);
    CHECK(maxDifference(out, expected) <= 1);
  }
  // Where f does not divide the size, the blocks keep f x f pixels and the rows and columns past
  // the last whole block are left out: pixel (x, y) of the reduction still averages the block
  // at (f x, f y), which the coarse path maps back by f.
  cv::Mat ramp(603, 1003, CV_8UC1);
  for (int y = 0; y < ramp.rows; ++y) {
    for (int x = 0; x < ramp.cols; ++x) ramp.at<uchar>(y, x) = static_cast<uchar>(x / 4);
  }
  reduceToGray(ramp, 4, &out, &scratch);
  REQUIRE(out.size() == cv::Size(250, 150));
  for (int x : {0, 100, 249}) CHECK(out.at<uchar>(75, x) == x);
}

TEST_CASE("a frame sampled down reads each block's central 2 x 2 pixels", "[gray_reduction]") {
  cv::Mat bgr(603, 1001, CV_8UC3);
  cv::randu(bgr, 0, 256);
  for (int f : {4, 8, 16}) {
    cv::Mat sampled;
    sampleToGray(bgr, f, &sampled);
    REQUIRE(sampled.type() == CV_8UC1);
    REQUIRE(sampled.size() == cv::Size(1001 / f, 603 / f));
    // Each output pixel is the gray of the 2 x 2 pixels from (f/2 - 1, f/2 - 1) in its block.
    double most = 0;
    cv::Mat one;
    for (int y = 0; y < sampled.rows; y += 7) {
      for (int x = 0; x < sampled.cols; x += 5) {
        reduceToGray(bgr(cv::Rect(x * f + f / 2 - 1, y * f + f / 2 - 1, 2, 2)), 2, &one);
        most = std::max(most, std::abs(double(sampled.at<uchar>(y, x)) - one.at<uchar>(0, 0)));
      }
    }
    INFO("f " << f);
    CHECK(most <= 1);
  }
  // At f 2 the block is the 2 x 2 block: the same as the average.
  cv::Mat two, average;
  sampleToGray(bgr, 2, &two);
  reduceToGray(bgr, 2, &average);
  CHECK(maxDifference(two, average) <= 1);
  // Gray and BGRA frames too.
  cv::Mat gray, bgra, fromGray, fromBgra, fromBgr;
  cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
  cv::cvtColor(bgr, bgra, cv::COLOR_BGR2BGRA);
  sampleToGray(gray, 8, &fromGray);
  sampleToGray(bgra, 8, &fromBgra);
  sampleToGray(bgr, 8, &fromBgr);
  CHECK(maxDifference(fromBgra, fromBgr) == 0);
  CHECK(maxDifference(fromGray, fromBgr) <= 2);
}

}  // namespace dockring
