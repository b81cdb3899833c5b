#include "eval/detections_file.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <istream>

#include <nlohmann/json.hpp>

#include "eval/json_lines.h"

namespace dockring {

bool parseDetectionsJsonl(std::istream& in, const std::string& name, DetectionsFile* file,
                          std::string* error) {
  return forEachJsonLine(
      in, name,
      [file](const nlohmann::json& j) -> std::string {
        const std::string image = j.at("image").get<std::string>();
        auto& list = file->byImage[std::filesystem::path(image).filename().string()];
        if (j.contains("ms") && j.at("ms").contains("total")) {
          file->totalMs.push_back(j.at("ms").at("total").get<double>());
        }
        if (!j.contains("ellipses")) return "";
        for (const auto& e : j.at("ellipses")) {
          const Ellipse el{e.at("x").get<double>(), e.at("y").get<double>(),
                           e.at("a").get<double>(), e.at("b").get<double>(),
                           e.at("angle").get<double>() * M_PI / 180.0};
          if (!isProperEllipse(el))
            return "an ellipse needs a finite centre and positive finite axes";
          if (list.empty() && e.contains("pose")) {
            const auto& pose = e.at("pose");
            PoseValue preferred, alternative;
            if (parsePoseValue(pose, &preferred) && pose.contains("alternative") &&
                parsePoseValue(pose.at("alternative"), &alternative)) {
              const bool ambiguous = !pose.contains("ambiguous") || pose.at("ambiguous") != false;
              file->poseByImage[std::filesystem::path(image).filename().string()] = {
                  preferred, alternative, ambiguous};
            }
          }
          list.push_back(el);
        }
        return "";
      },
      error);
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
