#include "app/pose_json.h"

#include <cmath>

namespace dockring {

namespace {

// Tenths of a millimetre and thousandths of a degree: below what a fit resolves.
double metres(double v) {
  return std::round(v * 1e4) / 1e4;
}
double fine(double v) {
  return std::round(v * 1e6) / 1e6;
}
double degrees(double v) {
  return std::round(v * 1e3) / 1e3;
}

nlohmann::ordered_json vec(const Eigen::Vector3d& v, double (*round)(double)) {
  return {round(v.x()), round(v.y()), round(v.z())};
}

}  // namespace

nlohmann::ordered_json poseToJson(const RingPose& pose, std::optional<double> closingSpeed) {
  const PoseSolution& best = pose.solutions[0];
  const PoseSolution& other = pose.solutions[1];
  const Ellipse u = canonicalEllipse(pose.undistorted);
  nlohmann::ordered_json j = {
      {"position", vec(best.pose.position, metres)},
      {"range", metres(best.pose.position.norm())},
      {"normal", vec(best.pose.normal, fine)},
      {"tilt_deg", degrees(tiltDegrees(best.pose))},
      {"ambiguous", pose.ambiguous},
      {"resolved_by", poseChoiceName(pose.choice)},
      {"alternative",
       {{"position", vec(other.pose.position, metres)},
        {"normal", vec(other.pose.normal, fine)},
        {"tilt_deg", degrees(tiltDegrees(other.pose))}}},
      {"sigma",
       {{"range", fine(best.sigma.range)},
        {"position", vec(best.sigma.position, fine)},
        {"normal_deg", degrees(best.sigma.normalDeg)}}},
      {"centre_px", {degrees(best.centrePixel.x()), degrees(best.centrePixel.y())}},
      {"ellipse_undistorted",
       {{"x", degrees(u.x)},
        {"y", degrees(u.y)},
        {"a", degrees(u.a)},
        {"b", degrees(u.b)},
        {"angle", degrees(u.angleRad * 180.0 / M_PI)}}},
      {"points", pose.points}};
  if (closingSpeed) j["closing_speed"] = metres(*closingSpeed);
  return j;
}

void addPosesToJson(const std::vector<std::optional<RingPose>>& poses,
                    std::optional<double> closingSpeed, nlohmann::ordered_json* line) {
  auto& ellipses = (*line)["ellipses"];
  for (size_t i = 0; i < poses.size() && i < ellipses.size(); ++i) {
    ellipses[i]["pose"] = poses[i] ? poseToJson(*poses[i], i == 0 ? closingSpeed : std::nullopt)
                                   : nlohmann::ordered_json(nullptr);
  }
}

}  // namespace dockring
