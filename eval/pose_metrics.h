// Pose accuracy over a sequence: range error (share of the range) and normal error (degrees),
// median and 95th percentile per range bin, and how often the preferred of the two solutions
// was the true one.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace dockring {

// A ring pose as truth files and detections lines give it: camera frame, metres.
struct PoseValue {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

// One frame whose ring was found (IoU >= 0.8) with a pose.
struct PoseSample {
  PoseValue truth;
  PoseValue preferred, alternative;
  bool ambiguous = true;      // the detection said nothing chose between the two
  double imageSemiMajor = 0;  // pixels, of the true ellipse
};

// Range bins, metres: [lo, hi).
struct PoseBin {
  double lo = 0, hi = 0;
  int frames = 0;
  double rangeErrMedian = 0, rangeErrP95 = 0;    // % of the range
  int normalFrames = 0;                          // of them with tilt >= minTiltNormal
  double normalErrMedian = 0, normalErrP95 = 0;  // degrees, the right solution's
  int choiceFrames = 0;                          // of them with tilt >= minTiltChoice
  int preferredRight = 0;                        // ... whose preferred solution was the true one
  int resolvedFrames = 0, resolvedRight = 0;     // ... of those marked not ambiguous
};

struct PoseReport {
  std::vector<PoseBin> bins;  // the range bins, then "all" (lo 0, hi infinity) last
  double minSemiMajor = 20;   // frames with smaller rings are left out (40 px across)
  double minTiltNormal = 15, minTiltChoice = 10;
};

// The report of `samples`, in range bins 0-4-8-16-32-inf m.
PoseReport summarizePoses(const std::vector<PoseSample>& samples);
std::string formatPoseReport(const PoseReport& report);
nlohmann::ordered_json poseReportToJson(const PoseReport& report);

// The "pose" object of a truth or detections line ({"position":[...],"normal":[...]}, the
// detections' "alternative" too); false when it has none.
bool parsePoseValue(const nlohmann::json& pose, PoseValue* out);

}  // namespace dockring
