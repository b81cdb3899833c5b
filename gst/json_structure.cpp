#include "gst/json_structure.h"

namespace dockring {

namespace {

// Fills `value` (unset) from `json`; false for null, which has no GValue here.
bool toValue(const std::string& key, const nlohmann::ordered_json& json, GValue* value) {
  if (json.is_null()) return false;
  if (json.is_boolean()) {
    g_value_init(value, G_TYPE_BOOLEAN);
    g_value_set_boolean(value, json.get<bool>());
  } else if (json.is_number_integer()) {
    g_value_init(value, G_TYPE_INT64);
    g_value_set_int64(value, json.get<int64_t>());
  } else if (json.is_number()) {
    g_value_init(value, G_TYPE_DOUBLE);
    g_value_set_double(value, json.get<double>());
  } else if (json.is_string()) {
    g_value_init(value, G_TYPE_STRING);
    g_value_set_string(value, json.get<std::string>().c_str());
  } else if (json.is_object()) {
    g_value_init(value, GST_TYPE_STRUCTURE);
    GstStructure* nested = jsonToStructure(key.c_str(), json);
    gst_value_set_structure(value, nested);
    gst_structure_free(nested);
  } else {
    g_value_init(value, GST_TYPE_ARRAY);
    // The structures of an array are named in the singular: "ellipses" holds "ellipse"s.
    const std::string itemName =
        key.size() > 1 && key.back() == 's' ? key.substr(0, key.size() - 1) : key;
    for (const auto& item : json) {
      GValue element = G_VALUE_INIT;
      if (!toValue(itemName, item, &element)) continue;
      gst_value_array_append_and_take_value(value, &element);
    }
  }
  return true;
}

}  // namespace

GstStructure* jsonToStructure(const char* name, const nlohmann::ordered_json& json) {
  GstStructure* s = gst_structure_new_empty(name);
  for (auto it = json.begin(); it != json.end(); ++it) {
    GValue value = G_VALUE_INIT;
    if (toValue(it.key(), it.value(), &value))
      gst_structure_take_value(s, it.key().c_str(), &value);
  }
  return s;
}

}  // namespace dockring
