#include "detector/visible_support.h"

#include <algorithm>
#include <cmath>

namespace dockring {

std::string VisibleSupportOptions::Check() const {
  if (!(minWholeSupport >= 0 && minWholeSupport <= 1)) {
    return "visible.min_whole_support must be in [0, 1]";
  }
  if (!(minGapShare > 0 && minGapShare < 1)) return "visible.min_gap_share must be in (0, 1)";
  if (maxGaps < 0) return "visible.max_gaps must be >= 0";
  if (!(crossingReach > 0)) return "visible.crossing_reach must be > 0";
  if (!(crossingCosine >= 0 && crossingCosine <= 1)) {
    return "visible.crossing_cosine must be in [0, 1]";
  }
  if (!(minOccluderContrast >= 0)) return "visible.min_occluder_contrast must be >= 0";
  if (!(crossingParallel >= 0 && crossingParallel <= 1)) {
    return "visible.crossing_parallel must be in [0, 1]";
  }
  if (!(oneSidedMaxPartnerScale > 1)) return "visible.one_sided_max_partner_scale must be > 1";
  if (!(oneSidedMaxOtherPolarity >= 0 && oneSidedMaxOtherPolarity <= 1)) {
    return "visible.one_sided_max_other_polarity must be in [0, 1]";
  }
  if (!(minVisibleShare > 0 && minVisibleShare <= 1)) {
    return "visible.min_visible_share must be in (0, 1]";
  }
  if (!(minSupport >= 0 && minSupport <= 1)) return "visible.min_support must be in [0, 1]";
  if (!(smallRing >= 0)) return "visible.small_ring must be >= 0";
  if (!(minVisibleShareSmall > 0 && minVisibleShareSmall <= 1)) {
    return "visible.min_visible_share_small must be in (0, 1]";
  }
  if (!(minSupportTwoArcs >= 0 && minSupportTwoArcs <= 1)) {
    return "visible.min_support_two_arcs must be in [0, 1]";
  }
  return "";
}

namespace {

enum SampleState : uint8_t { kOutside = 0, kBacked = 1, kUnbacked = 2 };

// The state of each of `n` evenly spaced (in parameter) perimeter samples.
void sampleStates(const EdgeMap& edges, const Ellipse& e, Polarity polarity,
                  const ValidationOptions& o, int n, std::vector<uint8_t>* states) {
  states->assign(n, kOutside);
  const int w = edges.edges.cols, h = edges.edges.rows, r = o.supportRadius;
  const double ca = std::cos(e.angleRad), sa = std::sin(e.angleRad);
  // (cos t, sin t) advanced by a fixed rotation per sample, as perimeterSupport does.
  const double cd = std::cos(2.0 * M_PI / n), sd = std::sin(2.0 * M_PI / n);
  double ct = 1.0, st = 0.0;
  for (int k = 0; k < n; ++k) {
    const double c = ct, s = st;
    ct = c * cd - s * sd;
    st = s * cd + c * sd;
    const double px = e.x + e.a * c * ca - e.b * s * sa;
    const double py = e.y + e.a * c * sa + e.b * s * ca;
    const int ix = cvRound(px), iy = cvRound(py);
    if (ix < r || iy < r || ix >= w - r || iy >= h - r) continue;
    if (!edgeNear(edges, ix, iy, r)) {
      (*states)[k] = kUnbacked;
      continue;
    }
    const double nu = c / e.a, nv = s / e.b;
    double nx = nu * ca - nv * sa, ny = nu * sa + nv * ca;
    const double nlen = std::sqrt(nx * nx + ny * ny);
    nx /= nlen;
    ny /= nlen;
    bool hit = false;
    for (int dy = -r; dy <= r && !hit; ++dy) {
      for (int dx = -r; dx <= r && !hit; ++dx) {
        hit = backsPerimeter(edges, ix + dx, iy + dy, nx, ny, polarity, o.supportCosine);
      }
    }
    (*states)[k] = hit ? kBacked : kUnbacked;
  }
}

// Median grey of `gray` a few pixels outside `e` beside its backed samples (-1 when none is in
// the frame): the face. Far enough out that the blurred edge does not darken it; the median,
// so that a seam or a corner of the body beside part of it does not move it. The greys are
// appended to `states` past its n sample states, and removed again.
double greyOutside(const cv::Mat& gray, const Ellipse& e, int n, std::vector<uint8_t>* states) {
  const double out = std::clamp(0.1 * e.b, 3.0, 6.0);
  const EllipseFrame frame(e);  // ellipsePoint's and ellipseNormal's values, one sincos a sample
  for (int k = 0; k < n; ++k) {
    if ((*states)[k] != kBacked) continue;
    const double t = 2 * M_PI * k / n, ct = std::cos(t), st = std::sin(t);
    const Eigen::Vector2d p = frame.point(ct, st) + out * frame.normal(ct, st);
    const int x = cvRound(p.x()), y = cvRound(p.y());
    if (x < 0 || y < 0 || x >= gray.cols || y >= gray.rows) continue;
    states->push_back(gray.ptr<uchar>(y)[x]);
  }
  if (static_cast<int>(states->size()) == n) return -1.0;
  const auto middle = states->begin() + n + (states->size() - n) / 2;
  std::nth_element(states->begin() + n, middle, states->end());
  const double median = *middle;
  states->resize(n);
  return median;
}

// Mean grey of `gray` on `e` over the `len` samples (of `n`) from `first`: an occluder's grey
// where one hides the ellipse.
double greyAlong(const cv::Mat& gray, const Ellipse& e, int n, int first, int len) {
  double sum = 0;
  int count = 0;
  const EllipseFrame frame(e);
  for (int i = 0; i < len; ++i) {
    const double t = 2 * M_PI * ((first + i) % n) / n;
    const Eigen::Vector2d p = frame.point(std::cos(t), std::sin(t));
    const int x = cvRound(p.x()), y = cvRound(p.y());
    if (x < 0 || y < 0 || x >= gray.cols || y >= gray.rows) continue;
    sum += gray.ptr<uchar>(y)[x];
    ++count;
  }
  return count ? sum / count : -1.0;
}

}  // namespace

bool crossedAt(const EdgeMap& edges, const Ellipse& e, double t,
               const VisibleSupportOptions& options) {
  const EllipseFrame frame(e);
  const double ct = std::cos(t), st = std::sin(t);
  const Eigen::Vector2d p = frame.point(ct, st), nrm = frame.normal(ct, st);
  const Eigen::Vector2d tng(-nrm.y(), nrm.x());
  const int reach = static_cast<int>(std::clamp(options.crossingReach * e.b, 3.0, 10.0));
  const int w = edges.edges.cols, h = edges.edges.rows;
  // The nearest crossing edge pixel's unit gradient on each side (zero until one is found).
  Eigen::Vector2d inside(0, 0), outside(0, 0);
  for (int s = -reach; s <= reach; ++s) {
    if (std::abs(s) < 2) continue;  // the ellipse's own edge pixels
    Eigen::Vector2d& side = s < 0 ? inside : outside;
    if (side.squaredNorm() > 0) continue;
    for (int q = -reach; q <= reach; ++q) {
      const Eigen::Vector2d x = p + s * nrm + q * tng;
      const int ix = cvRound(x.x()), iy = cvRound(x.y());
      if (ix < 0 || iy < 0 || ix >= w || iy >= h || !edges.edges.ptr<uchar>(iy)[ix]) continue;
      const Eigen::Vector2d g(edges.dx.ptr<short>(iy)[ix], edges.dy.ptr<short>(iy)[ix]);
      const double len = g.norm();
      if (len <= 0 || std::abs(g.dot(nrm)) > options.crossingCosine * len) continue;
      side = g / len;
      break;
    }
  }
  // An occluder of the inside's own grey shows no edge inside: its outside crossing alone
  // (the gap's grey must still differ from the face's, see `covered`).
  if (options.oneSidedCrossing && inside.squaredNorm() == 0 && outside.squaredNorm() > 0) {
    return true;
  }
  if (inside.squaredNorm() == 0 || outside.squaredNorm() == 0) return false;
  // One outline across the ellipse: its two sides run alike (the gradient may flip sign where
  // the occluder's grey lies between hatch and face). Two unrelated edges, a crescent's horn
  // and an arm beside it, seldom do.
  return std::abs(inside.dot(outside)) >= options.crossingParallel;
}

VisibleSupport visibleSupport(const EdgeMap& edges, const Ellipse& e, Polarity polarity,
                              const ValidationOptions& validation,
                              const VisibleSupportOptions& options, std::vector<uint8_t>* states,
                              double minSupport) {
  const int n = std::clamp(static_cast<int>(ellipsePerimeter(e)), 16, 8192);
  sampleStates(edges, e, polarity, validation, n, states);
  const std::vector<uint8_t>& st = *states;
  int inside = 0, hits = 0, start = -1;
  for (int k = 0; k < n; ++k) {
    inside += st[k] != kOutside;
    hits += st[k] == kBacked;
    if (start < 0 && st[k] != kUnbacked) start = k;
  }
  VisibleSupport out;
  if (hits == 0 || start < 0) return out;
  const int minGap = std::max(3, static_cast<int>(options.minGapShare * n));
  auto explainedEnd = [&](int k, int neighbour) {
    return st[neighbour] == kOutside || crossedAt(edges, e, 2 * M_PI * k / n, options);
  };
  // The face's grey just outside the backed samples, against which an occluder must show.
  const double face =
      options.minOccluderContrast > 0 ? greyOutside(edges.gray, e, n, states) : -1.0;
  auto covered = [&](int first, int len) {
    return face < 0 ||
           std::abs(greyAlong(edges.gray, e, n, first, len) - face) >= options.minOccluderContrast;
  };
  int explained = 0;
  if (minSupport > 0) {
    // The best support any explanation could give: every long run explained. Below the bar,
    // the crossings need not be looked for.
    int longRuns = 0;
    for (int i = 1; i <= n;) {
      int len = 0;
      while (i + len <= n && st[(start + i + len) % n] == kUnbacked) ++len;
      if (len >= minGap) longRuns += len;
      i += std::max(len, 1);
    }
    if (inside - longRuns <= 0 || double(hits) / (inside - longRuns) < minSupport) {
      out.visibleShare = double(inside - longRuns) / n;
      out.support = inside - longRuns > 0 ? double(hits) / (inside - longRuns) : 0.0;
      return out;
    }
  }
  // Circular runs of unbacked samples, starting after a sample that is not one.
  for (int i = 1; i <= n;) {
    const int k = (start + i) % n;
    if (st[k] != kUnbacked) {
      ++i;
      continue;
    }
    int len = 0;
    while (i + len <= n && st[(start + i + len) % n] == kUnbacked) ++len;
    const int first = k, last = (start + i + len - 1) % n;
    const bool frameEnds = st[(first + n - 1) % n] == kOutside || st[(last + 1) % n] == kOutside;
    if (len >= minGap && explainedEnd(first, (first + n - 1) % n) &&
        explainedEnd(last, (last + 1) % n) && (frameEnds || covered(first, len))) {
      explained += len;
      ++out.explainedGaps;
    }
    i += len;
  }
  const int visible = inside - explained;
  out.visibleShare = double(visible) / n;
  out.support = visible > 0 ? double(hits) / visible : 0.0;
  return out;
}

}  // namespace dockring
