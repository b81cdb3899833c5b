#include "detector/thin_band.h"

#include <algorithm>

namespace dockring {

std::string ThinBandOptions::Check() const {
  if (maxRims < 0) return "thin_band.max_rims must be >= 0";
  if (!(minRimSupport >= 0 && minRimSupport <= 1))
    return "thin_band.min_rim_support must be in [0, 1]";
  if (!(rimInnerScale > 0 && rimInnerScale < 1))
    return "thin_band.rim_inner_scale must be in (0, 1)";
  if (!(minSupport > 0 && minSupport <= 1)) return "thin_band.min_support must be in (0, 1]";
  return "";
}

namespace {

Ellipse scaledAboutCentre(Ellipse e, double scale) {
  e.a *= scale;
  e.b *= scale;
  return e;
}

}  // namespace

bool findThinBand(const cv::Mat& image, const Ellipse& rim, const ThinBandOptions& options,
                  const ConcentricOptions& concentric, const FitOptions& fit,
                  const ValidationOptions& validation, ThinBandScratch* scratch,
                  DetectedEllipse* out) {
  ProfileSearchOptions profile;
  profile.minSupport = options.minSupport;
  // Searched from the middle of [rimInnerScale, 1] of the rim, far enough to reach both ends;
  // the rim's own edge falls outward and is never taken for the band's, which rises.
  const double outerMiddle = 0.5 * (options.rimInnerScale + 1);
  const double outerRange = std::max(2.0, (1 - outerMiddle) * rim.a + 1);
  DetectedEllipse outer;
  if (!searchAlongNormals(image, scaledAboutCentre(rim, outerMiddle), Polarity::DarkInside,
                          outerRange, profile, fit, validation, &scratch->outer, &outer) ||
      outer.ellipse.a >= rim.a) {
    return false;
  }
  const double innerMiddle = 0.5 * (concentric.innerMin + concentric.innerMax);
  const double innerRange =
      std::max(2.0, 0.5 * (concentric.innerMax - concentric.innerMin) * outer.ellipse.a);
  DetectedEllipse inner;
  if (!searchAlongNormals(image, scaledAboutCentre(outer.ellipse, innerMiddle),
                          Polarity::BrightInside, innerRange, profile, fit, validation,
                          &scratch->inner, &inner) ||
      inner.ellipse.a >= outer.ellipse.a) {
    return false;
  }
  *out = outer;
  out->partnerScale = inner.ellipse.a / outer.ellipse.a;
  return true;
}

}  // namespace dockring
