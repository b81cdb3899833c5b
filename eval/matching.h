// The literature's protocol for all-ellipses detectors: a detection is right when it overlaps a
// still unmatched true ellipse with IoU >= 0.8; one-to-one; precision, recall and F over a set.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "detector/ellipse_geometry.h"

namespace dockring {

struct MatchCounts {
  int truePositives = 0;
  int detections = 0;
  int truths = 0;

  double precision() const { return detections ? double(truePositives) / detections : 0.0; }
  double recall() const { return truths ? double(truePositives) / truths : 0.0; }
  double fMeasure() const {
    const double p = precision(), r = recall();
    return p + r > 0 ? 2 * p * r / (p + r) : 0.0;
  }
  MatchCounts& operator+=(const MatchCounts& o) {
    truePositives += o.truePositives;
    detections += o.detections;
    truths += o.truths;
    return *this;
  }
};

// Matches `detections` (best first) to `truths` greedily: each detection takes the unmatched
// truth of highest IoU, if that IoU is at least `minIoU`. With `offsets`, each match's truth
// centre minus its detection centre is appended (a set annotated with another pixel origin
// shows as a constant offset).
MatchCounts matchEllipses(const std::vector<Ellipse>& detections,
                          const std::vector<Ellipse>& truths, double minIoU = 0.8,
                          std::vector<Eigen::Vector2d>* offsets = nullptr);

}  // namespace dockring
