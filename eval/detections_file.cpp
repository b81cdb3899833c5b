#include "eval/detections_file.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <istream>

#include <nlohmann/json.hpp>

namespace dockring {

bool parseDetectionsJsonl(std::istream& in, const std::string& name, DetectionsFile* file,
                          std::string* error) {
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = name + ":" + std::to_string(lineNo) + ": ";
    try {
      const auto j = nlohmann::json::parse(line);
      const std::string image = j.at("image").get<std::string>();
      auto& list = file->byImage[std::filesystem::path(image).filename().string()];
      if (j.contains("ms") && j.at("ms").contains("total")) {
        file->totalMs.push_back(j.at("ms").at("total").get<double>());
      }
      if (!j.contains("ellipses")) continue;
      for (const auto& e : j.at("ellipses")) {
        const Ellipse el{e.at("x").get<double>(), e.at("y").get<double>(), e.at("a").get<double>(),
                         e.at("b").get<double>(), e.at("angle").get<double>() * M_PI / 180.0};
        if (!isProperEllipse(el)) {
          *error = where + "an ellipse needs a finite centre and positive finite axes";
          return false;
        }
        list.push_back(el);
      }
    } catch (const nlohmann::json::exception& ex) {
      *error = where + ex.what();
      return false;
    }
  }
  return true;
}

bool readDetectionsJsonl(const std::string& path, DetectionsFile* file, std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = path + ": cannot open the detections file";
    return false;
  }
  return parseDetectionsJsonl(in, path, file, error);
}

}  // namespace dockring
