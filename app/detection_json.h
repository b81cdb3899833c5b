// The JSON line of one detection, as `dockring detect` prints it.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "detector/detector.h"

namespace dockring {

// {"x","y","a","b","angle" (degrees, [0, 180))}: an ellipse alone, as a peer detector gives it.
nlohmann::ordered_json ellipseGeometryToJson(const Ellipse& e);

// The geometry above, then {"score","arc_score","support","polarity",...}.
nlohmann::ordered_json ellipseToJson(const DetectedEllipse& e);

// {"image","width","height","ellipses":[...],"ms":{...}}.
nlohmann::ordered_json detectionToJson(const std::string& image, int width, int height,
                                       const Detection& detection);

}  // namespace dockring
