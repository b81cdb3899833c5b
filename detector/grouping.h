// Stage 3: arcs of adjacent quarters into pairs, pairs into triplets (the paper's eqs. 4-6 and
// its parallel-chord centre, fig. 4). Conventions as in arcs.h: quarters I..IV are bottom-right,
// bottom-left, top-left, top-right, so a pair (q, q+1 mod 4) walks once around the ellipse.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include "detector/arcs.h"

namespace dockring {

struct GroupingOptions {
  // Slack of the position constraint (eq. 5), pixels: neighbouring quarters meet at one point.
  double positionTolerance = 3.0;
  // Slack of the tangent constraint (eq. 6): a point may lie this far outside a tangent line,
  // plus tangentSlope times its distance from the tangent point (end normals are noisy).
  double tangentTolerance = 2.0;
  double tangentSlope = 0.12;
  // Chords drawn per direction for the parallel-chord centre.
  int chordSamples = 6;
  // Two pair centres of a triplet must agree within max(centreTolerance,
  // centreToleranceRelative x the triplet's half extent), pixels.
  double centreTolerance = 5.0;
  double centreToleranceRelative = 0.3;
  // Bounds that keep clutter from making grouping combinatorial; longest arcs are tried first.
  int maxPairs = 4000;
  // Whether each quarter gets a quarter of maxPairs. With one bound spent in quarter order (ring
  // mode, whose bounds were set that way), a cluttered photo's pairs of quarter I can take it
  // all, and then no triplet forms (it needs pairs of two quarters).
  bool pairBoundPerQuarter = false;
  int maxTriplets = 600;
  // Whether the triplets starting in each quarter get an equal share of maxTriplets (what one
  // quarter leaves passes to the next). Spent in quarter order, a textured photo's triplets of
  // quarters I-III can take it all, and a plate's rim seen in quarters IV, I, II is never tried.
  bool tripletBoundPerQuarter = false;
  // Pairs also fitted on their own (0 turns two-arc candidates off), longest arcs first.
  int maxPairFits = 400;

  std::string Check() const;
};

// A pair of arcs of quarters (q, q+1) that passed eqs. 4-6, with its estimated centre.
struct ArcPair {
  // Whether `centre` holds the pair's centre. It is found when first needed: most pairs of a
  // cluttered frame join no triplet and come after the two-arc fits' bound.
  enum class Centre : signed char { Unknown, Found, None };

  int first = -1;   // arc of quarter q
  int second = -1;  // arc of quarter q+1
  Eigen::Vector2d centre;
  Centre centreState = Centre::Unknown;
};

// Three arcs of quarters (q, q+1, q+2) whose two pair centres agree.
struct ArcTriplet {
  int arcs[3] = {-1, -1, -1};
  Eigen::Vector2d centre;
};

// Eq. 4: true when `second` is the quarter after `first`.
inline bool quadrantsAdjacent(ArcQuadrant first, ArcQuadrant second) {
  return (static_cast<int>(first) + 1) % 4 == static_cast<int>(second);
}

// Eq. 5: the arcs lie in the order of their quarters (first before second).
bool positionConstraint(const Arc& first, const Arc& second, double tolerance);

// Eq. 6: each arc lies on the inner side of the tangent lines at the other arc's ends.
bool tangentConstraint(const Arc& first, const Arc& second, double tolerance, double slope);

// Ellipse centre from two arcs of one ellipse: midpoints of chords parallel to P^end_i P^M_j lie
// on a line through the centre, and so do those of a second direction; their intersection.
// `midpoints` is scratch, reused between calls.
bool pairCentre(const ArcSet& arcs, const Arc& first, const Arc& second, int samples,
                std::vector<Eigen::Vector2d>* midpoints, Eigen::Vector2d* centre);

// Scratch buffers of findTriplets, reused between frames.
struct GroupingScratch {
  std::vector<int> byQuadrant[4];
  // candidates[q]: the pairs whose first arc is of quarter q, longest arcs first.
  std::vector<ArcPair> candidates[4];
  std::vector<int> byFirst[4];  // indices into candidates[q], ordered by first arc
  // The pairs with a centre, in the order of candidates[0], ..., candidates[3], at most
  // options.maxPairFits of them in all: those fitted on their own.
  std::vector<ArcPair> pairs[4];
  std::vector<Eigen::Vector2d> midpoints;
  std::vector<int> rank;  // rank[i]: arc i's place in its byQuadrant list
};

// All triplets of `arcs` whose arcs share a polarity, passing the pair constraints and the
// centre test, longest arcs first and at most options.maxTriplets; scratch->pairs gets the pairs
// for the two-arc fits.
void findTriplets(const ArcSet& arcs, const GroupingOptions& options, GroupingScratch* scratch,
                  std::vector<ArcTriplet>* triplets);

}  // namespace dockring
