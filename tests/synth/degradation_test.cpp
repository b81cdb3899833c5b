#include <catch2/catch.hpp>

#include <opencv2/imgproc.hpp>

#include "synth/degradation.h"

TEST_CASE("degradations are deterministic per seed and frame, and vary between frames") {
  const auto a = dockring::degradationFor(3, 7, {640, 480}, {320, 240});
  const auto b = dockring::degradationFor(3, 7, {640, 480}, {320, 240});
  CHECK(a.noiseSigma == b.noiseSigma);
  CHECK(a.occluder == b.occluder);
  int occluded = 0, blurred = 0, jpeg = 0;
  for (int i = 0; i < 200; ++i) {
    const auto d = dockring::degradationFor(3, i, {640, 480}, {320, 240});
    occluded += d.occluder;
    blurred += d.defocusSigma > 0;
    jpeg += d.jpegQuality > 0;
    CHECK(d.noiseSigma >= 1.5);
  }
  CHECK(occluded > 20);
  CHECK(blurred > 30);
  CHECK(jpeg > 30);
}

TEST_CASE("noise of the stated sigma and an arm are applied") {
  cv::Mat flat(240, 320, CV_8UC3, cv::Scalar::all(128));
  dockring::Degradation d;
  d.noiseSigma = 5;
  cv::Mat noisy = flat.clone();
  dockring::applyDegradation(d, 1, &noisy);
  cv::Scalar mean, stddev;
  cv::meanStdDev(noisy, mean, stddev);
  CHECK(stddev[0] == Approx(5).epsilon(0.1));
  d = {};
  d.occluder = true;
  d.armFrom = {0, 120};
  d.armTo = {160, 120};
  d.armWidth = 20;
  cv::Mat arm = flat.clone();
  dockring::applyDegradation(d, 1, &arm);
  CHECK(arm.at<cv::Vec3b>(120, 80)[0] < 110);
  CHECK(arm.at<cv::Vec3b>(20, 300)[0] == 128);
}

TEST_CASE("the noise, added a row at a time, is one whole-frame draw of the seed's RNG") {
  // The synth sets' figures depend on it: the frames of a seed stay what they were.
  cv::Mat image(90, 121, CV_8UC3);
  cv::randu(image, 0, 256);
  dockring::Degradation d;
  d.noiseSigma = 4;
  cv::Mat rowwise = image.clone();
  dockring::applyDegradation(d, 9, &rowwise);
  cv::Mat noise(image.size(), CV_32FC3), whole;
  cv::RNG rng(9);
  rng.fill(noise, cv::RNG::NORMAL, 0, d.noiseSigma);
  image.convertTo(whole, CV_32FC3);
  whole += noise;
  whole.convertTo(whole, CV_8UC3);
  CHECK(cv::countNonZero(rowwise.reshape(1) != whole.reshape(1)) == 0);
  CHECK(cv::countNonZero(rowwise.reshape(1) != image.reshape(1)) > static_cast<int>(image.total()));
}
