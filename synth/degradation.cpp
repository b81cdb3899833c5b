#include "synth/degradation.h"

#include <cmath>
#include <random>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace dockring {

Degradation degradationFor(uint32_t seed, int frame, cv::Size size, cv::Point2d aim) {
  std::mt19937 rng(seed * 1000003u + static_cast<uint32_t>(frame) * 7u + 1u);
  std::uniform_real_distribution<double> u(0, 1);
  Degradation d;
  const double scale = std::min(size.width, size.height);
  if (u(rng) < 0.25) {
    d.occluder = true;
    const double side = 2 * M_PI * u(rng);
    d.armFrom = cv::Point2d(size.width / 2.0 + size.width * std::cos(side),
                            size.height / 2.0 + size.height * std::sin(side));
    // Reach part of the way to the aim point: the ring stays mostly visible.
    const double reach = 0.55 + 0.3 * u(rng);
    d.armTo = d.armFrom + reach * (aim - d.armFrom);
    d.armWidth = scale * (0.04 + 0.05 * u(rng));
  }
  if (u(rng) < 0.3) d.defocusSigma = 0.8 + 1.2 * u(rng);
  if (u(rng) < 0.2) {
    d.motionLength = 3 + static_cast<int>(6 * u(rng));
    d.motionAngle = M_PI * u(rng);
  }
  d.noiseSigma = 1.5 + 4.5 * u(rng);
  if (u(rng) < 0.3) d.jpegQuality = 35 + static_cast<int>(50 * u(rng));
  return d;
}

void applyDegradation(const Degradation& d, uint32_t noiseSeed, cv::Mat* image) {
  if (d.occluder) {
    const cv::Point2d dir = d.armTo - d.armFrom;
    const double len = std::hypot(dir.x, dir.y);
    if (len > 0) {
      const cv::Point2d n(-dir.y / len * d.armWidth / 2, dir.x / len * d.armWidth / 2);
      const std::vector<cv::Point> arm = {d.armFrom + n, d.armTo + n, d.armTo - n, d.armFrom - n};
      cv::fillConvexPoly(*image, arm, cv::Scalar(95, 95, 100), cv::LINE_AA);
      cv::circle(*image, d.armTo, static_cast<int>(d.armWidth * 0.7), cv::Scalar(70, 70, 75),
                 cv::FILLED, cv::LINE_AA);
    }
  }
  if (d.defocusSigma > 0) cv::GaussianBlur(*image, *image, cv::Size(), d.defocusSigma);
  if (d.motionLength > 1) {
    cv::Mat kernel = cv::Mat::zeros(d.motionLength, d.motionLength, CV_32F);
    const double c = (d.motionLength - 1) / 2.0;
    cv::line(kernel, cv::Point2d(c - c * std::cos(d.motionAngle), c - c * std::sin(d.motionAngle)),
             cv::Point2d(c + c * std::cos(d.motionAngle), c + c * std::sin(d.motionAngle)),
             cv::Scalar(1.0), 1, cv::LINE_AA);
    kernel /= cv::sum(kernel)[0];
    cv::filter2D(*image, *image, -1, kernel);
  }
  if (d.noiseSigma > 0) {
    // A row at a time: whole-frame float copies are 11 MB each at 1280x720, and a live run's
    // memory peak is what they would set. The RNG draws in the same order, so the noise is the
    // same as one fill of the whole frame.
    cv::RNG rng(noiseSeed);
    cv::Mat noise(1, image->cols, CV_32FC(image->channels()));
    cv::Mat row;
    for (int y = 0; y < image->rows; ++y) {
      rng.fill(noise, cv::RNG::NORMAL, 0, d.noiseSigma);
      image->row(y).convertTo(row, noise.type());
      row += noise;
      row.convertTo(image->row(y), image->type());
    }
  }
  if (d.jpegQuality > 0) {
    std::vector<uchar> bytes;
    cv::imencode(".jpg", *image, bytes, {cv::IMWRITE_JPEG_QUALITY, d.jpegQuality});
    *image = cv::imdecode(bytes, cv::IMREAD_COLOR);
  }
}

}  // namespace dockring
