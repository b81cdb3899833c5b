#include "detector/two_step_fit.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Dense>

namespace dockring {

namespace {

// The standard normal CDF from a table (the fits evaluate it millions of times).
class NormalCdf {
 public:
  NormalCdf() {
    for (int i = 0; i < kSize; ++i)
      table_[i] = 0.5 * std::erfc(-(i * kRes - kMax) / std::sqrt(2.0));
  }
  double operator()(double z) const {
    const double u = (z + kMax) / kRes;
    if (u <= 0) return 0;
    if (u >= kSize - 1) return 1;
    const int i = static_cast<int>(u);
    const double f = u - i;
    return table_[i] + f * (table_[i + 1] - table_[i]);
  }

 private:
  static constexpr double kMax = 6.0, kRes = 0.01;
  static constexpr int kSize = static_cast<int>(2 * kMax / kRes) + 2;
  std::array<double, kSize> table_;
};

const NormalCdf& normalCdf() {
  static const NormalCdf cdf;
  return cdf;
}

}  // namespace

void LatticeCdf::fill(int from, int to) {
  const NormalCdf& cdf = normalCdf();
  auto compute = [&](int i) {
    const double s = p_.first + (i - reach_) * kLattice;
    (*values_)[i] = cdf((s - start_) * inv_);
  };
  if (filledFrom_ == filledTo_) filledFrom_ = filledTo_ = from;
  while (filledFrom_ > from) compute(--filledFrom_);
  for (; filledTo_ < to; ++filledTo_) compute(filledTo_);
}

namespace {

// The two steps' CDFs at sample j: from the tables when both steps are on them.
struct StepCdfs {
  const NormalCdf& cdf;
  double lo, hi, inv, first;
  const double *rowLo, *rowHi;
  std::pair<double, double> at(int j) const {
    if (rowLo) return {rowLo[2 * j], rowHi[2 * j]};
    const double s = first + j * kProfileStep;
    return {cdf((s - lo) * inv), cdf((s - hi) * inv)};
  }
};

// The tables of the steps at `e1` (on `lattices[0]`) and `e2` (on `lattices[1]`), in order
// along the normal.
StepCdfs stepCdfs(const ProfileView& p, double e1, double e2, double sigma, LatticeCdf* lattices) {
  const double lo = std::min(e1, e2), hi = std::max(e1, e2);
  StepCdfs c{normalCdf(), lo, hi, 1 / sigma, p.first, nullptr, nullptr};
  if (lattices) {
    const double* r1 = lattices[0].row(e1);
    const double* r2 = lattices[1].row(e2);
    if (r1 && r2) {
      c.rowLo = e1 <= e2 ? r1 : r2;
      c.rowHi = e1 <= e2 ? r2 : r1;
    }
  }
  return c;
}

// The fit of the outer two levels with the middle one fixed at `middle`:
// I - M (c1 - c2) = L0 (1 - c1) + L2 c2.
double fixedMiddleResidual(const ProfileView& p, const StepCdfs& cdfs, int from, int to,
                           double middle, Eigen::Vector3d* levelsOut) {
  // Before both steps u = 1 - c1 = 1 and c2 = 0; after them u = 0 and c2 = 1.
  double suu = from, suc = 0, scc = p.count - to;
  double suI = p.sum[from], scI = p.sum[p.count] - p.sum[to];
  double sII = p.sumSq[from] + p.sumSq[p.count] - p.sumSq[to];
  for (int j = from; j < to; ++j) {
    const auto [c1, c2] = cdfs.at(j);
    const double u = 1 - c1;
    const double v = p.values[j] - middle * (c1 - c2);
    suu += u * u, suc += u * c2, scc += c2 * c2;
    suI += u * v, scI += c2 * v, sII += v * v;
  }
  const double det = suu * scc - suc * suc;
  if (!(det > 1e-9)) return HUGE_VAL;
  const double l0 = (scc * suI - suc * scI) / det, l2 = (suu * scI - suc * suI) / det;
  if (levelsOut) *levelsOut = Eigen::Vector3d(l0, middle, l2);
  return std::max(0.0, sII - l0 * suI - l2 * scI);
}

}  // namespace

double stepFitResidual(const ProfileView& p, double e1, double e2, double sigma,
                       std::optional<double> middle, Eigen::Vector3d* levelsOut,
                       LatticeCdf* lattices) {
  const StepCdfs cdfs = stepCdfs(p, e1, e2, sigma, lattices);
  const double lo = cdfs.lo, hi = cdfs.hi;
  // I = A + B c1 + C c2 with c1, c2 the two steps' CDFs: sums of the normal equations. Samples
  // over 5 sigma from both steps have c1 = c2 = 0 (before) or 1 (after).
  const int from = std::clamp(
      static_cast<int>(std::ceil((lo - 5 * sigma - p.first) / kProfileStep)), 0, p.count);
  const int to =
      std::clamp(static_cast<int>((hi + 5 * sigma - p.first) / kProfileStep) + 1, from, p.count);
  const double after = p.count - to, afterI = p.sum[p.count] - p.sum[to];
  if (middle) return fixedMiddleResidual(p, cdfs, from, to, *middle, levelsOut);
  double s1 = after, s2 = after, s11 = after, s12 = after, s22 = after;
  double sI1 = afterI, sI2 = afterI;
  for (int j = from; j < to; ++j) {
    const double v = p.values[j];
    const auto [c1, c2] = cdfs.at(j);
    s1 += c1, s2 += c2, s11 += c1 * c1, s12 += c1 * c2, s22 += c2 * c2;
    sI1 += c1 * v, sI2 += c2 * v;
  }
  Eigen::Matrix3d ata;
  ata << p.count, s1, s2, s1, s11, s12, s2, s12, s22;
  const Eigen::Vector3d atb(p.sum[p.count], sI1, sI2);
  const Eigen::Vector3d x = ata.ldlt().solve(atb);
  if (levelsOut) *levelsOut = Eigen::Vector3d(x[0], x[0] + x[1], x[0] + x[1] + x[2]);
  return std::max(0.0, p.sumSq[p.count] - x.dot(atb));
}

}  // namespace dockring
