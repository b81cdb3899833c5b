#include "detector/grouping.h"

#include <algorithm>
#include <cmath>

namespace dockring {

std::string GroupingOptions::Check() const {
  if (!(positionTolerance >= 0)) return "grouping.position_tolerance must be >= 0";
  if (!(tangentTolerance >= 0)) return "grouping.tangent_tolerance must be >= 0";
  if (!(tangentSlope >= 0)) return "grouping.tangent_slope must be >= 0";
  if (chordSamples < 3) return "grouping.chord_samples must be >= 3";
  if (!(centreTolerance > 0)) return "grouping.centre_tolerance must be > 0";
  if (!(centreToleranceRelative >= 0)) return "grouping.centre_tolerance_relative must be >= 0";
  if (maxPairs < 1) return "grouping.max_pairs must be >= 1";
  if (maxTriplets < 1) return "grouping.max_triplets must be >= 1";
  if (maxPairFits < 0) return "grouping.max_pair_fits must be >= 0";
  return "";
}

bool positionConstraint(const Arc& first, const Arc& second, double tol) {
  switch (first.quadrant) {
    case ArcQuadrant::I:  // bottom-right, then bottom-left: first lies to the right
      return first.minX >= second.maxX - tol;
    case ArcQuadrant::II:  // bottom-left, then top-left: first lies below
      return first.minY >= second.maxY - tol;
    case ArcQuadrant::III:  // top-left, then top-right: second lies to the right
      return second.minX >= first.maxX - tol;
    case ArcQuadrant::IV:  // top-right, then bottom-right: second lies below
      return second.minY >= first.maxY - tol;
  }
  return false;
}

namespace {

// True when `p` lies on the inner side of the tangent at `point` with outward `normal`.
bool insideTangent(const Eigen::Vector2d& point, const Eigen::Vector2d& normal,
                   const Eigen::Vector2d& p, double tol, double slope) {
  const Eigen::Vector2d d = p - point;
  return d.dot(normal) <= tol + slope * d.norm();
}

bool arcInsideTangents(const Arc& tangents, const Arc& other, double tol, double slope) {
  for (const Eigen::Vector2d* p : {&other.left, &other.mid, &other.right}) {
    if (!insideTangent(tangents.left, tangents.normalLeft, *p, tol, slope)) return false;
    if (!insideTangent(tangents.right, tangents.normalRight, *p, tol, slope)) return false;
  }
  return true;
}

// The unit principal axis of the 2x2 scatter [[sxx, sxy], [sxy, syy]] in closed form (the
// eigenvector of the larger eigenvalue), without the trigonometry of the half-angle formula; the
// x axis when the scatter has no direction.
Eigen::Vector2d principalDirection(double sxx, double sxy, double syy) {
  const double half = 0.5 * (sxx - syy);
  const double lambda = 0.5 * (sxx + syy) + std::sqrt(half * half + sxy * sxy);
  // Two forms of the same eigenvector; the longer one is the well-conditioned one.
  const Eigen::Vector2d u1(sxy, lambda - sxx), u2(lambda - syy, sxy);
  const Eigen::Vector2d& u = u1.squaredNorm() > u2.squaredNorm() ? u1 : u2;
  const double n = u.norm();
  return n > 1e-12 ? Eigen::Vector2d(u / n) : Eigen::Vector2d(1, 0);
}

// Where the line {p : cross(d, p) = offset} crosses the (ordered) arc, interpolated between the
// two pixels it passes, by bisection on the side of the line; false when both ends of the arc lie
// on one side.
bool crossArc(const std::vector<cv::Point>& pts, const Arc& arc, const Eigen::Vector2d& d,
              double offset, Eigen::Vector2d* hit) {
  auto side = [&](int i) { return d.x() * pts[i].y - d.y() * pts[i].x - offset; };
  int lo = arc.begin, hi = arc.end - 1;
  double slo = side(lo), shi = side(hi);
  if ((slo > 0) == (shi > 0)) return false;
  while (hi - lo > 1) {
    const int m = (lo + hi) / 2;
    const double sm = side(m);
    if ((sm > 0) == (slo > 0)) {
      lo = m;
      slo = sm;
    } else {
      hi = m;
      shi = sm;
    }
  }
  // Intersect with the straight line through the few pixels around the crossing: averaging them
  // removes most of the pixel staircase.
  const int from = std::max(arc.begin, lo - 3), to = std::min(arc.end - 1, hi + 3);
  Eigen::Vector2d mean(0, 0);
  for (int i = from; i <= to; ++i) mean += Eigen::Vector2d(pts[i].x, pts[i].y);
  mean /= double(to - from + 1);
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (int i = from; i <= to; ++i) {
    const Eigen::Vector2d q = Eigen::Vector2d(pts[i].x, pts[i].y) - mean;
    cov += q * q.transpose();
  }
  const Eigen::Vector2d u = principalDirection(cov(0, 0), cov(0, 1), cov(1, 1));
  const double denom = d.x() * u.y() - d.y() * u.x();
  if (std::abs(denom) < 0.1) {  // local line nearly parallel to the chord: plain interpolation
    const double t = slo / (slo - shi);
    *hit = Eigen::Vector2d(pts[lo].x + t * (pts[hi].x - pts[lo].x),
                           pts[lo].y + t * (pts[hi].y - pts[lo].y));
    return true;
  }
  const double t = (offset - (d.x() * mean.y() - d.y() * mean.x())) / denom;
  *hit = mean + t * u;
  return true;
}

// Line through the midpoints of chords between the two arcs parallel to `d` (point and
// direction). The chords are evenly spaced over the offsets both arcs span, and both of their
// ends are interpolated, so pixel steps average out.
bool midpointLine(const std::vector<cv::Point>& pts, const Arc& first, const Arc& second,
                  Eigen::Vector2d d, int samples, std::vector<Eigen::Vector2d>* mids,
                  Eigen::Vector2d* point, Eigen::Vector2d* dir) {
  mids->clear();
  d.normalize();
  auto offsetOf = [&](const Eigen::Vector2d& p) { return d.x() * p.y() - d.y() * p.x(); };
  const double f0 = offsetOf(first.left), f1 = offsetOf(first.right);
  const double s0 = offsetOf(second.left), s1 = offsetOf(second.right);
  const double lo = std::max(std::min(f0, f1), std::min(s0, s1));
  const double hi = std::min(std::max(f0, f1), std::max(s0, s1));
  if (hi - lo < 2.0) return false;
  for (int k = 0; k < samples; ++k) {
    const double offset = lo + (hi - lo) * (k + 0.5) / samples;
    Eigen::Vector2d a, b;
    if (crossArc(pts, first, d, offset, &a) && crossArc(pts, second, d, offset, &b)) {
      mids->push_back(0.5 * (a + b));
    }
  }
  if (mids->size() < 3) return false;
  Eigen::Vector2d mean(0, 0);
  for (const auto& m : *mids) mean += m;
  mean /= double(mids->size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& m : *mids) cov += (m - mean) * (m - mean).transpose();
  if (cov.trace() < 1.0) return false;  // midpoints bunched: no direction
  *point = mean;
  *dir = principalDirection(cov(0, 0), cov(0, 1), cov(1, 1));
  return true;
}

const Eigen::Vector2d& farEnd(const Arc& arc, const Eigen::Vector2d& from) {
  return (arc.left - from).squaredNorm() > (arc.right - from).squaredNorm() ? arc.left : arc.right;
}

}  // namespace

bool tangentConstraint(const Arc& first, const Arc& second, double tol, double slope) {
  return arcInsideTangents(first, second, tol, slope) &&
         arcInsideTangents(second, first, tol, slope);
}

bool pairCentre(const ArcSet& arcs, const Arc& first, const Arc& second, int samples,
                std::vector<Eigen::Vector2d>* mids, Eigen::Vector2d* centre) {
  const Eigen::Vector2d& farFirst = farEnd(first, second.mid);
  const Eigen::Vector2d& farSecond = farEnd(second, first.mid);
  // The paper's two directions (an arc's end to the other's middle), and the chord joining the
  // outer ends, which spans the pair best. The centre is the least-squares meeting point of the
  // midpoint lines.
  const Eigen::Vector2d dirs[3] = {second.mid - farFirst, first.mid - farSecond,
                                   farSecond - farFirst};
  Eigen::Matrix2d normal = Eigen::Matrix2d::Zero();
  Eigen::Vector2d rhs(0, 0);
  int lines = 0;
  for (const Eigen::Vector2d& d : dirs) {
    Eigen::Vector2d p, dir;
    if (!midpointLine(arcs.points, first, second, d, samples, mids, &p, &dir)) continue;
    const Eigen::Vector2d n(-dir.y(), dir.x());
    normal += n * n.transpose();
    rhs += n * n.dot(p);
    ++lines;
  }
  // Two lines at least, not within about 3 degrees of parallel.
  if (lines < 2 || normal.determinant() < 0.05 * 0.05 * lines) return false;
  *centre = normal.inverse() * rhs;
  return true;
}

namespace {

void collectPairs(const ArcSet& arcs, const GroupingOptions& o, GroupingScratch* s) {
  for (auto& list : s->candidates) list.clear();
  // One bound spent in quarter order, or each quarter its share (pairBoundPerQuarter).
  int budget = o.maxPairs;
  for (int q = 0; q < 4; ++q) {
    if (o.pairBoundPerQuarter) budget = (o.maxPairs + 3 - q) / 4;
    for (int i : s->byQuadrant[q]) {
      for (int j : s->byQuadrant[(q + 1) % 4]) {
        if (budget <= 0) break;
        const Arc &a = arcs.arcs[i], &b = arcs.arcs[j];
        if (a.polarity != b.polarity) continue;
        if (!positionConstraint(a, b, o.positionTolerance)) continue;
        if (!tangentConstraint(a, b, o.tangentTolerance, o.tangentSlope)) continue;
        --budget;
        s->candidates[q].push_back({i, j, Eigen::Vector2d::Zero(), ArcPair::Centre::Unknown});
      }
      if (budget <= 0) break;
    }
  }
}

// Finds `pair`'s centre on first call; true when it has one.
bool hasCentre(const ArcSet& arcs, const GroupingOptions& o, GroupingScratch* s, ArcPair* pair) {
  if (pair->centreState == ArcPair::Centre::Unknown) {
    const bool found = pairCentre(arcs, arcs.arcs[pair->first], arcs.arcs[pair->second],
                                  o.chordSamples, &s->midpoints, &pair->centre);
    pair->centreState = found ? ArcPair::Centre::Found : ArcPair::Centre::None;
  }
  return pair->centreState == ArcPair::Centre::Found;
}

double halfExtent(const ArcSet& arcs, const int (&ids)[3]) {
  int minX = arcs.arcs[ids[0]].minX, maxX = arcs.arcs[ids[0]].maxX;
  int minY = arcs.arcs[ids[0]].minY, maxY = arcs.arcs[ids[0]].maxY;
  for (int id : ids) {
    minX = std::min(minX, arcs.arcs[id].minX);
    maxX = std::max(maxX, arcs.arcs[id].maxX);
    minY = std::min(minY, arcs.arcs[id].minY);
    maxY = std::max(maxY, arcs.arcs[id].maxY);
  }
  return 0.5 * std::max(maxX - minX, maxY - minY);
}

// The triplets of the candidate pairs, at most options.maxTriplets.
void joinPairs(const ArcSet& arcs, const GroupingOptions& o, GroupingScratch* s,
               std::vector<ArcTriplet>* triplets) {
  // A triplet (q, q+1, q+2) joins a pair of quarter q and one of quarter q+1 on their shared
  // arc. Pairs indexed by their first arc, so the partners of a shared arc form one run.
  for (int q = 0; q < 4; ++q) {
    const std::vector<ArcPair>& list = s->candidates[q];
    std::vector<int>& order = s->byFirst[q];
    order.resize(list.size());
    for (size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
    // By first arc, then in the order the pairs were made (the second arc's rank).
    const std::vector<int>& rank = s->rank;
    std::sort(order.begin(), order.end(), [&](int x, int y) {
      const ArcPair &px = list[x], &py = list[y];
      return px.first != py.first ? px.first < py.first : rank[px.second] < rank[py.second];
    });
  }
  for (int q = 0; q < 4; ++q) {
    std::vector<ArcPair>& next = s->candidates[(q + 1) % 4];
    const std::vector<int>& order = s->byFirst[(q + 1) % 4];
    const int made = static_cast<int>(triplets->size());
    const int bound =
        o.tripletBoundPerQuarter ? made + (o.maxTriplets - made) / (4 - q) : o.maxTriplets;
    for (ArcPair& p1 : s->candidates[q]) {
      if (static_cast<int>(triplets->size()) >= bound) break;
      const auto begin = std::lower_bound(order.begin(), order.end(), p1.second,
                                          [&](int k, int arc) { return next[k].first < arc; });
      const auto end = std::upper_bound(begin, order.end(), p1.second,
                                        [&](int arc, int k) { return arc < next[k].first; });
      if (begin == end || !hasCentre(arcs, o, s, &p1)) continue;
      for (auto it = begin; it != end; ++it) {
        ArcPair& p2 = next[*it];
        if (!hasCentre(arcs, o, s, &p2)) continue;
        ArcTriplet t;
        t.arcs[0] = p1.first;
        t.arcs[1] = p1.second;
        t.arcs[2] = p2.second;
        const double tol =
            std::max(o.centreTolerance, o.centreToleranceRelative * halfExtent(arcs, t.arcs));
        if ((p1.centre - p2.centre).norm() > tol) continue;
        t.centre = 0.5 * (p1.centre + p2.centre);
        triplets->push_back(t);
        if (static_cast<int>(triplets->size()) >= bound) break;
      }
    }
  }
}

}  // namespace

void findTriplets(const ArcSet& arcs, const GroupingOptions& o, GroupingScratch* s,
                  std::vector<ArcTriplet>* triplets) {
  triplets->clear();
  for (auto& list : s->byQuadrant) list.clear();
  for (int i = 0; i < static_cast<int>(arcs.arcs.size()); ++i) {
    s->byQuadrant[static_cast<int>(arcs.arcs[i].quadrant)].push_back(i);
  }
  // Longest first, ties in index order; std::sort, as stable_sort would allocate each frame.
  for (auto& list : s->byQuadrant) {
    std::sort(list.begin(), list.end(), [&](int i, int j) {
      const int si = arcs.arcs[i].size(), sj = arcs.arcs[j].size();
      return si != sj ? si > sj : i < j;
    });
  }
  s->rank.resize(arcs.arcs.size());
  for (const auto& list : s->byQuadrant) {
    for (int k = 0; k < static_cast<int>(list.size()); ++k) s->rank[list[k]] = k;
  }
  collectPairs(arcs, o, s);
  joinPairs(arcs, o, s, triplets);
  // The pairs fitted on their own: the first maxPairFits with a centre.
  int budget = o.maxPairFits;
  for (int q = 0; q < 4; ++q) {
    s->pairs[q].clear();
    for (ArcPair& pair : s->candidates[q]) {
      if (budget <= 0) break;
      if (!hasCentre(arcs, o, s, &pair)) continue;
      s->pairs[q].push_back(pair);
      --budget;
    }
  }
}

}  // namespace dockring
