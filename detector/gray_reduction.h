// A large frame averaged down for the coarse path (CoarseOptions), as gray.
#pragma once

#include <opencv2/core.hpp>

namespace dockring {

// `image` averaged over f x f blocks (f a power of two) into `out`. An 8-bit BGR frame comes
// out gray, what cv::resize(INTER_AREA) then cv::cvtColor(BGR2GRAY) give within a grey level,
// read once with its colour weighed while its 2 x 2 blocks are summed (the frame is the
// coarse path's largest read); other images are averaged by cv::resize and keep their type.
// Factors above 2 are reached by halving again and again, each time within half a grey level
// of the exact block average; `scratch` holds the halves (a caller's, reused between frames).
void reduceToGray(const cv::Mat& image, int f, cv::Mat* out, cv::Mat* scratch = nullptr);

}  // namespace dockring
