#include "pose/circle_pose.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

namespace dockring {

namespace {

Eigen::Matrix3d conicMatrix(const Conic& k) {
  Eigen::Matrix3d m;
  m << k[0], 0.5 * k[1], 0.5 * k[3],  //
      0.5 * k[1], k[2], 0.5 * k[4],   //
      0.5 * k[3], 0.5 * k[4], k[5];
  return m;
}

// The circle cut from the cone diag(l1, l2, l3) (l1 >= l2 > 0 > l3) by the plane of normal
// m = (s a, 0, b), a = sqrt(l1 - l2), b = sqrt(l2 - l3), scaled to `radius`; eigen-frame
// coordinates. On that plane s a x + b z = k the cone reads l2 |x|^2 + k (s a x - b z) = 0: a
// sphere through the origin, so the section is a circle about the sphere centre's foot.
Eigen::Vector3d sectionCentre(double l1, double l2, double l3, double s, double radius) {
  const double a = std::sqrt(l1 - l2), b = std::sqrt(l2 - l3);
  const Eigen::Vector3d m(s * a, 0, b), w(s * a, 0, -b);
  const double k = 1.0;
  const Eigen::Vector3d sphere = -(k / (2 * l2)) * w;
  const double offset = (k - m.dot(sphere)) / m.squaredNorm();
  const Eigen::Vector3d centre = sphere + offset * m;
  const double rho2 = sphere.squaredNorm() - offset * offset * m.squaredNorm();
  if (!(rho2 > 0)) return Eigen::Vector3d::Constant(NAN);
  return centre * (radius / std::sqrt(rho2));
}

}  // namespace

Eigen::Matrix3d ellipseCone(const Ellipse& undistorted, const Eigen::Matrix3d& K) {
  return K.transpose() * conicMatrix(ellipseToConic(undistorted)) * K;
}

std::optional<std::array<CirclePose, 2>> circlePoses(const Ellipse& undistorted,
                                                     const Eigen::Matrix3d& K, double radius) {
  if (!isProperEllipse(undistorted) || !(radius > 0)) return std::nullopt;
  Eigen::Matrix3d q = ellipseCone(undistorted, K);
  q /= q.norm();
  // An elliptic cone has eigenvalues of two signs, two alike: make the pair positive.
  if (q.determinant() > 0) q = -q;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(q);  // closed form for 3x3: ten times faster than the iterative solver
  if (eig.info() != Eigen::Success) return std::nullopt;
  const Eigen::Vector3d mu = eig.eigenvalues();  // ascending
  const double l1 = mu[2], l2 = mu[1], l3 = mu[0];
  if (!(l3 < 0 && l2 > 0)) return std::nullopt;
  Eigen::Matrix3d r;  // eigen frame -> camera frame, columns e1, e2, e3
  r.col(0) = eig.eigenvectors().col(2);
  r.col(1) = eig.eigenvectors().col(1);
  r.col(2) = eig.eigenvectors().col(0);
  std::array<CirclePose, 2> poses;
  for (int i = 0; i < 2; ++i) {
    const double s = i == 0 ? 1.0 : -1.0;
    Eigen::Vector3d centre = r * sectionCentre(l1, l2, l3, s, radius);
    if (!centre.allFinite()) return std::nullopt;
    if (centre.z() < 0) centre = -centre;  // the plane's other side: the same section mirrored
    Eigen::Vector3d normal =
        r * Eigen::Vector3d(s * std::sqrt(l1 - l2), 0, std::sqrt(l2 - l3)).normalized();
    if (normal.dot(centre) > 0) normal = -normal;
    poses[i] = {centre, normal};
  }
  if (tiltDegrees(poses[1]) < tiltDegrees(poses[0])) std::swap(poses[0], poses[1]);
  return poses;
}

double angleDegrees(const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
  // atan2 of the cross and dot products stays accurate near 0 and 180 degrees.
  return std::atan2(u.cross(v).norm(), u.dot(v)) * 180.0 / M_PI;
}

double tiltDegrees(const CirclePose& pose) {
  return angleDegrees(pose.normal, -pose.position);
}

Eigen::Vector2d projectPinhole(const Eigen::Matrix3d& K, const Eigen::Vector3d& X) {
  const Eigen::Vector3d p = K * X;
  return p.head<2>() / p.z();
}

std::optional<Ellipse> imageOfPose(const CirclePose& pose, double radius,
                                   const Eigen::Matrix3d& K) {
  const Eigen::Vector3d n = pose.normal.normalized();
  const Eigen::Vector3d helper =
      std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d u = n.cross(helper).normalized(), v = n.cross(u);
  Eigen::Matrix3d h;  // plane (x, y, 1) -> image
  h.col(0) = K * u;
  h.col(1) = K * v;
  h.col(2) = K * pose.position;
  return imageOfPlaneCircle(h, radius);
}

std::optional<Ellipse> imageOfPlaneCircle(const Eigen::Matrix3d& planeToImage, double radius) {
  const Eigen::Matrix3d hinv = planeToImage.inverse();
  const Eigen::Matrix3d plane = Eigen::Vector3d(1, 1, -radius * radius).asDiagonal();
  const Eigen::Matrix3d m = hinv.transpose() * plane * hinv;
  Conic c;
  c << m(0, 0), 2 * m(0, 1), m(1, 1), 2 * m(0, 2), 2 * m(1, 2), m(2, 2);
  Ellipse e;
  if (!conicToEllipse(c, &e)) return std::nullopt;
  return e;
}

}  // namespace dockring
