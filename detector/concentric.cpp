#include "detector/concentric.h"

#include <algorithm>
#include <cmath>

namespace dockring {

std::string ConcentricOptions::Check() const {
  if (!(outerMin > 1 && outerMin <= outerMax)) {
    return "concentric.outer_min must be > 1 and <= concentric.outer_max";
  }
  if (!(innerMin > 0 && innerMin <= innerMax && innerMax < 1)) {
    return "concentric.inner_min and inner_max must lie in (0, 1), in order";
  }
  if (!(minSupport > 0 && minSupport <= 1)) return "concentric.min_support must be in (0, 1]";
  return "";
}

namespace {

// Scales along 64 rays from the centre at which an edge pixel backs a concentric ellipse of
// polarity `polarity`, within [lo, hi], one pixel apart along each ray.
void rayHits(const EdgeMap& edges, const Ellipse& e, Polarity polarity, double cosine, double lo,
             double hi, std::vector<double>* scales) {
  const int w = edges.edges.cols, h = edges.edges.rows;
  for (int k = 0; k < 64; ++k) {
    const double t = 2 * M_PI * k / 64;
    const Eigen::Vector2d p = ellipsePoint(e, t), n = ellipseNormal(e, t);
    const Eigen::Vector2d c(e.x, e.y), d = p - c;
    const double len = d.norm();
    if (len < 1) continue;
    for (double s = lo; s <= hi; s += 1.0 / len) {
      const Eigen::Vector2d q = c + s * d;
      const int x = cvRound(q.x()), y = cvRound(q.y());
      if (x < 0 || y < 0 || x >= w || y >= h) break;
      if (backsPerimeter(edges, x, y, n.x(), n.y(), polarity, cosine)) scales->push_back(s);
    }
  }
}

// The scale with the most hits within `width` of it (hits sorted), or 0 when there are none.
double modeOf(std::vector<double>* hits, double width) {
  std::sort(hits->begin(), hits->end());
  double best = 0;
  size_t bestCount = 0, j = 0;
  for (size_t i = 0; i < hits->size(); ++i) {
    while ((*hits)[i] - (*hits)[j] > 2 * width) ++j;
    if (i - j + 1 > bestCount) {
      bestCount = i - j + 1;
      best = 0.5 * ((*hits)[i] + (*hits)[j]);
    }
  }
  return best;
}

}  // namespace

double concentricPartner(const EdgeMap& edges, const Ellipse& e, Polarity polarity,
                         const ValidationOptions& validation, const ConcentricOptions& o,
                         std::vector<double>* scratch) {
  const Polarity other = opposite(polarity);
  double bestScale = 0, bestSupport = o.minSupport;
  const double pixel = 1.0 / std::max(1.0, e.b);  // one pixel, as a scale, at worst
  for (const auto& [lo, hi] :
       {std::make_pair(o.outerMin, o.outerMax), std::make_pair(o.innerMin, o.innerMax)}) {
    scratch->clear();
    rayHits(edges, e, other, validation.supportCosine, lo, hi, scratch);
    const double mode = modeOf(scratch, 1.5 * pixel);
    if (mode <= 0) continue;
    // The ray hits cluster where the partner is; the perimeter support at that scale decides.
    for (double scale : {mode - pixel, mode, mode + pixel}) {
      Ellipse s = e;
      s.a *= scale;
      s.b *= scale;
      const PerimeterSupport p = perimeterSupport(edges, s, other, validation, bestSupport);
      if (p.insideShare > 0.3 && p.support >= bestSupport) {
        bestSupport = p.support;
        bestScale = scale;
      }
    }
  }
  return bestScale;
}

}  // namespace dockring
