// Writing a plot image: the one place that turns OpenCV's write failures into an error line.
#pragma once

#include <string>

#include <opencv2/core.hpp>

namespace dockring {

// Writes `image` to `path` (the format from its extension); false with `error` naming the path.
bool writePlotImage(const cv::Mat& image, const std::string& path, std::string* error);

}  // namespace dockring
