#include "app/demo_scene.h"

#include <cmath>
#include <random>

#include <opencv2/imgproc.hpp>

namespace dockring {

namespace {
constexpr int kShift = 4;  // cv::ellipse sub-pixel bits
constexpr double kScale = 1 << kShift;

// cv::ellipse's filled anti-aliased shape is half a pixel larger than its axes.
void fillEllipse(cv::Mat& img, const Ellipse& e, const cv::Scalar& colour) {
  cv::ellipse(img, cv::Point(std::lround(e.x * kScale), std::lround(e.y * kScale)),
              cv::Size(std::lround((e.a - 0.5) * kScale), std::lround((e.b - 0.5) * kScale)),
              e.angleRad * 180.0 / M_PI, 0, 360, colour, cv::FILLED, cv::LINE_AA, kShift);
}
}  // namespace

DemoScene drawDemoScene(int width, int height, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  DemoScene scene;
  scene.image = cv::Mat(height, width, CV_8UC3, cv::Scalar(8, 8, 10));
  cv::Mat& img = scene.image;
  for (int i = 0; i < width * height / 2000; ++i) {
    const cv::Point star(int(unit(rng) * width), int(unit(rng) * height));
    cv::circle(img, star, 0, cv::Scalar::all(120 + 120 * unit(rng)), -1);
  }
  const double s = std::min(width, height);
  const cv::Point2d c(width * (0.45 + 0.1 * unit(rng)), height * (0.45 + 0.1 * unit(rng)));
  const double tilt = 0.75 + 0.2 * unit(rng);  // b / a of the projected ring
  const double roll = unit(rng) * M_PI;
  // Hexagonal panel, foreshortened like the ring.
  std::vector<cv::Point> hexagon;
  for (int k = 0; k < 6; ++k) {
    const double t = k * M_PI / 3 + 0.2;
    const double u = 0.42 * s * std::cos(t), v = 0.42 * s * tilt * std::sin(t);
    hexagon.emplace_back(int(c.x + u * std::cos(roll) - v * std::sin(roll)),
                         int(c.y + u * std::sin(roll) + v * std::cos(roll)));
  }
  cv::fillConvexPoly(img, hexagon, cv::Scalar(70, 110, 120), cv::LINE_AA);
  scene.ring = Ellipse{c.x, c.y, 0.2 * s, 0.2 * s * tilt, roll};
  Ellipse face = scene.ring;
  face.a *= 1.3;
  face.b *= 1.3;
  fillEllipse(img, face, cv::Scalar(150, 190, 200));
  fillEllipse(img, scene.ring, cv::Scalar(20, 22, 25));
  // Bolts on the panel: small round distractors.
  for (int k = 0; k < 6; ++k) {
    const double t = k * M_PI / 3 + 0.7;
    const cv::Point bolt(int(c.x + 0.34 * s * std::cos(t + roll)),
                         int(c.y + 0.34 * s * tilt * std::sin(t + roll)));
    cv::circle(img, bolt, std::max(2, int(0.015 * s)), cv::Scalar(220, 220, 220), -1, cv::LINE_AA);
  }
  cv::Mat noise(img.size(), CV_16SC3);
  cv::randn(noise, 0, 6);
  cv::Mat noisy;
  img.convertTo(noisy, CV_16SC3);
  noisy += noise;
  noisy.convertTo(img, CV_8UC3);
  return scene;
}

}  // namespace dockring
