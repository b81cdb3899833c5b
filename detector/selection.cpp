#include "detector/selection.h"

#include <algorithm>
#include <cmath>

namespace dockring {

std::string SelectionOptions::Check() const {
  if (!(minSupportAll >= 0 && minSupportAll <= 1)) {
    return "selection.min_support_all must be in [0, 1]";
  }
  if (!(minSupportRing >= 0 && minSupportRing <= 1)) {
    return "selection.min_support_ring must be in [0, 1]";
  }
  if (!(sameEllipseIoU > 0 && sameEllipseIoU <= 1)) {
    return "selection.same_ellipse_iou must be in (0, 1]";
  }
  if (!(ringQualityMargin >= 0 && ringQualityMargin <= 1)) {
    return "selection.ring_quality_margin must be in [0, 1]";
  }
  if (maxEllipses < 1) return "selection.max_ellipses must be >= 1";
  if (!(minRingSemiAxis >= 0)) return "selection.min_ring_semi_axis must be >= 0";
  if (!(partnerBonus >= 0)) return "selection.partner_bonus must be >= 0";
  return "";
}

bool sameEllipse(const Ellipse& e1, const Ellipse& e2, double iou, PolygonScratch* scratch) {
  const double d = std::hypot(e1.x - e2.x, e1.y - e2.y);
  if (d > std::min(e1.a, e2.a)) return false;
  if (std::max(e1.a, e2.a) > 2.0 * std::min(e1.a, e2.a)) return false;
  // IoU is at most the smaller area over the larger: the polygon clipping only when that passes.
  const double area1 = e1.a * e1.b, area2 = e2.a * e2.b;
  if (std::min(area1, area2) < iou * std::max(area1, area2)) return false;
  // Nearly the same fit (the usual duplicate): the radius of one is within a factor 1 +- eps of
  // the other's in every direction, to first order in the shift, the axis changes and the turn,
  // so IoU >= ((1 - eps) / (1 + eps))^2 without clipping.
  const double bMin = std::min(e1.b, e2.b), aMax = std::max(e1.a, e2.a);
  double turn = std::fmod(std::abs(e1.angleRad - e2.angleRad), M_PI);
  turn = std::min(turn, M_PI - turn);
  const double eps =
      d / bMin +
      std::max(std::abs(e1.a - e2.a) / std::min(e1.a, e2.a), std::abs(e1.b - e2.b) / bMin) +
      (aMax / bMin - 1.0) * turn;
  if (eps < 0.5 && std::pow((1 - eps) / (1 + eps), 2) >= iou + 0.05) return true;
  // 32 vertices: IoU within about 0.5 %, plenty for telling duplicates apart, 4x cheaper than 64.
  return ellipseIoU(e1, e2, 32, scratch) >= iou;
}

void sortBestFirst(std::vector<DetectedEllipse>* candidates) {
  // Equal qualities ordered by position so the order is the same on every run (std::sort, as
  // stable_sort would allocate each frame).
  std::sort(candidates->begin(), candidates->end(),
            [](const DetectedEllipse& x, const DetectedEllipse& y) {
              if (x.quality != y.quality) return x.quality > y.quality;
              if (x.ellipse.x != y.ellipse.x) return x.ellipse.x < y.ellipse.x;
              if (x.ellipse.y != y.ellipse.y) return x.ellipse.y < y.ellipse.y;
              return x.ellipse.a < y.ellipse.a;
            });
}

void keepDistinct(const SelectionOptions& options, std::vector<DetectedEllipse>* candidates,
                  PolygonScratch* scratch) {
  auto& c = *candidates;
  sortBestFirst(candidates);
  size_t kept = 0;
  for (size_t i = 0; i < c.size() && static_cast<int>(kept) < options.maxEllipses; ++i) {
    bool duplicate = false;
    for (size_t k = 0; k < kept && !duplicate; ++k) {
      duplicate = sameEllipse(c[k].ellipse, c[i].ellipse, options.sameEllipseIoU, scratch);
    }
    if (!duplicate) c[kept++] = c[i];
  }
  c.resize(kept);
}

bool ringEligible(const DetectedEllipse& c, const SelectionOptions& options) {
  return c.polarity == Polarity::DarkInside && c.support >= options.minSupportRing &&
         c.ellipse.a >= options.minRingSemiAxis && !c.passedOver;
}

int chooseRing(const std::vector<DetectedEllipse>& candidates, const SelectionOptions& options) {
  double bestQuality = -1.0;
  for (const auto& c : candidates) {
    if (ringEligible(c, options)) bestQuality = std::max(bestQuality, c.quality);
  }
  // The ring's signature outranks a lone ellipse: a candidate with a concentric partner (or a
  // marker) stays in the running whatever its quality (partly hidden, it scores lower than a
  // complete circle) and its size counts partnerBonus more.
  auto rank = [&](const DetectedEllipse& c) {
    return c.ellipse.a * c.ellipse.b * (ringSigned(c) ? 1.0 + options.partnerBonus : 1.0);
  };
  int chosen = -1;
  for (int i = 0; i < static_cast<int>(candidates.size()); ++i) {
    const auto& c = candidates[i];
    if (!ringEligible(c, options)) continue;
    if (!ringSigned(c) && c.quality < bestQuality - options.ringQualityMargin) continue;
    if (chosen < 0 || rank(c) > rank(candidates[chosen])) chosen = i;
  }
  return chosen;
}

}  // namespace dockring
