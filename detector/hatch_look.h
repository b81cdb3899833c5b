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
  // The hatch is looked for at this many times the marker's size, and up to maxScale, each
  // scale scaleStep times the last...
  double minScale = 2.0;
  double maxScale = 10.0;
  double scaleStep = 1.2;
  // ... the normals reaching this share of the scaled semi-major axis either side, plus 2 px
  // (half a step, so that the scales leave no gap between them, and the centre offset below).
  double reachShare = 0.15;
  // The hatch's centre lies within this share of the marker's semi-major axis of the marker's:
  // seen obliquely, a marker off the hatch's plane lies off its centre (0.59 at the bench
  // approach's end; 0.5 and 0.1 above before 2026-12-25).
  double maxCentreOffset = 0.65;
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

}  // namespace dockring
