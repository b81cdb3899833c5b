#include "eval/pose_metrics.h"

#include "eval/sequence_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <Eigen/Geometry>

namespace dockring {

namespace {

double degreesBetween(const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
  return std::atan2(u.cross(v).norm(), u.dot(v)) * 180.0 / M_PI;
}

double tiltOf(const PoseValue& p) {
  return degreesBetween(p.normal, -p.position);
}

PoseBin binOf(const std::vector<PoseSample>& samples, double lo, double hi,
              const PoseReport& report) {
  PoseBin bin;
  bin.lo = lo;
  bin.hi = hi;
  std::vector<double> rangeErr, normalErr;
  for (const PoseSample& s : samples) {
    const double range = s.truth.position.norm();
    if (range < lo || range >= hi || s.imageSemiMajor < report.minSemiMajor) continue;
    ++bin.frames;
    rangeErr.push_back(100 * std::abs(s.preferred.position.norm() - range) / range);
    const double ePreferred = degreesBetween(s.preferred.normal, s.truth.normal);
    const double eAlternative = degreesBetween(s.alternative.normal, s.truth.normal);
    const double tilt = tiltOf(s.truth);
    if (tilt >= report.minTiltNormal) {
      ++bin.normalFrames;
      normalErr.push_back(std::min(ePreferred, eAlternative));
    }
    if (tilt >= report.minTiltChoice) {
      ++bin.choiceFrames;
      bin.preferredRight += ePreferred <= eAlternative;
      if (!s.ambiguous) {
        ++bin.resolvedFrames;
        bin.resolvedRight += ePreferred <= eAlternative;
      }
    }
  }
  bin.rangeErrMedian = quantile(rangeErr, 0.5);
  bin.rangeErrP95 = quantile(rangeErr, 0.95);
  bin.normalErrMedian = quantile(normalErr, 0.5);
  bin.normalErrP95 = quantile(normalErr, 0.95);
  return bin;
}

std::string binName(const PoseBin& b) {
  std::ostringstream s;
  if (b.lo == 0 && std::isinf(b.hi)) return "all";
  s << b.lo << "-";
  if (std::isinf(b.hi)) {
    s << "inf";
  } else {
    s << b.hi;
  }
  return s.str() + " m";
}

}  // namespace

PoseReport summarizePoses(const std::vector<PoseSample>& samples) {
  PoseReport report;
  const double inf = std::numeric_limits<double>::infinity();
  const double edges[] = {0, 4, 8, 16, 32, inf};
  for (int i = 0; i + 1 < 6; ++i) {
    report.bins.push_back(binOf(samples, edges[i], edges[i + 1], report));
  }
  report.bins.push_back(binOf(samples, 0, inf, report));
  return report;
}

std::string formatPoseReport(const PoseReport& r) {
  std::ostringstream s;
  s.precision(3);
  s << "pose (rings >= " << 2 * r.minSemiMajor
    << " px across; normal error where tilt >= " << r.minTiltNormal
    << " deg, the right solution's; preferred right where tilt >= " << r.minTiltChoice << " deg)\n"
    << "| range | frames | range err % median | p95 | normal err deg median | p95 | preferred "
       "right | of them resolved: right |\n|---|---|---|---|---|---|---|---|\n";
  for (const PoseBin& b : r.bins) {
    s << "| " << binName(b) << " | " << b.frames << " | " << b.rangeErrMedian << " | "
      << b.rangeErrP95 << " | " << b.normalErrMedian << " | " << b.normalErrP95 << " | "
      << b.preferredRight << " / " << b.choiceFrames << " | " << b.resolvedRight << " / "
      << b.resolvedFrames << " |\n";
  }
  return s.str();
}

nlohmann::ordered_json poseReportToJson(const PoseReport& r) {
  nlohmann::ordered_json bins = nlohmann::ordered_json::array();
  for (const PoseBin& b : r.bins) {
    bins.push_back({{"range", binName(b)},
                    {"frames", b.frames},
                    {"range_err_pct_median", b.rangeErrMedian},
                    {"range_err_pct_p95", b.rangeErrP95},
                    {"normal_frames", b.normalFrames},
                    {"normal_err_deg_median", b.normalErrMedian},
                    {"normal_err_deg_p95", b.normalErrP95},
                    {"choice_frames", b.choiceFrames},
                    {"preferred_right", b.preferredRight},
                    {"resolved_frames", b.resolvedFrames},
                    {"resolved_right", b.resolvedRight}});
  }
  return bins;
}

bool parsePoseValue(const nlohmann::json& pose, PoseValue* out) {
  if (!pose.is_object() || !pose.contains("position") || !pose.contains("normal")) return false;
  const auto& p = pose.at("position");
  const auto& n = pose.at("normal");
  if (!p.is_array() || p.size() != 3 || !n.is_array() || n.size() != 3) return false;
  for (int i = 0; i < 3; ++i) {
    if (!p[i].is_number() || !n[i].is_number()) return false;
    out->position[i] = p[i].get<double>();
    out->normal[i] = n[i].get<double>();
  }
  return out->position.allFinite() && out->normal.allFinite() && out->normal.norm() > 0;
}

}  // namespace dockring
