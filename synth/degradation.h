// What makes real frames hard, applied in image space after rendering: a robot arm across the
// view, defocus, motion blur, sensor noise and JPEG artefacts. None of it moves the truth.
#pragma once

#include <cstdint>

#include <opencv2/core.hpp>

namespace dockring {

struct Degradation {
  bool occluder = false;       // a capture tool / robot arm: a thick bar from the frame's edge
  cv::Point2d armFrom, armTo;  // its axis, pixels
  double armWidth = 0;         // pixels
  double defocusSigma = 0;     // Gaussian blur sigma, 0 for none
  int motionLength = 0;        // motion blur kernel length, pixels, 0 for none
  double motionAngle = 0;      // radians
  double noiseSigma = 0;       // Gaussian sensor noise, grey levels
  int jpegQuality = 0;         // re-encoded as JPEG at this quality, 0 for none
};

// The degradation of frame `frame` of the sequence of `seed`; the arm points at `aim`.
Degradation degradationFor(uint32_t seed, int frame, cv::Size size, cv::Point2d aim);

// Applies it in place to an 8-bit BGR image.
void applyDegradation(const Degradation& d, uint32_t noiseSeed, cv::Mat* image);

}  // namespace dockring
