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

// `image` (8-bit gray, BGR or BGRA) reduced by f (a power of two, 2 or more) into gray `out`,
// each f x f block by its central 2 x 2 pixels alone: 2 of every f rows are read, a fraction of
// reduceToGray's cost on a large frame, with noise averaged over 4 pixels rather than f x f. For
// a look at a ring many reduced pixels across (a tracker's look at its ring's scale), where the
// frame's read is the cost. At f 2 it is reduceToGray's average. Other images: reduceToGray.
void sampleToGray(const cv::Mat& image, int f, cv::Mat* out);

}  // namespace dockring
