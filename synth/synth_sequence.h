// A whole simulated approach, frame by frame: what `dockring synth` writes and what a live
// simulated camera would stream.
#pragma once

#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "detector/ellipse_geometry.h"
#include "synth/approach.h"
#include "synth/degradation.h"
#include "synth/scene_renderer.h"

namespace dockring {

struct SynthFrame {
  cv::Mat image;                 // 8-bit BGR
  std::optional<Ellipse> truth;  // the inner ring boundary, none on a negative frame
  ApproachPose pose;
  Degradation degradation;
};

class SynthSequence {
 public:
  explicit SynthSequence(const ApproachOptions& options);

  int size() const { return static_cast<int>(poses_.size()); }
  const ApproachOptions& options() const { return options_; }

  // Renders frame i (0 <= i < size()); deterministic.
  SynthFrame frame(int i) const;

 private:
  ApproachOptions options_;
  std::vector<ApproachPose> poses_;
  SceneStyle style_;
  cv::Mat lensMap_;  // renderScene's sample map when options.distortion is set
};

}  // namespace dockring
