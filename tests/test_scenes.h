// Images drawn in code for the tests, from fixed seeds.
#pragma once

#include <cmath>
#include <random>

#include <opencv2/imgproc.hpp>

#include "detector/arcs.h"
#include "detector/edges.h"
#include "detector/ellipse_geometry.h"

namespace dockring::test {

// Draws a filled ellipse (anti-aliased, sub-pixel) of grey `inside` onto `img`. cv::ellipse's
// filled anti-aliased shape comes out half a pixel larger than its axes (measured by area), so
// the axes are drawn half a pixel smaller to put the boundary where `e` says.
inline void fillEllipse(cv::Mat& img, const Ellipse& e, double inside) {
  constexpr int kShift = 4;
  constexpr double s = 1 << kShift;
  cv::ellipse(img, cv::Point(std::lround(e.x * s), std::lround(e.y * s)),
              cv::Size(std::lround((e.a - 0.5) * s), std::lround((e.b - 0.5) * s)),
              e.angleRad * 180.0 / M_PI, 0, 360, cv::Scalar::all(inside), cv::FILLED, cv::LINE_AA,
              kShift);
}

// The box of `e` scaled by `scale` about its centre, in an image drawn `supersample` times larger
// (pixel centres kept in place) to be reduced by cv::INTER_AREA: cv::ellipse's filled shape.
inline cv::RotatedRect supersampledBox(const Ellipse& e, double scale, int supersample) {
  const double f = supersample;
  return {
      cv::Point2f(static_cast<float>((e.x + 0.5) * f - 0.5),
                  static_cast<float>((e.y + 0.5) * f - 0.5)),
      cv::Size2f(static_cast<float>(2 * scale * e.a * f), static_cast<float>(2 * scale * e.b * f)),
      static_cast<float>(e.angleRad * 180 / M_PI)};
}

// A gray image of one ellipse: `inside` grey within, `outside` around it.
inline cv::Mat ellipseImage(cv::Size size, const Ellipse& e, double inside, double outside) {
  cv::Mat img(size, CV_8UC1, cv::Scalar::all(outside));
  fillEllipse(img, e, inside);
  return img;
}

// Adds zero-mean Gaussian noise of standard deviation `sigma`, from a fixed seed.
inline void addNoise(cv::Mat& img, double sigma, int seed) {
  cv::RNG rng(seed);
  cv::Mat noise(img.size(), CV_32FC(img.channels()));
  rng.fill(noise, cv::RNG::NORMAL, 0, sigma);
  cv::Mat f;
  img.convertTo(f, CV_32F);
  f += noise;
  f.convertTo(img, img.type());
}

// Draws a ring: its face (1.3x the inner ellipse) of grey `face`, the hatch inside of `hatch`.
inline void fillRing(cv::Mat& img, const Ellipse& inner, double face, double hatch) {
  Ellipse outer = inner;
  outer.a *= 1.3;
  outer.b *= 1.3;
  fillEllipse(img, outer, face);
  fillEllipse(img, inner, hatch);
}

// The docking ring as the tracker sees it: a dark hatch (25) inside the ring's bright face (190,
// 1.3x the inner ellipse) on a mid-gray background (70), with noise of `sigma` from `seed`.
inline cv::Mat ringScene(cv::Size size, const Ellipse& inner, double sigma, int seed) {
  cv::Mat img(size, CV_8UC1, cv::Scalar(70));
  fillRing(img, inner, 190, 25);
  addNoise(img, sigma, seed);
  return img;
}

// A random ellipse inside a frame of `size`, semi-axes in [minB, maxA], b/a >= minRatio.
inline Ellipse randomEllipse(std::mt19937& rng, cv::Size size, double minB, double maxA,
                             double minRatio) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Ellipse e;
  e.a = minB + (maxA - minB) * u(rng);
  e.b = std::max(minB, e.a * (minRatio + (1.0 - minRatio) * u(rng)));
  e.angleRad = M_PI * u(rng);
  e.x = e.a + 4 + (size.width - 2 * e.a - 8) * u(rng);
  e.y = e.a + 4 + (size.height - 2 * e.a - 8) * u(rng);
  return e;
}

// Edges and arcs of an image, with default options.
struct EdgesAndArcs {
  EdgeMap edges;
  ArcSet arcs;
};

inline EdgesAndArcs edgesAndArcs(const cv::Mat& img) {
  EdgesAndArcs x;
  detectEdges(img, {}, &x.edges);
  extractArcs(x.edges, {}, &x.arcs);
  return x;
}

}  // namespace dockring::test
