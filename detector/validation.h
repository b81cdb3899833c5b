// Stage 5: is a fitted ellipse real? The paper's arc score (eqs. 10-12) and, because three arcs
// almost always fit the ellipse fitted through them, a second test against the edge map: the
// share of the whole perimeter where an edge pixel with a matching gradient lies.
#pragma once

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "detector/arcs.h"
#include "detector/edges.h"
#include "detector/ellipse_geometry.h"

namespace dockring {

struct ValidationOptions {
  // T_d: an arc point is an inlier when its ray distance to the ellipse is below this (pixels).
  double inlierDistance = 2.0;
  // T_s: candidates need an arc score (share of inliers) above this.
  double minArcScore = 0.8;
  // Perimeter support: an edge pixel within this many pixels of the sampled perimeter point...
  int supportRadius = 1;
  // ... whose gradient lies within acos(supportCosine) of the ellipse normal (polarity-signed;
  // 0.92 is about 23 degrees: looser lets texture back false ellipses on cluttered images).
  double supportCosine = 0.92;
  // Two-arc candidates (half an ellipse or less seen) need at least this perimeter support.
  double minSupportTwoArcs = 0.8;
  // Ellipses with less than this share of their perimeter inside the image are rejected.
  double minInsideShare = 0.5;

  std::string Check() const;
};

// Eq. 12: share of the points of the given arcs whose |ray distance| (eq. 10) is below T_d.
// With `worstArc`, also the lowest of that share over each arc alone (0 for no arcs or an empty
// one), from the same pass.
double arcScore(const std::vector<cv::Point>& points,
                const std::vector<std::pair<int, int>>& ranges, const Ellipse& e,
                double inlierDistance, double* worstArc = nullptr);

// True when edge pixel (x, y) backs a perimeter point of outward unit normal `normal`: it is an
// edge pixel whose gradient, signed by the polarity, lies within acos(cosine) of the normal.
inline bool backsPerimeter(const EdgeMap& edges, int x, int y, double nx, double ny,
                           Polarity polarity, double cosine) {
  if (!edges.edges.ptr<uchar>(y)[x]) return false;
  const double gx = edges.dx.ptr<short>(y)[x], gy = edges.dy.ptr<short>(y)[x];
  // sqrt, not hypot: Sobel values of 8-bit images cannot overflow, and this runs per sample.
  return static_cast<int>(polarity) * (gx * nx + gy * ny) >= cosine * std::sqrt(gx * gx + gy * gy);
}

// True when an edge pixel lies within `r` pixels (a square) of (x, y), which must be at least
// `r` inside the map: most perimeter samples of a failing candidate have none, and for them
// the normal need not be computed.
inline bool edgeNear(const EdgeMap& edges, int x, int y, int r) {
  for (int dy = -r; dy <= r; ++dy) {
    const uchar* row = edges.edges.ptr<uchar>(y + dy) + x;
    for (int dx = -r; dx <= r; ++dx) {
      if (row[dx]) return true;
    }
  }
  return false;
}

struct PerimeterSupport {
  double support = 0.0;       // share of in-image perimeter samples backed by an edge pixel
  double tightSupport = 0.0;  // the same, the backing pixel being the sample's own pixel
  double insideShare = 0.0;   // share of perimeter samples inside the image
  double crossedShare = 0.0;  // share of in-image samples with an edge pixel near, none backing
};

// Samples the perimeter about once per pixel and looks for backing edge pixels. Stops early,
// with a support below `stopBelow`, once that support can no longer be reached.
PerimeterSupport perimeterSupport(const EdgeMap& edges, const Ellipse& e, Polarity polarity,
                                  const ValidationOptions& options, double stopBelow = 0.0);

// The edge pixels that back the perimeter samples of perimeterSupport (one per backed sample,
// a pixel may repeat): what the ellipse explains of the edge map.
void backingPixels(const EdgeMap& edges, const Ellipse& e, Polarity polarity,
                   const ValidationOptions& options, std::vector<cv::Point>* out);

}  // namespace dockring
