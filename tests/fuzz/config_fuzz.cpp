// libFuzzer target: the detector's JSON config. Whatever the bytes, applyConfig either refuses
// with a reason or yields options that Check() accepts and a detector can be built from.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include <nlohmann/json.hpp>

#include "app/config_file.h"
#include "detector/detector.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  nlohmann::json config;
  try {
    config = nlohmann::json::parse(data, data + size);
  } catch (const nlohmann::json::exception&) {
    return 0;
  }
  dockring::DetectorOptions options;
  const std::string problem = dockring::applyConfig(config, &options);
  if (problem.empty()) {
    if (!options.Check().empty()) std::abort();   // accepted options must be valid
    dockring::EllipseDetector detector(options);  // throws (and fails) if they are not
    // The round trip: the options written out read back to the same JSON.
    dockring::DetectorOptions again;
    if (!dockring::applyConfig(dockring::optionsToJson(options), &again).empty()) std::abort();
    if (dockring::optionsToJson(again) != dockring::optionsToJson(options)) std::abort();
  } else if (problem.find('\n') != std::string::npos) {
    std::abort();  // errors are one line
  }
  return 0;
}
