#include "detector/hatch_look.h"

#include <algorithm>
#include <cmath>

#include "detector/ellipse_geometry.h"
#include "detector/grey_samples.h"

namespace dockring {

ProfileSearchOptions hatchProfile() {
  ProfileSearchOptions o;
  o.minContrast = 4.0;
  o.minSupport = 0.75;
  return o;
}

std::string HatchLookOptions::Check() const {
  if (!(minScale > 1 && maxScale >= minScale)) {
    return "hatch_look.min_scale must be > 1 and <= hatch_look.max_scale";
  }
  if (!(scaleStep > 1.01 && scaleStep <= 2)) return "hatch_look.scale_step must be in (1.01, 2]";
  if (!(reachShare > 0 && reachShare <= 0.5)) return "hatch_look.reach_share must be in (0, 0.5]";
  if (!(maxCentreOffset >= 0)) return "hatch_look.max_centre_offset must be >= 0";
  if (!(minStep >= 0)) return "hatch_look.min_step must be >= 0";
  if (!(maxInsideDifference >= 0)) return "hatch_look.max_inside_difference must be >= 0";
  return profile.Check();
}

bool findHatchAround(const cv::Mat& gray, const Ellipse& marker, const HatchLookOptions& options,
                     const FitOptions& fit, const ValidationOptions& validation,
                     ProfileScratch* scratch, DetectedEllipse* out) {
  if (gray.type() != CV_8UC1) return false;
  const double around = medianGreyAt(gray, marker, 2.5);
  if (around < 0) return false;
  auto searchAt = [&](double scale, DetectedEllipse* hatch) {
    Ellipse predicted = marker;
    predicted.a *= scale;
    predicted.b *= scale;
    const double reach = std::min(64.0, options.reachShare * predicted.a + 2);
    return searchAlongNormals(gray, predicted, Polarity::DarkInside, reach, options.profile, fit,
                              validation, scratch, hatch);
  };
  double bestScale = 0;
  for (double scale = options.minScale; scale <= options.maxScale; scale *= options.scaleStep) {
    DetectedEllipse hatch;
    if (!searchAt(scale, &hatch)) continue;
    const Ellipse& h = hatch.ellipse;
    if (std::hypot(h.x - marker.x, h.y - marker.y) > options.maxCentreOffset * marker.a) continue;
    // The search may come back to the marker's own face from the smallest scales.
    if (h.a < 0.75 * options.minScale * marker.a) continue;
    const double inside = medianGreyAt(gray, h, 0.8), outside = medianGreyAt(gray, h, 1.15);
    if (outside < 0 || outside - inside < options.minStep) continue;
    if (std::abs(inside - around) > options.maxInsideDifference) continue;
    if (bestScale == 0 || hatch.support > out->support) {
      *out = hatch;
      bestScale = scale;
    }
  }
  if (bestScale == 0) return false;
  // Again at the best scale, so that scratch->arcs are the answer's points (the same search).
  DetectedEllipse again;
  searchAt(bestScale, &again);
  return true;
}

bool darkAroundRing(const cv::Mat& gray, const Ellipse& e) {
  const double inside = meanGreyAt(gray, e, 0.5), face = meanGreyAt(gray, e, 1.2);
  const double around = meanGreyAt(gray, e, 2.5);
  return around >= 0 && around < 0.5 * (inside + face);
}

bool holdsMarker(const cv::Mat& gray, const Ellipse& hatch, const DetectedEllipse& marker,
                 const HatchLookOptions& options) {
  const Ellipse& m = marker.ellipse;
  if (marker.polarity != Polarity::DarkInside || marker.partnerScale <= 1) return false;
  if (hatch.a < options.minScale * m.a || hatch.a > options.maxScale * m.a) return false;
  if (std::hypot(hatch.x - m.x, hatch.y - m.y) > options.maxCentreOffset * m.a) return false;
  const double around = medianGreyAt(gray, m, 2.5), inside = medianGreyAt(gray, hatch, 0.8);
  return around >= 0 && inside >= 0 && std::abs(inside - around) <= options.maxInsideDifference;
}

}  // namespace dockring
