// Renders one frame of the docking approach: the ring's plane (hatch, ring face, spacecraft body
// with insulation, panels, bolts, a nozzle, a marker ring) through the frame's homography, over
// space or the Earth, 2x2 supersampled so edges are anti-aliased where the truth says.
#pragma once

#include <cstdint>

#include <opencv2/core.hpp>

#include "synth/approach.h"

namespace dockring {

struct SceneStyle {
  bool earthBehind = false;     // the bright Earth fills part of the background
  double sunAzimuth = 0.0;      // direction of the light in the ring plane, radians
  double faceBrightness = 1.0;  // ring face albedo scale (0.75 .. 1.15)
  uint32_t starSeed = 1;        // star field
};

// A style for a whole sequence, from its seed.
SceneStyle styleForSeed(uint32_t seed);

// Renders `pose` (ring of inner radius `ringRadius` metres) as an 8-bit BGR image.
cv::Mat renderScene(const ApproachPose& pose, double ringRadius, const SceneStyle& style, int width,
                    int height);

}  // namespace dockring
