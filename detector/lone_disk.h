// Ring mode's test of a lone disk. A whole dark-inside ellipse with no concentric partner whose
// surroundings are not one face is an occluder lying across the ring (a round part, an end
// effector) rather than the ring, whose hatch its own face surrounds: the disk's rim runs over
// face, hatch and body alike. Such a candidate is passed over for the next one.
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
  // A lone disk is passed over when the median greys of 16 sectors there differ by more than
  // this (grey levels). Tuned on the hard yardstick's seeds 1 and 3, where every value from 20
  // to 60 gives the same answers; the rings answered without a partner, in full view, read
  // 13-30 on seeds 1, 2, 3, 6, 7 and the disks 42-128 (docs/hard-cases.md).
  double maxGreyRange = 40.0;
  // Only candidates in view along at least this share of their perimeter: a partly hidden
  // ring's surroundings hold what hides it.
  double minVisibleShare = 0.99;

  std::string Check() const;
};

// True when `c`, found in 8-bit `gray`, is a lone disk to pass over (LoneDiskOptions).
bool isLoneDisk(const cv::Mat& gray, const DetectedEllipse& c, const LoneDiskOptions& options);

}  // namespace dockring
