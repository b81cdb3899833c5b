#include "pose/ring_pose.h"

#include <cmath>
#include <utility>

#include <Eigen/Cholesky>

#include "detector/ellipse_fit.h"
#include "detector/profile_search.h"

namespace dockring {

std::string RingPoseOptions::Check() const {
  if (!(ringRadius > 0) || !std::isfinite(ringRadius)) return "ring radius must be > 0 metres";
  if (!(searchRange > 0 && searchRange <= 64)) return "pose search range must be in (0, 64]";
  if (minPoints < 6) return "pose min points must be >= 6";
  if (!(continuityMarginDeg >= 0)) return "pose continuity margin must be >= 0";
  return "";
}

namespace {

constexpr int kParams = 5;
using Params = Eigen::Matrix<double, kParams, 1>;

Params toParams(const Ellipse& e) {
  return Params(e.x, e.y, e.a, e.b, e.angleRad);
}
Ellipse fromParams(const Params& p) {
  return {p[0], p[1], p[2], p[3], p[4]};
}

// Steps of the numerical derivatives: a hundredth of a pixel, a ten-thousandth of a radian.
Params steps() {
  return Params(1e-2, 1e-2, 1e-2, 1e-2, 1e-4);
}

// Covariance of the ellipse's parameters: sigma^2 (J^T J)^-1 of the points' ray distances.
Eigen::Matrix<double, kParams, kParams> ellipseCovariance(const Ellipse& e,
                                                          const std::vector<Eigen::Vector2d>& pts) {
  const int n = static_cast<int>(pts.size());
  Eigen::MatrixXd j(n, kParams);
  const Params p0 = toParams(e), h = steps();
  // One-sided differences: a sigma needs two digits, and they halve the cost.
  std::vector<double> base(n);
  double sumSq = 0;
  const EllipseFrame f0(e);
  for (int i = 0; i < n; ++i) {
    base[i] = f0.rayDistance(pts[i].x(), pts[i].y());
    sumSq += base[i] * base[i];
  }
  for (int k = 0; k < kParams; ++k) {
    Params plus = p0;
    plus[k] += h[k];
    const EllipseFrame fp(fromParams(plus));
    for (int i = 0; i < n; ++i) j(i, k) = (fp.rayDistance(pts[i].x(), pts[i].y()) - base[i]) / h[k];
  }
  const double variance = sumSq / std::max(1, n - kParams);
  const Eigen::Matrix<double, kParams, kParams> info = j.transpose() * j;
  return variance * info.ldlt().solve(Eigen::Matrix<double, kParams, kParams>::Identity());
}

// The solution of circlePoses(e) nearest `reference` (the same branch under a small change).
std::optional<CirclePose> sameBranch(const Ellipse& e, const Eigen::Matrix3d& k, double radius,
                                     const CirclePose& reference) {
  const auto poses = circlePoses(e, k, radius);
  if (!poses) return std::nullopt;
  const double d0 = angleDegrees((*poses)[0].normal, reference.normal);
  const double d1 = angleDegrees((*poses)[1].normal, reference.normal);
  return d0 <= d1 ? (*poses)[0] : (*poses)[1];
}

// First-order propagation of the ellipse's covariance through the pose of one branch.
PoseSigma propagate(const Ellipse& e, const Eigen::Matrix<double, kParams, kParams>& cov,
                    const Eigen::Matrix3d& k, double radius, const CirclePose& pose) {
  Eigen::Matrix<double, 3, kParams> dPos, dNormal;
  Eigen::Matrix<double, 1, kParams> dRange;
  const Params p0 = toParams(e), h = steps();
  for (int i = 0; i < kParams; ++i) {  // one-sided, as in ellipseCovariance
    Params plus = p0;
    plus[i] += h[i];
    const auto a = sameBranch(fromParams(plus), k, radius, pose);
    if (!a) return {NAN, Eigen::Vector3d::Constant(NAN), NAN};
    dPos.col(i) = (a->position - pose.position) / h[i];
    dNormal.col(i) = (a->normal - pose.normal) / h[i];
    dRange(i) = (a->position.norm() - pose.position.norm()) / h[i];
  }
  PoseSigma s;
  s.range = std::sqrt((dRange * cov * dRange.transpose())(0, 0));
  s.position = (dPos * cov * dPos.transpose()).diagonal().cwiseSqrt();
  s.normalDeg = std::sqrt((dNormal * cov * dNormal.transpose()).trace()) * 180.0 / M_PI;
  return s;
}

std::vector<Eigen::Vector2d> ellipseSamples(const Ellipse& e, int n) {
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < n; ++i) pts.push_back(ellipsePoint(e, 2 * M_PI * i / n));
  return pts;
}

}  // namespace

