#include "detector/blur_correction.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include <Eigen/Dense>

#include "detector/ellipse_fit.h"
#include "detector/ellipse_geometry.h"
#include "detector/luma_sampler.h"
#include "detector/two_step_fit.h"

namespace dockring {

std::string BlurCorrectionOptions::Check() const {
  if (normals < 12 || normals > 512) return "blur_correction.normals must be in [12, 512]";
  if (!(minSigma > 0)) return "blur_correction.min_sigma must be > 0";
  if (!(maxShift > 0 && maxShift <= 16)) return "blur_correction.max_shift must be in (0, 16]";
  return "";
}

namespace {

// The model is fitted only where the quick blur reaches this share of minSigma.
constexpr double kQuickShare = 0.7;

using Normal = BlurScratch::Normal;

// The best two steps of one normal at `sigma`, on grids of `step` about (0, w); its residual.
struct StepFit {
  double e1 = 0, e2 = 0;  // the boundary's step and the partner's
};

double bestSteps(const ProfileView& profile, const Normal& nm, double sigma, double maxShift,
                 double finest, BlurScratch* scratch, StepFit* fit,
                 std::optional<double> middle = std::nullopt) {
  // A descent from `fit` (the found places, or the last sigma's answer) by steps of 1 px halved
  // down to `finest`: the residual is smooth in both places near the answer.
  auto allowed = [&](double e1, double e2) {
    if (std::abs(e1) > maxShift) return false;
    const double toward = nm.w > 0 ? e2 - nm.w : nm.w - e2;  // < 0: toward the boundary's step
    return toward <= maxShift / 2 && (e2 - e1) * nm.w > 0.5;
  };
  // Each step within twice maxShift of its start (further only where the partner's step
  // moves away, off the table).
  const int reach = static_cast<int>(std::ceil(2 * maxShift / kLattice));
  LatticeCdf lattices[2] = {{profile, fit->e1, sigma, reach, &scratch->stepCdfs[0]},
                            {profile, fit->e2, sigma, reach, &scratch->stepCdfs[1]}};
  // The residuals this descent has computed: after a move, up to five of the eight places
  // about the new centre were about the last one, and the finer steps revisit coarser places.
  struct Seen {
    double e1, e2, residual;
  };
  std::array<Seen, 64> seen;
  int seenCount = 0, seenNext = 0;
  auto residualAt = [&](double e1, double e2) {
    for (int i = 0; i < seenCount; ++i) {
      if (seen[i].e1 == e1 && seen[i].e2 == e2) return seen[i].residual;
    }
    const double r = stepFitResidual(profile, e1, e2, sigma, middle, nullptr, lattices);
    seen[seenNext] = {e1, e2, r};
    seenNext = (seenNext + 1) % static_cast<int>(seen.size());
    seenCount = std::min(seenCount + 1, static_cast<int>(seen.size()));
    return r;
  };
  double best = residualAt(fit->e1, fit->e2);
  for (double step = 1.0; step >= finest - 1e-9; step /= 2) {
    bool moved = true;
    while (moved) {
      moved = false;
      for (int k = 0; k < 8; ++k) {
        static constexpr int kMoves[8][2] = {{1, 0}, {-1, 0},  {0, 1},  {0, -1},
                                             {1, 1}, {-1, -1}, {1, -1}, {-1, 1}};
        const double e1 = fit->e1 + kMoves[k][0] * step, e2 = fit->e2 + kMoves[k][1] * step;
        if (!allowed(e1, e2)) continue;
        const double r = residualAt(e1, e2);
        if (r < best) {
          best = r;
          fit->e1 = e1;
          fit->e2 = e2;
          moved = true;
        }
      }
    }
  }
  return best;
}

ProfileView viewOf(const BlurScratch& scratch, const Normal& nm) {
  return {&scratch.profile[nm.begin], &scratch.sum[nm.sums], &scratch.sumSq[nm.sums], nm.count,
          nm.first};
}

// A quick blur of one step near s = c: its intensity range over c +- 4 px against its steepest
// slope (a Gaussian step of sigma rises C / (sqrt(2 pi) sigma) a pixel at most).
double quickSigma(const float* profile, const Normal& nm, double c) {
  const int from = std::max(1, static_cast<int>((c - 4 - nm.first) / kProfileStep));
  const int to = std::min(nm.count - 2, static_cast<int>((c + 4 - nm.first) / kProfileStep));
  float lo = 255, hi = 0, slope = 0;
  for (int j = from; j <= to; ++j) {
    lo = std::min(lo, profile[j]);
    hi = std::max(hi, profile[j]);
    slope = std::max(slope, std::abs(profile[j + 1] - profile[j - 1]) / float(2 * kProfileStep));
  }
  return slope > 0 ? (hi - lo) / (std::sqrt(2 * M_PI) * slope) : 0;
}

// Where the model's rise is steepest near its boundary step: the place an edge detector finds.
// Levels are those of the steps in order along the normal (inside, between, outside).
double modelPeak(const StepFit& fit, const Eigen::Vector3d& levels, double sigma) {
  const double lo = std::min(fit.e1, fit.e2), hi = std::max(fit.e1, fit.e2);
  auto rise = [&](double s) {
    const double u = (s - lo) / sigma, v = (s - hi) / sigma;
    return (levels[1] - levels[0]) * std::exp(-0.5 * u * u) +
           (levels[2] - levels[1]) * std::exp(-0.5 * v * v);
  };
  double peak = fit.e1, best = rise(fit.e1);
  for (double s = fit.e1 - 2 * sigma; s <= fit.e1 + 2 * sigma; s += 0.02) {
    const double r = rise(s);
    if (r > best) best = r, peak = s;
  }
  return peak;
}

// The normals of `e` whose whole profile lies in the image, into scratch->normals, their
// profiles not yet sampled.
void collectNormals(const Ellipse& e, double partnerScale, cv::Size size,
                    const BlurCorrectionOptions& options, BlurScratch* scratch) {
  const EllipseFrame frame(e);
  const Eigen::Vector2d centre(e.x, e.y);
  const double margin = options.maxShift + 4;
  scratch->normals.clear();
  for (int k = 0; k < options.normals; ++k) {
    const double t = 2 * M_PI * k / options.normals;
    Normal nm;
    nm.p = frame.point(std::cos(t), std::sin(t));
    const double sa = e.a * std::sin(t), cb = e.b * std::cos(t);
    nm.curvatureRadius = std::pow(sa * sa + cb * cb, 1.5) / (e.a * e.b);
    nm.n = frame.normal(std::cos(t), std::sin(t));
    nm.w = (centre + partnerScale * (nm.p - centre) - nm.p).dot(nm.n);
    // Inward the profile stops short of the ring's other side (a small ring's is near).
    const double inward = std::min(margin, 0.8 * e.b + std::min(0.0, nm.w)) - std::min(0.0, nm.w);
    if (inward < 2 - std::min(0.0, nm.w)) continue;
    nm.first = -inward;
    const double last = std::max(0.0, nm.w) + margin;
    const Eigen::Vector2d a = nm.p + nm.first * nm.n, b = nm.p + last * nm.n;
    if (std::min(a.x(), b.x()) < 0 || std::min(a.y(), b.y()) < 0 ||
        std::max(a.x(), b.x()) > size.width - 1.001 ||
        std::max(a.y(), b.y()) > size.height - 1.001) {
      continue;
    }
    nm.index = k;
    nm.count = static_cast<int>((last - nm.first) / kProfileStep) + 1;
    scratch->normals.push_back(nm);
  }
}

// The profile of `nm` and its running sums, once.
void sampleProfile(const cv::Mat& gray, BlurScratch* scratch, Normal* nm) {
  if (nm->begin >= 0) return;
  const LumaSampler luma(gray);
  nm->begin = static_cast<int>(scratch->profile.size());
  for (int j = 0; j < nm->count; ++j) {
    const Eigen::Vector2d q = nm->p + (nm->first + j * kProfileStep) * nm->n;
    scratch->profile.push_back(luma.at(q.x(), q.y()));
  }
  nm->sums = static_cast<int>(scratch->sum.size());
  double sum = 0, sumSq = 0;
  for (int j = 0; j <= nm->count; ++j) {
    scratch->sum.push_back(sum);
    scratch->sumSq.push_back(sumSq);
    if (j == nm->count) break;
    const double v = scratch->profile[nm->begin + j];
    sum += v;
    sumSq += v * v;
  }
}

}  // namespace

double correctForBlur(const cv::Mat& gray, const BlurCorrectionOptions& options,
                      BlurScratch* scratch, DetectedEllipse* ring) {
  if (ring->partnerScale <= 0 || gray.type() != CV_8UC1) return 0;
  const Ellipse& e = ring->ellipse;
  collectNormals(e, ring->partnerScale, gray.size(), options, scratch);
  std::vector<Normal>& normals = scratch->normals;
  if (normals.size() < static_cast<size_t>(options.normals) / 2) return 0;
  scratch->profile.clear();
  scratch->sum.clear();
  scratch->sumSq.clear();

  // A sharp boundary (nearly every frame) costs no fit: the quick blur of its own step or its
  // partner's, whichever is larger, over every fourth normal.
  std::vector<double>& sigmas = scratch->sigmas;
  sigmas.clear();
  for (size_t i = 0; i < normals.size(); i += 4) {
    sampleProfile(gray, scratch, &normals[i]);
    const float* profile = &scratch->profile[normals[i].begin];
    sigmas.push_back(std::max(quickSigma(profile, normals[i], 0),
                              quickSigma(profile, normals[i], normals[i].w)));
  }
  std::nth_element(sigmas.begin(), sigmas.begin() + sigmas.size() / 2, sigmas.end());
  const double quick = sigmas[sigmas.size() / 2];
  // On the tuning seeds every ring the model found at 2 px or more had a quick blur of 1.43 or
  // more, and 14 % of their rings reached 0.7 x 2 px.
  if (quick < kQuickShare * options.minSigma) return quick;
  for (Normal& nm : normals) sampleProfile(gray, scratch, &nm);

  // The blur: the median over every eighth normal of the sigma that fits it best (an occluder
  // or a glint spoils a few normals, not the median), on a grid of 0.6 px, then 0.2 px about it.
  sigmas.clear();
  for (size_t i = 0; i < normals.size(); i += 8) {
    const ProfileView profile = viewOf(*scratch, normals[i]);
    double best = HUGE_VAL, bestSigma = 0;
    StepFit fit{0, normals[i].w};
    auto tryAt = [&](double s) {
      const double r = bestSteps(profile, normals[i], s, options.maxShift, 0.25, scratch, &fit);
      if (r < best) best = r, bestSigma = s;
    };
    for (int k = 0; k < 6; ++k) tryAt(0.8 + 0.6 * k);  // 0.8 to 3.8 px
    const double coarse = bestSigma;
    tryAt(coarse - 0.2);
    tryAt(coarse + 0.2);
    sigmas.push_back(bestSigma);
  }
  std::nth_element(sigmas.begin(), sigmas.begin() + sigmas.size() / 2, sigmas.end());
  const double sigma = sigmas[sigmas.size() / 2];
  if (sigma < options.minSigma) return sigma;
  // Where the ring bends within a sigma the model of a straight step is wrong: left as found.
  if (e.b * e.b / e.a < sigma) return sigma;

  // The middle level (the face, or the band look's band) is what the fit knows least where the
  // face is thin: there a narrower, brighter face fits nearly as well as the true one. It is
  // taken from the normals where the face is over 2 sigma wide, then held on every normal.
  std::vector<double>& middles = scratch->residuals;
  middles.clear();
  for (size_t i = 0; i < normals.size(); i += 3) {
    StepFit fit{0, normals[i].w};
    const ProfileView profile = viewOf(*scratch, normals[i]);
    bestSteps(profile, normals[i], sigma, options.maxShift, 0.5, scratch, &fit);
    Eigen::Vector3d levels;
    stepFitResidual(profile, fit.e1, fit.e2, sigma, std::nullopt, &levels);
    if (std::abs(fit.e2 - fit.e1) >= 2 * sigma) middles.push_back(levels[1]);
  }
  std::optional<double> middle;  // a face thin all round: no level to hold
  if (middles.size() >= 3) {
    std::nth_element(middles.begin(), middles.begin() + middles.size() / 2, middles.end());
    middle = middles[middles.size() / 2];
  }

  // The bias (the model's steepest rise less its step) on every third normal, in between
  // interpolated: it changes slowly round the ring, with the face's width.
  std::vector<std::pair<int, double>>& biases = scratch->biases;
  biases.clear();
  for (size_t i = 0; i < normals.size(); i += 3) {
    const Normal& nm = normals[i];
    StepFit fit{0, nm.w};
    const ProfileView profile = viewOf(*scratch, nm);
    bestSteps(profile, nm, sigma, options.maxShift, 0.25, scratch, &fit, middle);
    Eigen::Vector3d levels;
    stepFitResidual(profile, fit.e1, fit.e2, sigma, middle, &levels);
    // Blurred, a curved step's steepest place also moves toward its centre of curvature, by
    // sigma^2 / (2 rho) (the along-normal model is of a straight step).
    const double curvature = -sigma * sigma / (2 * nm.curvatureRadius);
    biases.emplace_back(nm.index, modelPeak(fit, levels, sigma) - fit.e1 + curvature);
  }
  scratch->points.clear();
  const int n = options.normals;
  for (const Normal& nm : normals) {
    // The computed biases before and after this normal round the ring (the list is in order).
    size_t after = 0;
    while (after < biases.size() && biases[after].first < nm.index) ++after;
    const auto& next = biases[after % biases.size()];
    const auto& prev = biases[(after + biases.size() - 1) % biases.size()];
    double bias = next.second;
    if (next.first != nm.index) {
      const int span = (next.first - prev.first + n) % n, from = (nm.index - prev.first + n) % n;
      bias = span > 0 ? prev.second + (next.second - prev.second) * from / span : prev.second;
    }
    scratch->points.push_back(nm.p - bias * nm.n);
  }
  // A direct fit, then again to the points within max(T_d / 2, 3 x the median residual).
  Ellipse corrected;
  if (!fitEllipseDirect(scratch->points, &corrected)) return sigma;
  const EllipseFrame fitted(corrected);
  std::vector<double>& residuals = scratch->residuals;
  residuals.clear();
  for (const Eigen::Vector2d& q : scratch->points) {
    residuals.push_back(std::abs(fitted.rayDistance(q.x(), q.y())));
  }
  std::vector<double>& sorted = scratch->sorted;
  sorted = residuals;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double limit = std::max(1.0, 3.0 * sorted[sorted.size() / 2]);
  std::vector<Eigen::Vector2d>& kept = scratch->kept;
  kept.clear();
  for (size_t i = 0; i < residuals.size(); ++i) {
    if (residuals[i] <= limit) kept.push_back(scratch->points[i]);
  }
  if (fitEllipseDirect(kept, &corrected) && isProperEllipse(corrected)) {
    ring->ellipse = canonicalEllipse(corrected);
  }
  return sigma;
}

}  // namespace dockring
