// The detector's options as a JSON file: {"edges": {"canny_low": 40, ...}, "arcs": {...}, ...}.
#pragma once

#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "detector/detector.h"

namespace dockring {

// Every option with its current value, grouped by stage, as the config file writes them.
nlohmann::json optionsToJson(const DetectorOptions& options);

// Applies the keys of `config` onto `options`. Returns an empty string on success, else one
// line naming the offending key: unknown section or key, wrong type, or a value Check() rejects.
std::string applyConfig(const nlohmann::json& config, DetectorOptions* options);

// Reads the JSON file at `path` and applies it; the error names the file.
std::string loadConfigFile(const std::string& path, DetectorOptions* options);

// A command's --config: nothing to do for an empty `path`, else loadConfigFile; false after
// writing "dockring COMMAND: <problem>" to `err`.
bool loadCommandConfig(const std::string& command, const std::string& path,
                       DetectorOptions* options, std::ostream& err);

}  // namespace dockring
