#include "detector/concentric.h"

namespace dockring {

std::string ConcentricOptions::Check() const {
  if (!(outerMin > 1 && outerMin <= outerMax)) {
    return "concentric.outer_min must be > 1 and <= concentric.outer_max";
  }
  if (!(innerMin > 0 && innerMin <= innerMax && innerMax < 1)) {
    return "concentric.inner_min and inner_max must lie in (0, 1), in order";
  }
  if (!(step > 0.005)) return "concentric.step must be > 0.005";
  if (!(minSupport > 0 && minSupport <= 1)) return "concentric.min_support must be in (0, 1]";
  return "";
}

double concentricPartner(const EdgeMap& edges, const Ellipse& e, Polarity polarity,
                         const ValidationOptions& validation, const ConcentricOptions& o) {
  const Polarity opposite =
      polarity == Polarity::DarkInside ? Polarity::BrightInside : Polarity::DarkInside;
  double bestScale = 0, bestSupport = o.minSupport;
  auto tryScale = [&](double scale) {
    Ellipse s = e;
    s.a *= scale;
    s.b *= scale;
    const PerimeterSupport p = perimeterSupport(edges, s, opposite, validation, bestSupport);
    if (p.insideShare > 0.3 && p.support >= bestSupport) {
      bestSupport = p.support;
      bestScale = scale;
    }
  };
  for (double scale = o.outerMin; scale <= o.outerMax + 1e-9; scale += o.step) tryScale(scale);
  for (double scale = o.innerMin; scale <= o.innerMax + 1e-9; scale += o.step) tryScale(scale);
  return bestScale;
}

}  // namespace dockring
