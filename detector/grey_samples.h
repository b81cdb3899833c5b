// Greys read around an ellipse: the looks that judge a candidate by what lies inside, on and
// around it (a marker's surroundings, a hatch's inside, a lone disk's neighbourhood).
#pragma once

#include <array>

#include <opencv2/core.hpp>

#include "detector/ellipse_geometry.h"

namespace dockring {

// The mean grey of 8-bit `gray` over 32 points of `e` scaled by `scale` about its centre (points
// off the frame skipped); -1 when none is on it.
double meanGreyAt(const cv::Mat& gray, const Ellipse& e, double scale);

// The median grey of the same 32 points, or -1: labels or a glint over part of the circle leave
// it where the rest is.
double medianGreyAt(const cv::Mat& gray, const Ellipse& e, double scale);

// The median grey of each of kGreySectors equal sectors of `e` scaled by `scale` (sector k from
// parameter 2 pi k / kGreySectors to the next sector's start, 8 points each, off the frame
// skipped); -1 for a sector with no point on the frame.
constexpr int kGreySectors = 16;
std::array<double, kGreySectors> sectorMedianGreys(const cv::Mat& gray, const Ellipse& e,
                                                   double scale);

}  // namespace dockring
