// The band look at its smallest: a dark band two or three pixels wide between a bright disk and
// a bright rim. Its two edges, of opposite polarity, are too close for Canny to keep both, so no
// arc of either is long enough; the rim's outer edge, bright inside, is what the edge map shows.
// Inside such a rim the band's edges are looked for along the rim's normals.
#pragma once

#include <string>

#include <opencv2/core.hpp>

#include "detector/concentric.h"
#include "detector/ellipse_fit.h"
#include "detector/profile_search.h"
#include "detector/selection.h"
#include "detector/validation.h"

namespace dockring {

struct ThinBandOptions {
  // Turns the look off: a frame where ring mode found nothing then answers nothing.
  bool enabled = true;
  // At most this many bright-inside outlines of the frame are looked inside, best first...
  int maxRims = 3;
  // ... each with at least this share of its perimeter backed by edges (a two-arc candidate's
  // bar, validation.min_support_two_arcs).
  double minRimSupport = 0.8;
  // The band's outer edge is looked for between this share of the rim's size and the rim.
  double rimInnerScale = 0.7;
  // Both edges of the band need this share of their normals' samples within T_d of their fit
  // (visible.min_support): a thin band is claimed only when it goes all round.
  double minSupport = 0.85;

  std::string Check() const;
};

// Buffers of the two searches, kept between frames; `outer.arcs` holds the outer edge's points.
struct ThinBandScratch {
  ProfileScratch outer, inner;
};

// The outer edge of a thin dark band inside `rim` (a bright-inside ellipse in `image`, 8-bit
// gray or BGR): the strongest dark-inside edge along the rim's normals between
// options.rimInnerScale of it and the rim, refitted, then the band's inner edge (bright inside)
// along the outer edge's normals at the concentric partner's inner scales. True with `out`
// (dark inside, partnerScale the inner edge's scale) when both fits have options.minSupport.
bool findThinBand(const cv::Mat& image, const Ellipse& rim, const ThinBandOptions& options,
                  const ConcentricOptions& concentric, const FitOptions& fit,
                  const ValidationOptions& validation, ThinBandScratch* scratch,
                  DetectedEllipse* out);

}  // namespace dockring
