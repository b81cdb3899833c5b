// Renders one frame of the docking approach: the ring's plane (hatch, ring face, spacecraft body
// with insulation, panels, bolts, a nozzle, a marker ring) through the frame's homography, over
// space or the Earth, 2x2 supersampled so edges are anti-aliased where the truth says.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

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

// Renders `pose` (ring of inner radius `ringRadius` metres) as an 8-bit BGR image. With
// `idealOfSample` (CV_64FC2, 2 height x 2 width: the ideal pinhole pixel of each 2x2 sub-sample,
// row 2y + j, column 2x + i), the frame is seen through the lens that map describes.
cv::Mat renderScene(const ApproachPose& pose, double ringRadius, const SceneStyle& style, int width,
                    int height, const cv::Mat* idealOfSample = nullptr);

// The map renderScene needs for a lens of OpenCV `distortion` coefficients and intrinsics k.
cv::Mat lensSampleMap(const Eigen::Matrix3d& k, const std::vector<double>& distortion, int width,
                      int height);

}  // namespace dockring
