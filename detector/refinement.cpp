#include "detector/refinement.h"

#include <algorithm>
#include <cmath>

#include "detector/ellipse_fit.h"

namespace dockring {

std::string RefinementOptions::Check() const {
  if (iterations < 1 || iterations > 10) return "refinement.iterations must be in [1, 10]";
  return "";
}

std::string RefitOptions::Check() const {
  if (!(maxSemiAxis >= 0)) return "refit.max_semi_axis must be >= 0";
  if (!(minSupport >= 0 && minSupport <= 1)) return "refit.min_support must be in [0, 1]";
  if (gatherRadius < 1 || gatherRadius > 4) return "refit.gather_radius must be in [1, 4]";
  if (rounds < 1 || rounds > 10) return "refit.rounds must be in [1, 10]";
  if (!(maxOtherPolarity >= 0 && maxOtherPolarity <= 1)) {
    return "refit.max_other_polarity must be in [0, 1]";
  }
  if (!(repeatTolerance >= 0)) return "refit.repeat_tolerance must be >= 0";
  if (!(takenTolerance >= 0)) return "refit.taken_tolerance must be >= 0";
  return "";
}

namespace {

double magnitudeAt(const EdgeMap& edges, double x, double y) {
  const int w = edges.dx.cols, h = edges.dx.rows;
  x = std::clamp(x, 0.0, w - 1.001);
  y = std::clamp(y, 0.0, h - 1.001);
  const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
  const double fx = x - x0, fy = y - y0;
  auto mag = [&](int xx, int yy) {
    const double gx = edges.dx.at<short>(yy, xx), gy = edges.dy.at<short>(yy, xx);
    return std::sqrt(gx * gx + gy * gy);
  };
  return (1 - fy) * ((1 - fx) * mag(x0, y0) + fx * mag(x0 + 1, y0)) +
         fy * ((1 - fx) * mag(x0, y0 + 1) + fx * mag(x0 + 1, y0 + 1));
}

}  // namespace

Eigen::Vector2d subpixelEdge(const EdgeMap& edges, int x, int y) {
  const double gx = edges.dx.at<short>(y, x), gy = edges.dy.at<short>(y, x);
  const double g = std::sqrt(gx * gx + gy * gy);
  if (g <= 0) return {double(x), double(y)};
  const double ux = gx / g, uy = gy / g;
  const double m0 = g;
  const double mMinus = magnitudeAt(edges, x - ux, y - uy);
  const double mPlus = magnitudeAt(edges, x + ux, y + uy);
  const double denom = mMinus - 2.0 * m0 + mPlus;
  if (denom >= 0) return {double(x), double(y)};  // not a maximum along the gradient
  const double t = std::clamp(0.5 * (mMinus - mPlus) / denom, -0.5, 0.5);
  return {x + t * ux, y + t * uy};
}

void gatherSupport(const EdgeMap& edges, const Ellipse& e, Polarity polarity,
                   const ValidationOptions& o, std::vector<Eigen::Vector2d>* points) {
  const int samples = std::clamp(static_cast<int>(ellipsePerimeter(e)), 16, 8192);
  const int w = edges.edges.cols, h = edges.edges.rows, r = o.supportRadius;
  int lastX = -1, lastY = -1;
  // The ellipse's angle taken once; the same points and normals as ellipsePoint/ellipseNormal.
  const EllipseFrame frame(e);
  for (int k = 0; k < samples; ++k) {
    const double t = 2.0 * M_PI * k / samples;
    const double ct = std::cos(t), st = std::sin(t);
    const Eigen::Vector2d p = frame.point(ct, st);
    const int ix = static_cast<int>(std::lround(p.x())), iy = static_cast<int>(std::lround(p.y()));
    if (ix < r || iy < r || ix >= w - r || iy >= h - r || !edgeNear(edges, ix, iy, r)) continue;
    const Eigen::Vector2d n = frame.normal(ct, st);
    // The backing pixel nearest to the perimeter point, if any.
    double best = 1e9;
    int bx = -1, by = -1;
    for (int dy = -r; dy <= r; ++dy) {
      for (int dx = -r; dx <= r; ++dx) {
        const int x = ix + dx, y = iy + dy;
        if (!backsPerimeter(edges, x, y, n.x(), n.y(), polarity, o.supportCosine)) continue;
        const double d2 = std::pow(x - p.x(), 2) + std::pow(y - p.y(), 2);
        if (d2 < best) {
          best = d2;
          bx = x;
          by = y;
        }
      }
    }
    if (bx < 0 || (bx == lastX && by == lastY)) continue;
    lastX = bx;
    lastY = by;
    points->push_back(subpixelEdge(edges, bx, by));
  }
}

bool fitToSupport(const EdgeMap& edges, const Ellipse& e, Polarity polarity,
                  const ValidationOptions& validation, std::vector<Eigen::Vector2d>* scratch,
                  Ellipse* out) {
  scratch->clear();
  gatherSupport(edges, e, polarity, validation, scratch);
  return fitEllipseDirect(*scratch, out);  // refuses fewer than six points
}

void refineEllipse(const EdgeMap& edges, const ValidationOptions& validation,
                   const RefinementOptions& options, std::vector<Eigen::Vector2d>* scratch,
                   DetectedEllipse* d) {
  if (!options.enabled) return;
  for (int it = 0; it < options.iterations; ++it) {
    Ellipse refit;
    if (!fitToSupport(edges, d->ellipse, d->polarity, validation, scratch, &refit)) return;
    const PerimeterSupport s = perimeterSupport(edges, refit, d->polarity, validation);
    if (s.support < d->support || s.insideShare < validation.minInsideShare) return;
    d->ellipse = refit;
    d->support = s.support;
    d->tightSupport = s.tightSupport;
    d->quality = candidateQuality(d->arcScore, d->support, d->tightSupport);
  }
}

}  // namespace dockring
