// Reading the JSON-lines files the commands write, in tests.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace dockring::test {

// Every line of `path` parsed; a line that is not whole JSON throws.
inline std::vector<nlohmann::json> readJsonLines(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<nlohmann::json> lines;
  std::string line;
  while (std::getline(in, line)) lines.push_back(nlohmann::json::parse(line));
  return lines;
}

}  // namespace dockring::test
