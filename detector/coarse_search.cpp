// EllipseDetector's coarse-to-fine path for large frames (CoarseOptions).
#include <chrono>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "detector/detector.h"

namespace dockring {

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

// The smallest power of two that brings `size` to at most `maxPixels`.
int reductionFactor(cv::Size size, int maxPixels) {
  int factor = 1;
  while (static_cast<double>(size.width / factor) * (size.height / factor) > maxPixels &&
         size.width / (2 * factor) >= 8 && size.height / (2 * factor) >= 8) {
    factor *= 2;
  }
  return factor;
}

// A reduced-scale ellipse in full-resolution coordinates (pixel centres: x' = (x + 0.5) f - 0.5).
Ellipse scaledUp(const Ellipse& e, int f) {
  return {(e.x + 0.5) * f - 0.5, (e.y + 0.5) * f - 0.5, e.a * f, e.b * f, e.angleRad};
}

void scaleArcs(const ArcSet& from, int f, ArcSet* to) {
  to->arcs = from.arcs;
  to->points.resize(from.points.size());
  for (size_t i = 0; i < from.points.size(); ++i) {
    to->points[i] = {from.points[i].x * f + f / 2, from.points[i].y * f + f / 2};
  }
}

}  // namespace

std::string CoarseOptions::Check() const {
  if (maxPixels < 64 * 64) return "coarse.max_pixels must be >= 4096";
  return profile.Check();
}

bool EllipseDetector::detectCoarse(const cv::Mat& image, Detection* out) {
  if (!options_.coarse.enabled) return false;
  const int f = reductionFactor(image.size(), options_.coarse.maxPixels);
  if (f == 1) return false;
  const auto start = Clock::now();
  if (!coarseDetector_) {
    DetectorOptions reduced = options_;
    reduced.coarse.enabled = false;
    coarseDetector_ = std::make_unique<EllipseDetector>(reduced);
  }
  // Averaging f x f blocks: the reduced frame is also less noisy.
  cv::resize(image, reduced_, cv::Size(image.cols / f, image.rows / f), 0, 0, cv::INTER_AREA);
  const double resizeMs = msSince(start);
  coarseDetector_->detect(reduced_, DetectMode::Ring, out);
  Detection& result = *out;
  result.ms.edges += resizeMs;
  candidates_ = coarseDetector_->candidates();
  for (DetectedEllipse& c : candidates_) c.ellipse = scaledUp(c.ellipse, f);
  scaleArcs(coarseDetector_->arcs(), f, &arcs_);
  if (result.ellipses.empty()) {
    if (!options_.coarse.fullResolutionFallback) {
      result.ms.total = msSince(start);
      return true;
    }
    candidates_.clear();  // the direct path at full resolution finds its own
    arcs_.points.clear();
    arcs_.arcs.clear();
    return false;
  }
  const auto refineStart = Clock::now();
  DetectedEllipse& ring = result.ellipses[0];
  ring.ellipse = scaledUp(ring.ellipse, f);
  // The reduced scale's error is about a reduced pixel: search that far and a little more.
  const double range = 2.0 * f + 2;
  DetectedEllipse refit = ring;
  if (searchAlongNormals(image, ring.ellipse, ring.polarity, range, options_.coarse.profile,
                         options_.fit, options_.validation, &coarseProfile_, &refit) &&
      std::hypot(refit.ellipse.x - ring.ellipse.x, refit.ellipse.y - ring.ellipse.y) <= range &&
      std::abs(refit.ellipse.a - ring.ellipse.a) <= range) {
    // The evidence of the full-resolution fit: its points, as four arcs, are what is drawn.
    ring.ellipse = refit.ellipse;
    ring.support = refit.support;
    ring.tightSupport = refit.tightSupport;
    ring.arcs = refit.arcs;
    ring.arcCount = refit.arcCount;
    arcs_.points = coarseProfile_.arcs.points;
    arcs_.arcs = coarseProfile_.arcs.arcs;
  }
  result.ms.refine += msSince(refineStart);
  result.ms.total = msSince(start);
  return true;
}

}  // namespace dockring
