// A docking ring drawn in code: the embedded default scene of `dockring demo`, so the first run
// needs no data. (The full simulated approach is `dockring synth`.)
#pragma once

#include <cstdint>

#include <opencv2/core.hpp>

#include "detector/ellipse_geometry.h"

namespace dockring {

struct DemoScene {
  cv::Mat image;  // CV_8UC3
  Ellipse ring;   // the true inner boundary of the ring
};

// A tilted ring on a hexagonal panel against stars, with sensor noise; deterministic per seed.
DemoScene drawDemoScene(int width, int height, uint32_t seed);

}  // namespace dockring
