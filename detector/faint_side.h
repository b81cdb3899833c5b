// A ring whose outline fades on one side: light falling across a low-contrast hatch leaves the
// edge map only part of its boundary, so it lacks the support a ring in full view needs and no
// occluder explains the gap. Its grey still steps the polarity's way all round, which an
// ellipse fitted to texture, a partial circle's cut or a crescent's shadowed side does not.
#pragma once

#include <string>

#include <opencv2/core.hpp>

#include "detector/arcs.h"
#include "detector/ellipse_geometry.h"

namespace dockring {

struct FaintSideOptions {
  // Turns the acceptance of rings with a faint side off.
  bool enabled = true;
  // Only candidates whose edge support along the whole perimeter is at least this, below the
  // bar of a ring in full view (VisibleSupportOptions::minSupport) ...
  double minEdgeSupport = 0.6;
  // ... that lie wholly in the frame, with a semi-minor axis of this many pixels or more (a
  // smaller ellipse's few pixels either side are too easily texture) ...
  double minInsideShare = 0.99;
  double minSemiMinor = 12.0;
  // ... and whose grey steps the polarity's way by at least this many grey levels on average
  // over every one of `sectors` equal parts of the perimeter.
  double minStep = 2.0;
  int sectors = 16;
  // The grey is read this many whole pixels either side of the perimeter at most (a quarter
  // of the semi-minor axis, and at least 2) ...
  double reach = 4.0;
  // ... and the sector's mean profile must rise steepest within this many pixels of the
  // perimeter, else the sector counts as no step.
  double maxRiseOffset = 1.5;
  // ... or rise there by at least this share of its steepest rise anywhere: a ramp of motion
  // blur rises about as steeply all along (hard yardstick seeds 1 and 3: 290 and 287 rings at
  // 1, 291 and 289 at 0.9, the wrong ellipses the same; 0.8 and 0.7 more wrong ones).
  double minNearRiseShare = 0.9;
  // The ring's signature is also needed: a concentric partner (the face's outer edge) within
  // this scale.
  double maxPartnerScale = 1.5;

  std::string Check() const;
};

// The smallest, over options.sectors equal parts of `e`'s perimeter, of the mean grey step
// across it in `gray` (8-bit): the grey just outside less the grey just inside for a dark-inside
// ellipse, the other way round for a bright-inside one. Samples off the image are skipped; a
// sector with none, or whose mean profile rises steepest off the perimeter, counts as no step.
double weakestSectorStep(const cv::Mat& gray, const Ellipse& e, Polarity polarity,
                         const FaintSideOptions& options);

}  // namespace dockring
