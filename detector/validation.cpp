#include "detector/validation.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace dockring {

std::string ValidationOptions::Check() const {
  if (!(inlierDistance > 0)) return "validation.inlier_distance must be > 0";
  if (!(minArcScore >= 0 && minArcScore <= 1)) return "validation.min_arc_score must be in [0, 1]";
  if (supportRadius < 0 || supportRadius > 3) return "validation.support_radius must be in [0, 3]";
  if (!(supportCosine >= -1 && supportCosine <= 1)) {
    return "validation.support_cosine must be in [-1, 1]";
  }
  if (!(minSupportTwoArcs >= 0 && minSupportTwoArcs <= 1)) {
    return "validation.min_support_two_arcs must be in [0, 1]";
  }
  if (!(minInsideShare > 0 && minInsideShare <= 1)) {
    return "validation.min_inside_share must be in (0, 1]";
  }
  return "";
}

double arcScore(const std::vector<cv::Point>& points,
                const std::vector<std::pair<int, int>>& ranges, const Ellipse& e,
                double inlierDistance, double* worstArc) {
  const EllipseFrame frame(e);
  int total = 0, inliers = 0;
  double worst = ranges.empty() ? 0.0 : 1.0;
  for (const auto& [b, end] : ranges) {
    int arcInliers = 0;
    for (int i = b; i < end; ++i) {
      if (std::abs(frame.rayDistance(points[i].x, points[i].y)) < inlierDistance) ++arcInliers;
    }
    total += end - b;
    inliers += arcInliers;
    worst = std::min(worst, end > b ? double(arcInliers) / (end - b) : 0.0);
  }
  if (worstArc) *worstArc = worst;
  return total > 0 ? double(inliers) / total : 0.0;
}

namespace {

// About one perimeter sample per pixel.
int perimeterSamples(const Ellipse& e) {
  return std::clamp(static_cast<int>(ellipsePerimeter(e)), 16, 8192);
}

// perimeterSupport over `samples` evenly spaced perimeter points.
PerimeterSupport supportAt(const EdgeMap& edges, const Ellipse& e, Polarity polarity,
                           const ValidationOptions& o, double stopBelow, int samples,
                           std::vector<cv::Point>* backing = nullptr) {
  const int w = edges.edges.cols, h = edges.edges.rows, r = o.supportRadius;
  const double ca = std::cos(e.angleRad), sa = std::sin(e.angleRad);
  int inside = 0, hits = 0, tightHits = 0, near = 0;
  // (cos t, sin t) advanced by a fixed rotation per sample instead of two calls each.
  const double cd = std::cos(2.0 * M_PI / samples), sd = std::sin(2.0 * M_PI / samples);
  double ct = 1.0, st = 0.0;
  for (int k = 0; k < samples;
       ++k, std::tie(ct, st) = std::make_pair(ct * cd - st * sd, st * cd + ct * sd)) {
    // The best support still possible: every remaining sample inside and backed, or all outside.
    const int left = samples - k;
    if (stopBelow > 0 && k > 0 && (hits + left) < stopBelow * (inside + left) &&
        (inside == 0 || hits < stopBelow * inside)) {
      break;
    }
    const double px = e.x + e.a * ct * ca - e.b * st * sa;
    const double py = e.y + e.a * ct * sa + e.b * st * ca;
    const int ix = cvRound(px), iy = cvRound(py);
    if (ix < r || iy < r || ix >= w - r || iy >= h - r) continue;
    ++inside;
    if (!edgeNear(edges, ix, iy, r)) continue;
    ++near;
    const double nu = ct / e.a, nv = st / e.b;
    const double nx = nu * ca - nv * sa, ny = nu * sa + nv * ca;
    const double nlen = std::sqrt(nx * nx + ny * ny);
    auto backs = [&](int x, int y) {
      return backsPerimeter(edges, x, y, nx / nlen, ny / nlen, polarity, o.supportCosine);
    };
    if (backs(ix, iy)) {
      ++hits;
      ++tightHits;
      if (backing) backing->emplace_back(ix, iy);
      continue;
    }
    bool hit = false;
    for (int dy = -r; dy <= r && !hit; ++dy) {
      for (int dx = -r; dx <= r && !hit; ++dx) {
        hit = backs(ix + dx, iy + dy);
        if (hit && backing) backing->emplace_back(ix + dx, iy + dy);
      }
    }
    hits += hit;
  }
  PerimeterSupport s;
  s.insideShare = double(inside) / samples;
  s.support = inside > 0 ? double(hits) / inside : 0.0;
  s.tightSupport = inside > 0 ? double(tightHits) / inside : 0.0;
  s.crossedShare = inside > 0 ? double(near - hits) / inside : 0.0;
  return s;
}

}  // namespace

PerimeterSupport perimeterSupport(const EdgeMap& edges, const Ellipse& e, Polarity polarity,
                                  const ValidationOptions& o, double stopBelow) {
  const int samples = perimeterSamples(e);
  // A quarter of the samples first: most candidates of a cluttered frame are far below the
  // bar, and a quarter of the work tells. Within reach of it, the full count decides.
  constexpr double kCoarseMargin = 0.15;
  if (stopBelow > kCoarseMargin && samples >= 64) {
    const PerimeterSupport coarse =
        supportAt(edges, e, polarity, o, stopBelow - kCoarseMargin, samples / 4);
    if (coarse.support < stopBelow - kCoarseMargin) return coarse;
  }
  return supportAt(edges, e, polarity, o, stopBelow, samples);
}

void backingPixels(const EdgeMap& edges, const Ellipse& e, Polarity polarity,
                   const ValidationOptions& o, std::vector<cv::Point>* out) {
  out->clear();
  supportAt(edges, e, polarity, o, 0.0, perimeterSamples(e), out);
}

}  // namespace dockring
