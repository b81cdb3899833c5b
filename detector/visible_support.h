// Validation on the part of the perimeter that can be seen. A ring partly hidden by an arm, a
// blob, a label or the frame edge has too little support along its whole perimeter; here a
// long unbacked run of the perimeter is left out of the count when it is explained: the frame
// edge ends it, or another edge crosses the ellipse at both of its ends, inside and outside, and
// the gap is not the face's grey (an occluder's outline does; a crescent's horn, a partial
// circle's cut or a bolt circle's gaps do not, so those stay counted against the candidate).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "detector/arcs.h"
#include "detector/edges.h"
#include "detector/ellipse_geometry.h"
#include "detector/validation.h"

namespace dockring {

struct VisibleSupportOptions {
  // Turns the visible-part acceptance off (candidates then need support on the whole perimeter).
  bool enabled = true;
  // Candidates with less support along the whole perimeter in the frame are not worth the
  // visible-part test (half of it hidden and the rest 85 % backed is 0.43).
  double minWholeSupport = 0.4;
  // Unbacked runs shorter than this share of the perimeter are never explained, only counted.
  double minGapShare = 0.04;
  // At most this many explained gaps (a bar across the ring makes two).
  int maxGaps = 2;
  // The crossing edges are looked for this far from a gap's end, as a share of the semi-minor
  // axis, clamped to [3, 10] pixels.
  double crossingReach = 0.25;
  // A crossing edge pixel's gradient is at least acos(crossingCosine) away from the ellipse's
  // normal (the ellipse's own edge, and concentric ones, are along it).
  double crossingCosine = 0.9;
  // The crossing edges inside and outside are one occluder's outline: their gradients are
  // parallel (either sign) to this cosine at least. 0 accepts any two edges.
  double crossingParallel = 0.7;
  // When the two-sided test fails, a gap's end may be explained by a crossing edge outside
  // alone: an occluder as grey as the inside (a bar as dark as the hatch) shows no edge inside.
  bool oneSidedCrossing = true;
  // ... but only for a candidate with a concentric partner (the face's outer edge) within this
  // scale: a dark disk with a dark bar joined to it, or a partial circle, shows the same
  // one-sided ends, and a partner farther out was the disk's own outline in the tuning sets.
  double oneSidedMaxPartnerScale = 1.5;
  // ... and whose perimeter has at most this share backed by edges of the other polarity.
  double oneSidedMaxOtherPolarity = 0.05;
  // Along an explained gap (not one the frame edge ends) the ellipse's grey differs from the
  // face's just outside the backed part by at least this many grey levels: something else lies
  // over it. Where the face itself shows through (a crescent's bite, a partial circle's gap)
  // nothing hides the ellipse. 0 turns the test off.
  double minOccluderContrast = 8.0;
  // Accepted when the visible part (in the frame, outside explained gaps) is at least this share
  // of the perimeter...
  double minVisibleShare = 0.5;
  // Rings smaller than this semi-major axis (pixels) need this share in view: a few pixels of a
  // tiny ring's edge are too easily made by texture.
  double smallRing = 16.0;
  double minVisibleShareSmall = 0.85;
  // ... and this share of it is backed by edges (three or more arcs grouped) ...
  double minSupport = 0.85;
  // ... or this share (two arcs grouped: half the ellipse or less came from the grouping).
  double minSupportTwoArcs = 0.9;

  std::string Check() const;
};

struct VisibleSupport {
  double visibleShare = 0.0;  // share of the perimeter in the frame and outside explained gaps
  double support = 0.0;       // share of the visible part backed by an edge pixel
  int explainedGaps = 0;      // gaps left out of the count (the frame edge's included)
};

// Samples the perimeter about once per pixel as perimeterSupport does, then explains its long
// unbacked runs. `states` is scratch (a byte a sample, and the face's greys), reused between calls.
// With `minSupport` > 0 it returns early, gaps unexplained, when even explaining every long run
// would leave the support below it.
VisibleSupport visibleSupport(const EdgeMap& edges, const Ellipse& e, Polarity polarity,
                              const ValidationOptions& validation,
                              const VisibleSupportOptions& options, std::vector<uint8_t>* states,
                              double minSupport = 0.0);

// True when an edge pixel other than the ellipse's own lies on both sides of the ellipse near
// its point at parameter t (within the reach of the options).
bool crossedAt(const EdgeMap& edges, const Ellipse& e, double t,
               const VisibleSupportOptions& options);

}  // namespace dockring