const char* poseChoiceName(PoseChoice choice) {
  switch (choice) {
    case PoseChoice::Partner:
      return "partner";
    case PoseChoice::Continuity:
      return "continuity";
    case PoseChoice::None:
      break;
  }
  return "none";
}

std::optional<RingPose> ringPoseFromPoints(const std::vector<Eigen::Vector2d>& points,
                                           const CameraModel& camera,
                                           const RingPoseOptions& options) {
  const std::vector<Eigen::Vector2d> ideal = undistortPixels(camera, points);
  RingPose pose;
  if (!fitEllipseDirect(ideal, &pose.undistorted)) return std::nullopt;
  pose.undistorted = canonicalEllipse(pose.undistorted);
  const auto solutions = circlePoses(pose.undistorted, camera.K, options.ringRadius);
  if (!solutions) return std::nullopt;
  pose.points = static_cast<int>(points.size());
  const auto cov = ellipseCovariance(pose.undistorted, ideal);
  for (int i = 0; i < 2; ++i) {
    PoseSolution& s = pose.solutions[i];
    s.pose = (*solutions)[i];
    s.sigma = propagate(pose.undistorted, cov, camera.K, options.ringRadius, s.pose);
    const Eigen::Vector3d tip = s.pose.position + options.ringRadius * s.pose.normal;
    const auto drawn = distortPixels(
        camera, {projectPinhole(camera.K, s.pose.position), projectPinhole(camera.K, tip)});
    s.centrePixel = drawn[0];
    s.normalTipPixel = drawn[1];
  }
  return pose;
}

std::optional<RingPose> estimateRingPose(const cv::Mat& frame, const DetectedEllipse& ring,
                                         const CameraModel& camera,
                                         const RingPoseOptions& options) {
  ProfileScratch scratch;
  ProfileSearchOptions profile;
  profile.sampleSpacing = 4.0;  // 4 px: 150 points on a ring 200 px across
  // One pass about the detector's ellipse: it is already refined to sub-pixel, so the tracker's
  // second, narrower pass about a first refit would find the same edges at twice the cost.
  const ValidationOptions validation;
  std::vector<Eigen::Vector2d> points;
  if (edgePointsAlongNormals(frame, ring.ellipse, ring.polarity, options.searchRange, profile,
                             validation.inlierDistance, &scratch) > 0) {
    points = std::move(scratch.kept);
  }
  if (static_cast<int>(points.size()) < options.minPoints) {
    points = ellipseSamples(ring.ellipse, 90);
  }
  return ringPoseFromPoints(points, camera, options);
}

void preferContinuous(const CirclePose& previous, bool previousAmbiguous,
                      const RingPoseOptions& options, RingPose* pose) {
  const double d0 = angleDegrees(pose->solutions[0].pose.normal, previous.normal);
  const double d1 = angleDegrees(pose->solutions[1].pose.normal, previous.normal);
  if (d1 < d0) std::swap(pose->solutions[0], pose->solutions[1]);
  pose->ambiguous = previousAmbiguous || std::abs(d1 - d0) < options.continuityMarginDeg;
  pose->choice = pose->ambiguous ? PoseChoice::None : PoseChoice::Continuity;
}

}  // namespace dockring
