// EDCircles (OpenCV contrib's cv::ximgproc::EdgeDrawing) as a ring detector, for comparison on
// the same frames: its ellipses with ring mode's pick, dark inside and the largest such.
#pragma once

#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "detector/ellipse_geometry.h"

namespace dockring {

// EDCircles' circles and ellipses in an 8-bit gray image; empty when EDCircles was not built.
std::vector<Ellipse> edCirclesEllipses(const cv::Mat& gray);

// True when `gray` is darker just inside `e` (0.85 of its size) than just outside (1.15), by
// more than `margin` grey levels on average.
bool darkInside(const cv::Mat& gray, const Ellipse& e, double margin = 5.0);

// The largest dark-inside ellipse of EDCircles in `gray`, if any.
std::optional<Ellipse> edCirclesRing(const cv::Mat& gray);

}  // namespace dockring
