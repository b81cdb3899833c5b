// Reader of the detections JSON lines that `dockring detect` and `dockring run` write.
#pragma once

#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include "detector/ellipse_geometry.h"
#include "eval/pose_metrics.h"

namespace dockring {

// Detections by image file name (the last path component), each list best first.
struct DetectionsFile {
  std::map<std::string, std::vector<Ellipse>> byImage;
  std::vector<double> totalMs;  // ms.total of each line that has one
  // The first ellipse's pose where the line has one.
  struct Pose {
    PoseValue preferred, alternative;
    bool ambiguous = true;
  };
  std::map<std::string, Pose> poseByImage;
};

// Parses detection lines from `in`; `name` is the file named in errors ("NAME:LINE: reason").
// Ellipses need finite centres and positive finite axes. False with `error` set on a bad line.
bool parseDetectionsJsonl(std::istream& in, const std::string& name, DetectionsFile* file,
                          std::string* error);

// Opens and parses the file at `path`.
bool readDetectionsJsonl(const std::string& path, DetectionsFile* file, std::string* error);

}  // namespace dockring
