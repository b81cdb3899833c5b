// A JSON object as a GstStructure, so that the element's messages and metas carry the same
// fields as a detections line: numbers as gint64 or gdouble, strings, booleans, objects as
// nested GstStructures, arrays as GST_TYPE_ARRAY; null fields are left out.
#pragma once

#include <gst/gst.h>

#include <nlohmann/json.hpp>

namespace dockring {

// A new structure named `name` (caller owns it) with the fields of the object `json`.
GstStructure* jsonToStructure(const char* name, const nlohmann::ordered_json& json);

}  // namespace dockring
