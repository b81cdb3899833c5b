#include "detector/ellipse_fit.h"

#include <cmath>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

namespace dockring {

std::string FitOptions::Check() const {
  if (!(minSemiAxis > 0)) return "fit.min_semi_axis must be > 0";
  if (!(minAxisRatio > 0 && minAxisRatio <= 1)) return "fit.min_axis_ratio must be in (0, 1]";
  if (!(minAxisRatioRing >= 0 && minAxisRatioRing <= 1)) {
    return "fit.min_axis_ratio_ring must be in [0, 1]";
  }
  if (!(maxSemiAxisPerDiagonal > 0)) return "fit.max_semi_axis_per_diagonal must be > 0";
  return "";
}

namespace {

// Accumulates the scatter matrices of the Halir-Flusser split design matrix.
struct Scatter {
  Eigen::Matrix3d s1 = Eigen::Matrix3d::Zero();  // quadratic x quadratic
  Eigen::Matrix3d s2 = Eigen::Matrix3d::Zero();  // quadratic x linear
  Eigen::Matrix3d s3 = Eigen::Matrix3d::Zero();  // linear x linear

  void add(double x, double y) {
    const Eigen::Vector3d q(x * x, x * y, y * y), l(x, y, 1.0);
    s1.noalias() += q * q.transpose();
    s2.noalias() += q * l.transpose();
    s3.noalias() += l * l.transpose();
  }
};

// Solves for the conic in normalised coordinates; false when degenerate.
bool solveDirect(const Scatter& s, Conic* conic) {
  Eigen::FullPivLU<Eigen::Matrix3d> lu(s.s3);
  if (!lu.isInvertible()) return false;
  const Eigen::Matrix3d t = -lu.solve(s.s2.transpose());
  const Eigen::Matrix3d m = s.s1 + s.s2 * t;
  // Premultiply by the inverse of the constraint matrix [[0,0,2],[0,-1,0],[2,0,0]].
  Eigen::Matrix3d reduced;
  reduced.row(0) = m.row(2) / 2.0;
  reduced.row(1) = -m.row(1);
  reduced.row(2) = m.row(0) / 2.0;
  Eigen::EigenSolver<Eigen::Matrix3d> eig(reduced);
  if (eig.info() != Eigen::Success) return false;
  const Eigen::Matrix3cd vectors = eig.eigenvectors();
  int best = -1;
  double bestConstraint = 0.0;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d v = vectors.col(i).real();
    const double c = 4.0 * v[0] * v[2] - v[1] * v[1];
    if (c > bestConstraint) {
      bestConstraint = c;
      best = i;
    }
  }
  if (best < 0) return false;
  const Eigen::Vector3d a1 = vectors.col(best).real();
  const Eigen::Vector3d a2 = t * a1;
  *conic << a1, a2;
  return true;
}

template <typename ForEach>
bool fitNormalised(ForEach forEach, Ellipse* out) {
  // Mean and spread, for normalisation.
  double sx = 0, sy = 0;
  int n = 0;
  forEach([&](double x, double y) {
    sx += x;
    sy += y;
    ++n;
  });
  if (n < 6) return false;
  const double mx = sx / n, my = sy / n;
  double spread = 0;
  forEach([&](double x, double y) { spread += std::abs(x - mx) + std::abs(y - my); });
  spread /= 2.0 * n;
  if (!(spread > 0)) return false;
  Scatter s;
  forEach([&](double x, double y) { s.add((x - mx) / spread, (y - my) / spread); });
  Conic conic;
  Ellipse e;
  if (!solveDirect(s, &conic) || !conicToEllipse(conic, &e)) return false;
  e.x = e.x * spread + mx;
  e.y = e.y * spread + my;
  e.a *= spread;
  e.b *= spread;
  *out = e;
  return true;
}

}  // namespace

bool fitEllipseDirect(const std::vector<Eigen::Vector2d>& points, Ellipse* out) {
  return fitNormalised(
      [&](auto&& f) {
        for (const auto& p : points) f(p.x(), p.y());
      },
      out);
}

bool fitEllipseDirect(const std::vector<cv::Point>& points,
                      const std::vector<std::pair<int, int>>& ranges, Ellipse* out) {
  return fitNormalised(
      [&](auto&& f) {
        for (const auto& [b, e] : ranges) {
          for (int i = b; i < e; ++i) f(points[i].x, points[i].y);
        }
      },
      out);
}

}  // namespace dockring
