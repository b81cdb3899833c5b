// Stage 6: uniqueness (the paper's last step) and the choice of the docking ring.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "detector/arcs.h"
#include "detector/ellipse_geometry.h"

namespace dockring {

struct SelectionOptions {
  // All-ellipses mode keeps candidates whose perimeter support is at least this (tuned on
  // Prasad with AllModeOptions).
  double minSupportAll = 0.45;
  // Ring mode needs more: it answers with one ellipse or none, and none beats a wrong one.
  double minSupportRing = 0.55;
  // Two candidates are the same ellipse when their regions overlap by at least this IoU.
  double sameEllipseIoU = 0.7;
  // Ring ranking: candidates within this quality of the best are ranked by size instead, since
  // the docking ring's inner boundary is the largest dark-inside ellipse around it.
  double ringQualityMargin = 0.15;
  // Ring mode: smaller ellipses (semi-major axis, pixels) are never the ring; a bolt head or a
  // speck of texture is that small, the smallest ring to find is 6 px.
  double minRingSemiAxis = 5.0;
  // Ring mode: a candidate with a concentric partner (concentric.h) ranks as if its area were
  // 1 + this times larger, and no quality margin applies to it.
  double partnerBonus = 1.0;
  // At most this many ellipses are reported in all-ellipses mode.
  int maxEllipses = 64;

  std::string Check() const;
};

// A validated ellipse and the evidence for it.
struct DetectedEllipse {
  Ellipse ellipse;
  Polarity polarity = Polarity::DarkInside;
  double arcScore = 0.0;      // eq. 12 over the grouped arcs
  double support = 0.0;       // share of the perimeter backed by edge pixels
  double tightSupport = 0.0;  // the same with no search radius: separates fits 1 px apart
  double quality = 0.0;       // arcScore x (support + tightSupport) / 2: the ranking and the score
  double partnerScale = 0.0;  // ring mode: scale of the concentric partner (concentric.h), or 0
  double visibleShare = 1.0;  // share of the perimeter in view (below 1: partly hidden)
  bool secondLook = false;    // found by the low-contrast second look
  bool aroundMarker = false;  // ring mode: the hatch found around a smaller ring (hatch_look.h)
  bool holdsMarker = false;   // ring mode: unpartnered, a marker at its middle (hatch_look.h)
  bool passedOver = false;    // ring mode: a lone disk over the ring, never chosen (lone_disk.h)
  std::array<int, 4> arcs = {-1, -1, -1, -1};  // indices into the frame's ArcSet
  int arcCount = 0;
};

// The ranking quality of a candidate from its evidence.
inline double candidateQuality(double arcScore, double support, double tightSupport) {
  return arcScore * 0.5 * (support + tightSupport);
}

// True when the two ellipses overlap by at least `iou` (a quick centre test first).
bool sameEllipse(const Ellipse& e1, const Ellipse& e2, double iou,
                 PolygonScratch* scratch = nullptr);

// Sorts by quality, best first (ties by position: the same order on every run).
void sortBestFirst(std::vector<DetectedEllipse>* candidates);

// Sorts by quality, best first, and drops every candidate that is the same ellipse as a better
// one; at most maxEllipses remain.
void keepDistinct(const SelectionOptions& options, std::vector<DetectedEllipse>* candidates,
                  PolygonScratch* scratch = nullptr);

// True when `c` may be the docking ring: dark inside, support at least minSupportRing, not
// smaller than minRingSemiAxis, and not passed over as a lone disk.
bool ringEligible(const DetectedEllipse& c, const SelectionOptions& options);

// True when `c` shows the ring's signature: a concentric partner, or a marker at its middle.
inline bool ringSigned(const DetectedEllipse& c) {
  return c.partnerScale > 0 || c.holdsMarker;
}

// Index of the docking ring among distinct candidates, or -1: of the eligible ones within
// ringQualityMargin of the best quality, or with the ring's signature (ringSigned), the largest
// (signed ones by partnerBonus larger).
int chooseRing(const std::vector<DetectedEllipse>& candidates, const SelectionOptions& options);

}  // namespace dockring
