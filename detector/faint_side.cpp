#include "detector/faint_side.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "detector/luma_sampler.h"

namespace dockring {

namespace {

constexpr int kMaxSectors = 64;
constexpr int kMaxWidth = 17;  // samples of a profile: -8..8 px

}  // namespace

std::string FaintSideOptions::Check() const {
  if (!(minEdgeSupport >= 0 && minEdgeSupport <= 1)) {
    return "faint_side.min_edge_support must be in [0, 1]";
  }
  if (!(minInsideShare >= 0 && minInsideShare <= 1)) {
    return "faint_side.min_inside_share must be in [0, 1]";
  }
  if (!(minSemiMinor >= 4)) return "faint_side.min_semi_minor must be >= 4";
  if (!(minStep > 0)) return "faint_side.min_step must be > 0";
  if (sectors < 4 || sectors > kMaxSectors) return "faint_side.sectors must be in [4, 64]";
  if (!(reach >= 2 && reach <= 8)) return "faint_side.reach must be in [2, 8]";
  if (!(maxPartnerScale > 1)) return "faint_side.max_partner_scale must be > 1";
  if (!(maxRiseOffset >= 0.5)) return "faint_side.max_rise_offset must be >= 0.5";
  if (!(minNearRiseShare >= 0 && minNearRiseShare <= 1)) {
    return "faint_side.min_near_rise_share must be in [0, 1]";
  }
  return "";
}

double weakestSectorStep(const cv::Mat& gray, const Ellipse& e, Polarity polarity,
                         const FaintSideOptions& options) {
  const EllipseFrame frame(e);
  const LumaSampler luma(gray);
  // Mean grey profiles across the perimeter, at whole pixels -r..r along the normal, of twice
  // as many parts as sectors: a sector is two neighbouring parts, and the sectors overlap by
  // one part, so a gap of one and a half sectors holds a whole sector wherever it lies.
  const int r = std::max(2, static_cast<int>(std::min(options.reach, 0.25 * e.b)));
  const int width = 2 * r + 1;
  const int parts = 2 * options.sectors;
  const double sign = polarity == Polarity::DarkInside ? 1.0 : -1.0;
  const int n = std::max(4 * parts, static_cast<int>(std::ceil(ellipsePerimeter(e))));
  std::array<double, 2 * kMaxSectors * kMaxWidth> profiles{};
  std::array<int, 2 * kMaxSectors> count{};
  auto inImage = [&](const Eigen::Vector2d& q) {
    return q.x() >= 0 && q.y() >= 0 && q.x() < gray.cols - 1 && q.y() < gray.rows - 1;
  };
  for (int k = 0; k < n; ++k) {
    const double t = 2 * M_PI * k / n, ct = std::cos(t), st = std::sin(t);
    const Eigen::Vector2d p = frame.point(ct, st), normal = frame.normal(ct, st);
    if (!inImage(p - r * normal) || !inImage(p + r * normal)) continue;
    const int part = k * parts / n;
    double* profile = &profiles[part * kMaxWidth];
    for (int d = -r; d <= r; ++d) {
      const Eigen::Vector2d q = p + d * normal;
      profile[d + r] += sign * luma.at(q.x(), q.y());
    }
    ++count[part];
  }
  double weakest = HUGE_VAL;
  for (int s = 0; s < parts && weakest > 0; ++s) {
    const int next = (s + 1) % parts;
    const int samples = count[s] + count[next];
    if (!samples) return 0;
    std::array<double, kMaxWidth> profile;
    for (int d = 0; d < width; ++d) {
      profile[d] = profiles[s * kMaxWidth + d] + profiles[next * kMaxWidth + d];
    }
    // The step: the mean grey outside less the mean inside (signed by the polarity)...
    double inside = 0, outside = 0;
    for (int d = 1; d <= r; ++d) {
      inside += profile[r - d];
      outside += profile[r + d];
    }
    double step = (outside - inside) / (r * samples);
    // ... counted only where the profile rises (nearly) steepest at the perimeter: an ellipse
    // beside an outline, not on it, has its step off to one side. Motion blur makes the step a
    // ramp many pixels wide, whose steepest pixel noise puts anywhere along it.
    double steepest = -HUGE_VAL, steepestNear = -HUGE_VAL;
    for (int d = 0; d < width - 1; ++d) {
      const double rise = profile[d + 1] - profile[d];
      steepest = std::max(steepest, rise);
      if (std::abs(d + 0.5 - r) <= options.maxRiseOffset) {
        steepestNear = std::max(steepestNear, rise);
      }
    }
    if (steepestNear < options.minNearRiseShare * steepest) step = 0;
    weakest = std::min(weakest, step);
  }
  return weakest;
}

}  // namespace dockring
