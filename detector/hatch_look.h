// The hatch around a marker: a small ring whose surroundings are as dark as its inside sits in a
// hatch (a target or marker ring near the hatch's middle), and the ring's own edge, the hatch's,
// may be too faint, blurred or partly hidden for the edge map's looks. Along the normals of the
// marker scaled up step by step, a profile's rise needs no edge map: the hatch is the concentric
// dark-inside ellipse found there whose inside is as grey as the marker's surroundings.
#pragma once

#include <string>

#include <opencv2/core.hpp>

#include "detector/ellipse_fit.h"
#include "detector/profile_search.h"
#include "detector/selection.h"
#include "detector/validation.h"

namespace dockring {

// The searches along the normals of the hatch look: fainter rises than the tracker's (a hatch
// 11 grey levels darker than its face), the support of a ring a fifth hidden.
ProfileSearchOptions hatchProfile();

struct HatchLookOptions {
  // Turns the look off: a small ring with darkness around it is then answered as it is.
  bool enabled = true;
  // The look runs before the second look, which it spares when it finds the hatch; false: after
  // it, on whichever ring the looks left (the order before 2026-12-25; the same answers on the
  // hard yardstick and the bench's sequences, measured in docs/large-frames.md).
  bool beforeSecondLook = true;
  // A candidate with no concentric partner of its own that holds a marker (holdsMarker) shows
  // the ring's signature as a partnered one does (selection.h's ringSigned): a hatch whose face
  // is as grey as the body around it. False: only a partner signs (before 2026-12-25).
  bool markerSigns = true;
  // When another of the first look's candidates is a marker outside its answer (a port beside
  // a hatch too blurred for the edge map, say), the hatch is looked for around that marker too,
  // and answered when it is larger than the answer. False: only around the answer (before
  // 2026-12-25). The quick look at half scale has no hatch look: a ring it answers stands.
  bool besideAnswer = true;
  // The hatch is looked for at this many times the marker's size, and up to maxScale, each
  // scale scaleStep times the last...
  double minScale = 2.0;
  double maxScale = 10.0;
  double scaleStep = 1.2;
  // ... the normals reaching this share of the scaled semi-major axis either side, plus 2 px
  // (half a step, so that the scales leave no gap between them, and the centre offset below).
  double reachShare = 0.15;
  // The hatch's centre lies within this share of the marker's semi-major axis of the marker's:
  // under perspective the images of concentric circles are not concentric, the larger one's
  // centre moved further from the image of the circles' centre (0.59 at the bench approach's
  // end, 0.75 at the seed-2 approach's end at 480x360; 0.5, then 0.65 before 2026-12-25).
  double maxCentreOffset = 1.0;
  // The median grey just outside the hatch (1.15 of it) exceeds that just inside (0.8) by this
  // many grey levels at least...
  double minStep = 6.0;
  // ... and the hatch's inside differs from the marker's surroundings (2.5 of the marker) by
  // at most this many: one hatch from the marker out to its edge.
  double maxInsideDifference = 10.0;
  ProfileSearchOptions profile = hatchProfile();

  std::string Check() const;
};

// The hatch around `marker` (a dark-inside ellipse in `gray`, 8-bit): of the dark-inside
// ellipses found along the normals of `marker` scaled by minScale to maxScale, concentric with
// it, stepping up by minStep across their edge and as grey inside as the marker's surroundings,
// the best supported. True with `out` (the search's ellipse and support) when there is one;
// scratch->arcs then hold its points.
bool findHatchAround(const cv::Mat& gray, const Ellipse& marker, const HatchLookOptions& options,
                     const FitOptions& fit, const ValidationOptions& validation,
                     ProfileScratch* scratch, DetectedEllipse* out);

// True when the surroundings of `e` in 8-bit `gray`, 2.5 radii out, are darker than midway
// between its inside (0.5) and its face (1.2): a small bright-rimmed ellipse inside a hatch (a
// marker) rather than the ring.
bool darkAroundRing(const cv::Mat& gray, const Ellipse& e);

// True when `marker`, a candidate found with `hatch` in 8-bit `gray`, is a marker at the
// hatch's middle: dark inside with a concentric partner (its bright rim), minScale to maxScale
// times smaller than the hatch, within maxCentreOffset of its semi-major axis of the hatch's
// centre, and the hatch's inside as grey as the marker's surroundings. The hatch look's test,
// run the other way: a hatch whose face's outer edge is too faint for a partner of its own.
bool holdsMarker(const cv::Mat& gray, const Ellipse& hatch, const DetectedEllipse& marker,
                 const HatchLookOptions& options);

}  // namespace dockring
