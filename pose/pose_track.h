// The ring's pose over a video: the camera matched to the frames' size, the solution chosen by
// continuity with the track's last pose, and the closing speed from the recent ranges.
#pragma once

#include <deque>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "pose/concentric_choice.h"
#include "pose/ring_pose.h"

namespace dockring {

class PoseTrack {
 public:
  // `camera` must pass Check() and the options too.
  PoseTrack(const CameraModel& camera, const RingPoseOptions& options,
            const ConcentricChoiceOptions& partner = {});

  // Matches the camera to frames of `size` (see cameraForFrame); false with the reason when it
  // cannot. `scaled` becomes true on the call that first scaled the intrinsics.
  bool matchFrame(cv::Size size, std::string* reason, bool* scaled);

  // The pose of `ring` in `frame` (after matchFrame), `seconds` the frame's time. With a past
  // pose within kMaxGapSeconds, the solution nearer it continues the track's branch; the ring's
  // concentric partner (concentric_choice.h) adds its evidence for one branch or the other each
  // frame, and the preferred solution is the one the sum favours, unambiguous once the sum
  // reaches log(partner.minRatio).
  std::optional<RingPose> update(const cv::Mat& frame, const DetectedEllipse& ring, double seconds);

  // The poses of a frame's reported ellipses, one each (none where the cone gave none). Only the
  // first, with `follow` (a tracked ring), continues the track; every other one is taken alone.
  std::vector<std::optional<RingPose>> updateAll(const cv::Mat& frame,
                                                 const std::vector<DetectedEllipse>& ellipses,
                                                 double seconds, bool follow);

  // Range rate over the recent poses, metres a second, positive approaching; none with fewer
  // than three poses in the window.
  std::optional<double> closingSpeed() const;

  // Forgets the past (a cut, a new source).
  void reset();

  // Past poses older than this are not used for continuity or speed, seconds.
  static constexpr double kMaxGapSeconds = 1.0;

 private:
  CameraModel calibration_, camera_;
  cv::Size matched_;
  bool scaledOnce_ = false;
  RingPoseOptions options_;
  ConcentricChoiceOptions partner_;
  std::optional<CirclePose> last_;
  // Log-likelihood-like sum, over the track, of how much better the preferred solution
  // explains the ring's concentric partner than the other (each frame's say bounded).
  double evidence_ = 0;
  static constexpr double kMaxFrameEvidence = 1.1;  // log 3
  // Beyond this the sum stops growing, so that a few frames saying otherwise can still turn it.
  static constexpr double kMaxEvidence = 4.0;
  // A track this sure asks the partner only every kSettledEvery frames.
  static constexpr double kSettledEvidence = 1.0;
  static constexpr int kSettledEvery = 10;
  int sinceScan_ = 0;
  double lastSeconds_ = 0;
  std::deque<std::pair<double, double>> ranges_;  // (seconds, range) of the recent poses
};

}  // namespace dockring
