// After selection: refits each reported ellipse to every edge pixel backing its whole perimeter,
// each moved to its sub-pixel position along the gradient. Triplet fits see three quarters at
// integer positions; this sees all four at sub-pixel ones, which is what pose estimation needs.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "detector/edges.h"
#include "detector/selection.h"
#include "detector/validation.h"

namespace dockring {

struct RefinementOptions {
  // Turn the refit off to report the triplet fit as it is.
  bool enabled = true;
  // Rounds of gather-and-refit. One: a second moved the centre by under 0.002 px (median) on
  // the synth clip and the docking_lab photos, at the cost of the first.
  int iterations = 1;

  std::string Check() const;
};

// Ring mode's second chance for a candidate that failed validation: a ring a few pixels across
// has quadrant arcs of a few pixels, an arc cut short by an occluder or smeared by blur bends
// the fit, and the ellipse fitted to them can miss the far side by a pixel or two. The candidate
// is refitted to the edge pixels along its whole perimeter, gathered a little wider, a few
// rounds, then validated again as any other (the same bars: it gains no leniency, only a better
// ellipse), and its arcs must still lie on the refit.
struct RefitOptions {
  bool enabled = true;
  // Only candidates of at most this semi-major axis (pixels); 0: any size.
  double maxSemiAxis = 0.0;
  // Only candidates with at least this support along the perimeter before the refit.
  double minSupport = 0.5;
  // Edge pixels backing the perimeter are gathered within this many pixels of it.
  int gatherRadius = 2;
  // Rounds of gather-and-refit.
  int rounds = 3;
  // The refit is dropped when more than this share of its perimeter is backed by edges of the
  // other polarity.
  double maxOtherPolarity = 0.05;
  // A refit that failed is not tried again in the same look from a start within this many
  // pixels of its start (perimeterOffset), same polarity, bar as high: the several groups of
  // one outline fit nearly the same ellipse, and a large one's refit is costly. 0: only a start
  // identical to one that failed is skipped.
  double repeatTolerance = 2.0;
  // Nor from a start within this many pixels of a candidate the look already took (same
  // polarity): its refit would be that candidate again. 0: only an identical start.
  double takenTolerance = 4.0;

  std::string Check() const;
};

// Sub-pixel position of edge pixel (x, y): the parabola through the gradient magnitudes at the
// pixel and one step either side along the gradient.
Eigen::Vector2d subpixelEdge(const EdgeMap& edges, int x, int y);

// Edge pixels backing the perimeter of `e` (as perimeterSupport counts them), at sub-pixel
// positions, appended to `points`.
void gatherSupport(const EdgeMap& edges, const Ellipse& e, Polarity polarity,
                   const ValidationOptions& validation, std::vector<Eigen::Vector2d>* points);

// The direct fit to the edge pixels backing the perimeter of `e` (gatherSupport), into `out`
// (which may be `e`); false when fewer than six back it or the fit is no ellipse. `scratch`
// holds the points.
bool fitToSupport(const EdgeMap& edges, const Ellipse& e, Polarity polarity,
                  const ValidationOptions& validation, std::vector<Eigen::Vector2d>* scratch,
                  Ellipse* out);

// Refits `d` in place; keeps the old fit when the new one has less perimeter support.
void refineEllipse(const EdgeMap& edges, const ValidationOptions& validation,
                   const RefinementOptions& options, std::vector<Eigen::Vector2d>* scratch,
                   DetectedEllipse* d);

}  // namespace dockring
