#include "app/detection_json.h"

#include <cmath>

namespace dockring {

namespace {
// Thousandths are below the detector's precision and keep the lines short.
double rounded(double v) {
  return std::round(v * 1000.0) / 1000.0;
}
}  // namespace

nlohmann::ordered_json ellipseGeometryToJson(const Ellipse& ellipse) {
  const Ellipse e = canonicalEllipse(ellipse);
  double degrees = e.angleRad * 180.0 / M_PI;
  if (rounded(degrees) >= 180.0) degrees = 0.0;
  return {{"x", rounded(e.x)},
          {"y", rounded(e.y)},
          {"a", rounded(e.a)},
          {"b", rounded(e.b)},
          {"angle", rounded(degrees)}};
}

nlohmann::ordered_json ellipseToJson(const DetectedEllipse& d) {
  nlohmann::ordered_json j = ellipseGeometryToJson(d.ellipse);
  const nlohmann::ordered_json evidence = {
      {"score", rounded(d.quality)},
      {"arc_score", rounded(d.arcScore)},
      {"support", rounded(d.support)},
      {"polarity", d.polarity == Polarity::DarkInside ? "dark_inside" : "bright_inside"},
      {"visible_share", rounded(d.visibleShare)},
      {"partner_scale", rounded(d.partnerScale)},
      // The partner outside: the hatch's edge inside a ring face; inside: a band's outer edge.
      {"boundary", d.partnerScale > 1   ? "hatch_edge"
                   : d.partnerScale > 0 ? "band_outer"
                                        : "unpaired"},
      {"second_look", d.secondLook},
      {"around_marker", d.aroundMarker},
      {"holds_marker", d.holdsMarker}};
  for (const auto& field : evidence.items()) j[field.key()] = field.value();
  return j;
}

nlohmann::ordered_json detectionToJson(const std::string& image, int width, int height,
                                       const Detection& detection) {
  nlohmann::ordered_json ellipses = nlohmann::ordered_json::array();
  for (const auto& e : detection.ellipses) ellipses.push_back(ellipseToJson(e));
  const StageTimes& ms = detection.ms;
  return {{"image", image},
          {"width", width},
          {"height", height},
          {"ellipses", ellipses},
          {"ms",
           {{"edges", rounded(ms.edges)},
            {"arcs", rounded(ms.arcs)},
            {"grouping", rounded(ms.grouping)},
            {"fit", rounded(ms.fit)},
            {"validate", rounded(ms.validate)},
            {"refine", rounded(ms.refine)},
            {"total", rounded(ms.total)}}}};
}

}  // namespace dockring
