#include "synth/synth_sequence.h"

#include "detector/ellipse_fit.h"
#include "pose/camera_model.h"

namespace dockring {

namespace {

bool anyNonZero(const std::vector<double>& v) {
  for (double x : v) {
    if (x != 0) return true;
  }
  return false;
}

// The truth ellipse of a frame seen through a lens: the best ellipse through the distorted
// boundary (what a detector fitting edges would find).
std::optional<Ellipse> distortedTruth(const Ellipse& ideal, const Eigen::Matrix3d& k,
                                      const std::vector<double>& distortion) {
  CameraModel camera;
  camera.K = k;
  camera.distortion = distortion;
  std::vector<Eigen::Vector2d> boundary;
  for (int i = 0; i < 360; ++i) boundary.push_back(ellipsePoint(ideal, 2 * M_PI * i / 360));
  Ellipse fitted;
  if (!fitEllipseDirect(distortPixels(camera, boundary), &fitted)) return std::nullopt;
  return canonicalEllipse(fitted);
}

}  // namespace

SynthSequence::SynthSequence(const ApproachOptions& options)
    : options_(options), poses_(planApproach(options)), style_(styleForSeed(options.seed)) {
  if (anyNonZero(options.distortion) && !poses_.empty()) {
    lensMap_ = lensSampleMap(cameraMatrix(poses_.front(), options.width, options.height),
                             options.distortion, options.width, options.height);
  }
}

SynthFrame SynthSequence::frame(int i) const {
  SynthFrame f;
  f.pose = poses_.at(i);
  const int w = options_.width, h = options_.height;
  const cv::Mat* lens = lensMap_.empty() ? nullptr : &lensMap_;
  f.image = renderScene(f.pose, options_.ringRadius, style_, w, h, lens);
  if (f.pose.ringVisible) f.truth = imageOfCircle(f.pose, options_.ringRadius, w, h);
  if (f.truth && lens) {
    f.truth = distortedTruth(*f.truth, cameraMatrix(f.pose, w, h), options_.distortion);
  }
  const cv::Point2d aim =
      f.truth ? cv::Point2d(f.truth->x, f.truth->y) : cv::Point2d(w / 2.0, h / 2.0);
  f.degradation = degradationFor(options_.seed, i, {w, h}, aim);
  applyDegradation(f.degradation, options_.seed * 31u + static_cast<uint32_t>(i), &f.image);
  return f;
}

}  // namespace dockring
