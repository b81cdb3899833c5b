// Stage 4: least-squares ellipse fit (the paper's eqs. 7-9).
//
// The plain algebraic fit of eq. 7 may return a hyperbola or a parabola for short or noisy arcs.
// This is Fitzgibbon's direct ellipse-specific fit (the constraint 4AC - B^2 = 1) in the
// numerically stable form of Halir and Flusser (1998), on coordinates centred on the points'
// mean and scaled to unit spread, so that large image coordinates do not ruin the scatter matrix.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "detector/ellipse_geometry.h"

namespace dockring {

struct FitOptions {
  // Fitted ellipses with a smaller semi-minor axis are rejected (pixels).
  double minSemiAxis = 3.0;
  // Fitted ellipses with b / a below this are rejected: that flat, they are lines.
  double minAxisRatio = 0.12;
  // Ring mode's floor on b / a, above minAxisRatio: the ring seen up to acos(0.3), about 72
  // degrees, from face-on. Flatter fits in a textured frame are arcs of different outlines, and
  // validating them was a third of ring mode's cost on ring-free frames.
  double minAxisRatioRing = 0.3;
  // Fitted ellipses with a larger semi-major axis than this multiple of the image diagonal are
  // rejected: a nearly straight arc fitted by a huge ellipse.
  double maxSemiAxisPerDiagonal = 1.0;

  std::string Check() const;
};

// Direct least-squares ellipse through the points; false when fewer than 6 points, degenerate
// (collinear) or no real ellipse results.
bool fitEllipseDirect(const std::vector<Eigen::Vector2d>& points, Ellipse* out);

// The same over integer pixel positions, gathered from several ranges of one buffer.
bool fitEllipseDirect(const std::vector<cv::Point>& points,
                      const std::vector<std::pair<int, int>>& ranges, Ellipse* out);

}  // namespace dockring
