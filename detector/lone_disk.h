// Ring mode's test of a lone disk. A whole dark-inside ellipse with no concentric partner whose
// surroundings are not one face is an occluder lying across the ring (a round part, an end
// effector) rather than the ring, whose hatch its own face surrounds: the disk's rim runs over
// face, hatch and body, and the grey around it steps from one to the next. A face may be lit
// unevenly, but a plane under a distant light changes its grey smoothly around the ring (one
// cosine around it), with at most a glint's sector above that. Such a candidate is passed over
// for the next one.
#pragma once

#include <string>

#include <opencv2/core.hpp>

#include "detector/selection.h"

namespace dockring {

struct LoneDiskOptions {
  bool enabled = true;
  // The surroundings are read on the candidate scaled by this about its centre: on the face,
  // which reaches out to about 1.3 times the hatch.
  double scale = 1.15;
  // A lone disk is passed over when its surroundings' unevenness (surroundUnevenness) exceeds
  // this, in grey levels. Tuned on the hard yardstick's seeds 1 and 3 (docs/hard-cases.md):
  // the rings answered without a partner read 2-10, lit unevenly or not, and the disks 19-64.
  double maxUnevenness = 15.0;
  // Only candidates in view along at least this share of their perimeter: a partly hidden
  // ring's surroundings hold what hides it.
  double minVisibleShare = 0.99;

  std::string Check() const;
};

// How unevenly `e`'s surroundings in 8-bit `gray` (`e` scaled by `scale`) are lit: the median
// greys of 16 sectors around it, less the smooth light that fits them best (a mean plus one
// cosine around the ellipse, by least squares), and of the differences left the second
// largest, so that one glint does not count. 0 when fewer than 8 sectors lie in the frame.
double surroundUnevenness(const cv::Mat& gray, const Ellipse& e, double scale);

// True when `c`, found in 8-bit `gray`, is a lone disk to pass over (LoneDiskOptions).
bool isLoneDisk(const cv::Mat& gray, const DetectedEllipse& c, const LoneDiskOptions& options);

}  // namespace dockring
