// The model the blur correction fits along a ring's normals: two blurred steps (the boundary
// and its concentric partner) between three grey levels, fitted by least squares to one profile
// at a time, and the tables that make a descent over the steps' places cheap.
#pragma once

#include <cmath>
#include <optional>
#include <vector>

#include <Eigen/Core>

namespace dockring {

constexpr double kProfileStep = 0.5;  // profile sample spacing, pixels

// A profile with its running sums, so that the flat runs far from both steps cost nothing.
struct ProfileView {
  const float* values;
  const double* sum;    // sum[j] = values[0] + ... + values[j - 1]
  const double* sumSq;  // the same of the squares
  int count;
  double first;
};

// The finest move of a descent over the steps' places, pixels.
constexpr double kLattice = 0.25;

// One step's normal CDFs at a profile's samples, for every place a descent visits: it moves the
// step by whole multiples of kLattice from where it started, so one table holds every value
// the descent's thousands of fits look up (the same values, computed once).
class LatticeCdf {
 public:
  // The table of a step starting at `start`, its places start + k kLattice with |k| <= reach,
  // in `storage`; its values are computed as the descent first needs them.
  LatticeCdf(const ProfileView& p, double start, double sigma, int reach,
             std::vector<double>* storage)
      : p_(p), start_(start), inv_(1 / sigma), reach_(reach), values_(storage) {
    static_assert(kProfileStep == 2 * kLattice, "samples every two lattice places");
    // Sample j of a step k places on lies at index 2 j - k + reach.
    values_->resize(2 * (p.count - 1) + 2 * reach + 1);
  }

  // The CDFs of a step at `e` at sample j are row[2 j]; null when `e` is off the table.
  const double* row(double e) {
    const double k = std::round((e - start_) / kLattice);
    if (std::abs(k) > reach_ || std::abs(e - (start_ + k * kLattice)) > 1e-9) return nullptr;
    const int first = reach_ - static_cast<int>(k);
    fill(first, first + 2 * (p_.count - 1) + 1);
    return values_->data() + first;
  }

 private:
  // Computes the values [from, to) not yet computed: the rows a descent uses overlap.
  void fill(int from, int to);

  const ProfileView& p_;
  double start_, inv_;
  int reach_;
  std::vector<double>* values_;
  int filledFrom_ = 0, filledTo_ = 0;  // the values computed so far
};

// Squared residual of the best three-level fit of two steps at s = e1 and s = e2, blur sigma
// (with `middle`, the middle level held there); `levels` gets the three levels in order along
// the normal. `lattices`, when given, are the tables of e1's and e2's descent.
double stepFitResidual(const ProfileView& p, double e1, double e2, double sigma,
                       std::optional<double> middle = std::nullopt,
                       Eigen::Vector3d* levels = nullptr, LatticeCdf* lattices = nullptr);

}  // namespace dockring
