// A defocused ring's boundary, corrected for its neighbour. Blurred, the hatch's edge and the
// face's outer edge a few pixels beyond it overlap: the stronger one pulls the other's gradient
// peak away from itself, so the fitted ellipse comes out up to 3 px small where the face is
// thin (its minor axis). Along the ring's normals the intensity is fitted by the model of two
// blurred steps, and the ring refitted where the model says the found edge is off its step.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "detector/selection.h"

namespace dockring {

struct BlurCorrectionOptions {
  // Turns the correction off.
  bool enabled = true;
  // Profiles taken round the ring (the blur is estimated on a quarter of them).
  int normals = 48;
  // No correction when the estimated blur (the edge's Gaussian sigma, the detector's own
  // smoothing included) is below this many pixels: a sharp edge's peak is where it is.
  double minSigma = 2.0;
  // Each step may lie at most this many pixels from where it was found.
  double maxShift = 4.0;

  std::string Check() const;
};

// Buffers kept between frames.
struct BlurScratch {
  // One normal's profile: samples at s = first + j * 0.5 px along n from p, and where the
  // partner's step was found (w, signed).
  struct Normal {
    Eigen::Vector2d p, n;
    double w = 0;
    double first = 0;
    int begin = -1, count = 0;   // into profile (-1 until sampled)
    int index = 0;               // of the options.normals round the ring
    int sums = 0;                // into sum and sumSq (count + 1 of each)
    double curvatureRadius = 0;  // of the ring at p
  };
  std::vector<Normal> normals;
  std::vector<float> profile;
  std::vector<double> sum, sumSq;  // running sums of each profile
  std::vector<Eigen::Vector2d> points, kept;
  std::vector<double> sigmas, residuals, sorted;
  std::vector<std::pair<int, double>> biases;   // (normal, bias)
  std::array<std::vector<double>, 2> stepCdfs;  // a descent's tables, one per step
};

// The blur of `ring`'s boundary in `gray` (8-bit), estimated by fitting two blurred steps (the
// boundary and its concentric partner, ring.partnerScale) along its normals; when it is at
// least options.minSigma, ring.ellipse is moved by the bias the model puts on the edge's
// gradient peak (its partner's pull, its own curvature) and refitted. Returns the blur's sigma
// (a quick estimate when that is well under options.minSigma, with no fit), or 0 when the ring
// has no partner or too few normals lie inside the image.
double correctForBlur(const cv::Mat& gray, const BlurCorrectionOptions& options,
                      BlurScratch* scratch, DetectedEllipse* ring);

}  // namespace dockring
