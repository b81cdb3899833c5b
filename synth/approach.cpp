#include "synth/approach.h"

#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "pose/circle_pose.h"

namespace dockring {

namespace {
constexpr double kDeg = M_PI / 180.0;

// A smooth random curve in [-1, 1] over t in [0, 1]: a few low-frequency sines.
struct Wander {
  double amp[3], freq[3], phase[3];
  explicit Wander(std::mt19937& rng) {
    std::uniform_real_distribution<double> u(0, 1);
    for (int k = 0; k < 3; ++k) {
      amp[k] = u(rng) / (k + 1);
      freq[k] = 0.5 + 1.5 * u(rng) * (k + 1);
      phase[k] = 2 * M_PI * u(rng);
    }
  }
  double operator()(double t) const {
    double v = 0, norm = 0;
    for (int k = 0; k < 3; ++k) {
      v += amp[k] * std::sin(2 * M_PI * freq[k] * t + phase[k]);
      norm += amp[k];
    }
    return norm > 0 ? v / norm : 0.0;
  }
};
// Displaces pose `p` sideways at its depth so that its centre's image moves by `pixels`, in
// the first of four directions from `angle` that keeps the centre 10 % inside the frame.
void jolt(double pixels, double angle, int width, int height, ApproachPose* p) {
  const double z = p->centre.z();
  for (int turn = 0; turn < 4; ++turn) {
    const double t = angle + turn * M_PI / 2;
    const Eigen::Vector3d moved =
        p->centre + Eigen::Vector3d(std::cos(t), std::sin(t), 0) * (pixels * z / p->focalPx);
    const double x = p->focalPx * moved.x() / z + (width - 1) / 2.0;
    const double y = p->focalPx * moved.y() / z + (height - 1) / 2.0;
    if (x > 0.1 * width && x < 0.9 * width && y > 0.1 * height && y < 0.9 * height) {
      p->centre = moved;
      return;
    }
  }
}

}  // namespace

std::vector<ApproachPose> planApproach(const ApproachOptions& o) {
  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> u(0, 1);
  const Wander tiltWander(rng), tiltAxisWander(rng), offsetX(rng), offsetY(rng);
  const double rollStart = 360 * u(rng), rollRate = 30 + 60 * u(rng);
  const double focal = 0.9 * std::max(o.width, o.height);
  // Distances that give the far and near apparent inner diameters 2 r f / z.
  const double zFar = 2 * o.ringRadius * focal / o.farDiameterPx;
  const double zNear = 2 * o.ringRadius * focal / (o.nearFill * o.height);
  std::vector<ApproachPose> poses(o.frames);
  for (int i = 0; i < o.frames; ++i) {
    const double t = o.frames > 1 ? double(i) / (o.frames - 1) : 0.0;
    ApproachPose& p = poses[i];
    p.focalPx = focal;
    // Log-spaced distance: the apparent size grows steadily.
    const double z = zFar * std::pow(zNear / zFar, t);
    // The ring drifts in the image but stays in view (less room when it is large).
    const double room = 0.3 * (1.0 - 0.8 * t);
    p.centre = Eigen::Vector3d(room * offsetX(t) * z * o.width / (2 * focal),
                               room * offsetY(t) * z * o.height / (2 * focal), z);
    p.tiltDeg = o.maxTiltDeg * 0.5 * (1 + tiltWander(t));
    p.rollDeg = rollStart + rollRate * t;
    const double tiltAxis = M_PI * tiltAxisWander(t);
    // Plane normal: the line of sight towards the camera, tilted about an axis in the image plane.
    const Eigen::Vector3d towardCamera = -p.centre.normalized();
    const Eigen::Vector3d tiltAbout =
        towardCamera.cross(Eigen::Vector3d(std::cos(tiltAxis), std::sin(tiltAxis), 0)).normalized();
    const Eigen::Vector3d normal = Eigen::AngleAxisd(p.tiltDeg * kDeg, tiltAbout) * towardCamera;
    Eigen::Vector3d any =
        std::abs(normal.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    Eigen::Vector3d u0 = normal.cross(any).normalized();
    u0 = Eigen::AngleAxisd(p.rollDeg * kDeg, normal) * u0;
    p.axisU = u0;
    p.axisV = normal.cross(u0);
  }
  // Jolts from their own generator: the approach itself is the same with them as without.
  std::mt19937 joltRng(o.seed * 7919u + 17u);
  for (int i = o.joltEvery - 1; o.joltEvery > 0 && i < o.frames; i += o.joltEvery) {
    ApproachPose& p = poses[i];
    jolt(o.joltShare * p.focalPx * o.ringRadius / p.centre.z(), 2 * M_PI * u(joltRng), o.width,
         o.height, &p);
  }
  // Negatives: the camera looks away from the ring, evenly spread over the sequence.
  for (int k = 0; k < std::min(o.negatives, o.frames); ++k) {
    const int i = static_cast<int>((k + 0.5) * o.frames / o.negatives);
    poses[std::min(i, o.frames - 1)].ringVisible = false;
  }
  return poses;
}

Eigen::Matrix3d cameraMatrix(const ApproachPose& p, int width, int height) {
  Eigen::Matrix3d k;
  // Pixel centres at integer coordinates: the principal point at ((w-1)/2, (h-1)/2).
  k << p.focalPx, 0, (width - 1) / 2.0, 0, p.focalPx, (height - 1) / 2.0, 0, 0, 1;
  return k;
}

Eigen::Vector3d faceNormal(const ApproachPose& p) {
  const Eigen::Vector3d n = p.axisU.cross(p.axisV).normalized();
  return n.dot(p.centre) > 0 ? -n : n;
}

Eigen::Matrix3d planeToImage(const ApproachPose& p, int width, int height) {
  const Eigen::Matrix3d k = cameraMatrix(p, width, height);
  Eigen::Matrix3d rt;
  rt.col(0) = p.axisU;
  rt.col(1) = p.axisV;
  rt.col(2) = p.centre;
  return k * rt;
}

std::optional<Ellipse> imageOfCircle(const ApproachPose& pose, double radius, int width,
                                     int height) {
  return imageOfPlaneCircle(planeToImage(pose, width, height), radius);
}

}  // namespace dockring
