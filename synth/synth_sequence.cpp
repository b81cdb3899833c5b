#include "synth/synth_sequence.h"

namespace dockring {

SynthSequence::SynthSequence(const ApproachOptions& options)
    : options_(options), poses_(planApproach(options)), style_(styleForSeed(options.seed)) {}

SynthFrame SynthSequence::frame(int i) const {
  SynthFrame f;
  f.pose = poses_.at(i);
  const int w = options_.width, h = options_.height;
  f.image = renderScene(f.pose, options_.ringRadius, style_, w, h);
  if (f.pose.ringVisible) f.truth = imageOfCircle(f.pose, options_.ringRadius, w, h);
  const cv::Point2d aim =
      f.truth ? cv::Point2d(f.truth->x, f.truth->y) : cv::Point2d(w / 2.0, h / 2.0);
  f.degradation = degradationFor(options_.seed, i, {w, h}, aim);
  applyDegradation(f.degradation, options_.seed * 31u + static_cast<uint32_t>(i), &f.image);
  return f;
}

}  // namespace dockring
