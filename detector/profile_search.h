// Tracking's fast path: when the ring's place is predicted to within a few pixels, its boundary
// is looked for along the predicted ellipse's normals, one short intensity profile per perimeter
// sample, and refitted. That reads a few thousand pixels where edge detection over a window reads
// every one of them, and it needs no arcs: an ellipse only partly seen still gets its points.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "detector/arcs.h"
#include "detector/ellipse_fit.h"
#include "detector/selection.h"
#include "detector/validation.h"

namespace dockring {

struct ProfileSearchOptions {
  // Perimeter samples are about this many pixels apart (24 to 512 samples an ellipse).
  double sampleSpacing = 3.0;
  // The first, wide search's samples are this many pixels apart: its fit has only to bring the
  // final search within refine_range of the boundary, and its profiles are the longest. Sparser
  // costs fewer answers on small rings (a band broken by 60 degrees was taken for the ring on 6
  // of 100 noise draws at 6 px, on none at 3 px), so only the tracker's search is sparser.
  double firstSampleSpacing = 3.0;
  // ...and at most this many (24 to 512): the first fit of a large ring needs no more points to
  // bring the final search within refine_range, and its profiles, up to 129 samples each, are
  // most of a search's reading (512 of them on a 5 MP ring of semi-major axis 800 px).
  int firstMaxSamples = 512;
  // Smallest rise of intensity across the boundary, I(s + 1) - I(s - 1) in gray levels, that
  // counts as an edge: about Canny's low threshold (60 on the Sobel scale) over four.
  double minContrast = 12.0;
  // The refit is accepted when at least this share of the samples inside the image found an edge
  // within T_d of it (the detector's two-arc candidates need 0.8 of perimeter support).
  double minSupport = 0.75;
  // ... and at least this share of the samples lies inside the image.
  double minInsideShare = 0.5;
  // The final search runs this many pixels either side of the first refit.
  int refineRange = 3;

  std::string Check() const;
};

// Buffers kept between frames: after warm-up a search allocates nothing.
struct ProfileScratch {
  std::vector<Eigen::Vector2d> points;  // edge points found, sub-pixel
  std::vector<Eigen::Vector2d> kept;    // the inliers of a fit
  std::vector<uint8_t> quadrant;        // the perimeter quarter of each point (ArcQuadrant)
  std::vector<float> profile;           // intensities along one normal
  std::vector<float> residuals;         // |ray distance| of each point to a fit
  ArcSet arcs;                          // the final points as four arcs, one per quarter
  double support = 0;  // the last search's support, accepted or not (0 when no fit was made)
};

// Image of the ring's inner boundary near `predicted`: along each normal, out to `range` pixels
// either side (at most 64), the strongest edge of `polarity` in `image` (8-bit gray, BGR or BGRA;
// any other type returns false), an outlier-trimmed direct fit to those edges, then the same search
// options.refineRange pixels about that fit. True, with `out` filled (support and tight support
// are the shares of samples within T_d and T_d / 2 of the final fit), when the fit is an
// acceptable ellipse by `fit` with options.minSupport; scratch->arcs holds its points.
// scratch->support says how near a miss came: a ring partly hidden still backs part of the fit.
bool searchAlongNormals(const cv::Mat& image, const Ellipse& predicted, Polarity polarity,
                        double range, const ProfileSearchOptions& options, const FitOptions& fit,
                        const ValidationOptions& validation, ProfileScratch* scratch,
                        DetectedEllipse* out);

// Edge points of an ellipse already found, for a fit that needs points rather than a decision
// (the pose): one pass of the search above along the normals of `found`, `range` pixels either
// side, trimmed to the inliers of its direct fit (within max(T_d, 3 x the median residual)).
// The points are left in scratch->kept; returns how many (0 when the fit fails).
int edgePointsAlongNormals(const cv::Mat& image, const Ellipse& found, Polarity polarity,
                           double range, const ProfileSearchOptions& options, double inlierDistance,
                           ProfileScratch* scratch);

}  // namespace dockring
