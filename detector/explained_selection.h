// All-ellipses mode's uniqueness by the edge pixels each ellipse explains. Two fits of one
// outline are backed by the same pixels; two concentric rims (a coin's, a plate's) overlap by
// IoU 0.7-0.8 and are backed by different ones. An overlap alone cannot tell them apart.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "detector/edges.h"
#include "detector/selection.h"
#include "detector/validation.h"

namespace dockring {

struct ExplainedSelectionOptions {
  // Candidates overlapping a better kept one by at least this IoU face the explained-pixels test
  // (tuned on Prasad, as the two below: F 0.502, 0.501 at 0.5; docs/all-ellipses.md).
  double overlapIoU = 0.6;
  // ...and are kept when at least this share of the pixels backing them is not yet explained
  // by the ellipses kept before them (0.7 and 0.9 scored a little lower).
  double minUnexplainedShare = 0.8;
  // Candidates overlapping a kept one by at least this IoU are the same ellipse whatever backs
  // them: the two edges of a thin drawn outline are 1-2 px apart, and so are their fits.
  double duplicateIoU = 0.8;
  // ...when their perimeters also lie within this many pixels (perimeterOffset, which counts
  // both axes: about twice the gap between two concentric circles); farther apart they face the
  // explained-pixels test too, since a large plate's rims 10 px apart overlap by IoU 0.9. 0: any
  // offset, IoU alone decides. (Prasad: F 0.5067 at 8, 0.5075 at 12, 0.5036 at 16.)
  double duplicateOffset = 12.0;
  // A candidate that overlaps a kept one by duplicateIoU from farther than duplicateOffset
  // needs at least this perimeter support as well (Prasad: 0.5070 at 0.6, 0.5064 at 0.75).
  double farOverlapMinSupport = 0.7;
  // A candidate that overlaps no kept one is still dropped when less than this share of its
  // backing pixels is unexplained by all the kept ones: a fit bridging several smaller
  // outlines (a flashlight's LEDs) is backed by their pixels. 0 turns it off. (Prasad: F 0.5293
  // from 0.45 to 0.55, 0.5290 at 0.4, 0.5288 at 0.6, 0.5261 off.)
  double apartMinUnexplainedShare = 0.5;

  std::string Check() const;
};

// Buffers kept between frames.
struct ExplainedScratch {
  cv::Mat explained;                // pixels backing a kept ellipse: 1
  std::vector<cv::Point> backing;   // one candidate's backing pixels
  std::vector<cv::Point> marked;    // every pixel set in `explained`, to clear it again
  std::vector<char> explainedKept;  // per kept candidate: its pixels are marked
  std::vector<int> overlapping;     // the kept candidates one candidate overlaps
};

// Sorts best first and keeps, in that order, each candidate with support at least
// selection.minSupportAll that overlaps no kept one by overlapIoU (and is not backed mostly by
// pixels the kept ones explain), or overlaps some (none by duplicateIoU) and is backed mostly
// by pixels that none of those explains; at most selection.maxEllipses. A kept ellipse's
// pixels are gathered when a later candidate first needs them.
void keepExplaining(const SelectionOptions& selection, const ExplainedSelectionOptions& options,
                    const EdgeMap& edges, const ValidationOptions& validation,
                    std::vector<DetectedEllipse>* candidates, ExplainedScratch* scratch,
                    PolygonScratch* polygons);

}  // namespace dockring
