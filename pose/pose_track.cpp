#include "pose/pose_track.h"

#include <algorithm>
#include <cmath>

namespace dockring {

namespace {
// Poses kept for the closing speed: about a third of a second at 30 fps.
constexpr size_t kSpeedWindow = 10;
}  // namespace

PoseTrack::PoseTrack(const CameraModel& camera, const RingPoseOptions& options,
                     const ConcentricChoiceOptions& partner)
    : calibration_(camera), camera_(camera), options_(options), partner_(partner) {}

bool PoseTrack::matchFrame(cv::Size size, std::string* reason, bool* scaled) {
  *scaled = false;
  if (size == matched_) return true;
  if (!cameraForFrame(calibration_, size.width, size.height, &camera_, reason)) return false;
  matched_ = size;
  const bool isScaled = size != cv::Size(calibration_.width, calibration_.height);
  *scaled = isScaled && !scaledOnce_;
  scaledOnce_ = scaledOnce_ || isScaled;
  reset();
  return true;
}

std::optional<RingPose> PoseTrack::update(const cv::Mat& frame, const DetectedEllipse& ring,
                                          double seconds) {
  std::optional<RingPose> pose = estimateRingPose(frame, ring, camera_, options_);
  if (!pose) return pose;
  const bool recent = last_ && seconds - lastSeconds_ <= kMaxGapSeconds && seconds >= lastSeconds_;
  // Evidence for the branch the track follows: kept while continuity tells the two apart,
  // dropped when it cannot (the ring seen square on, a gap in the track).
  if (recent) {
    preferContinuous(*last_, /*previousAmbiguous=*/false, options_, &*pose);
    if (pose->ambiguous) evidence_ = 0;
  } else {
    evidence_ = 0;
  }
  // A settled track asks the partner only every kSettledEvery frames: the scan costs more than
  // the rest of the pose.
  const bool settled = evidence_ >= kSettledEvidence && ++sinceScan_ < kSettledEvery;
  bool heard = false;
  if (!settled) {
    sinceScan_ = 0;
    const ConcentricChoice byPartner =
        choosePoseByPartner(frame, ring.polarity, camera_, options_.ringRadius, *pose, partner_);
    heard = byPartner.heard;
    if (heard) {
      const double say = std::log((byPartner.strength[0] + 1) / (byPartner.strength[1] + 1));
      evidence_ = std::min(kMaxEvidence,
                           evidence_ + std::clamp(say, -kMaxFrameEvidence, kMaxFrameEvidence));
    }
  }
  if (evidence_ < 0) {
    std::swap(pose->solutions[0], pose->solutions[1]);
    evidence_ = -evidence_;
  }
  pose->ambiguous = evidence_ < std::log(partner_.minRatio);
  pose->choice = pose->ambiguous ? PoseChoice::None
                 : heard         ? PoseChoice::Partner
                                 : PoseChoice::Continuity;
  if (!recent) ranges_.clear();
  last_ = pose->solutions[0].pose;
  lastSeconds_ = seconds;
  ranges_.emplace_back(seconds, last_->position.norm());
  while (ranges_.size() > kSpeedWindow) ranges_.pop_front();
  return pose;
}

std::vector<std::optional<RingPose>> PoseTrack::updateAll(
    const cv::Mat& frame, const std::vector<DetectedEllipse>& ellipses, double seconds,
    bool follow) {
  std::vector<std::optional<RingPose>> poses;
  for (size_t i = 0; i < ellipses.size(); ++i) {
    if (!follow || i > 0) reset();
    poses.push_back(update(frame, ellipses[i], seconds));
  }
  return poses;
}

std::optional<double> PoseTrack::closingSpeed() const {
  if (ranges_.size() < 3) return std::nullopt;
  // Least-squares slope of range over time.
  double st = 0, sr = 0;
  for (const auto& [t, r] : ranges_) {
    st += t;
    sr += r;
  }
  const double n = static_cast<double>(ranges_.size()), mt = st / n, mr = sr / n;
  double stt = 0, str = 0;
  for (const auto& [t, r] : ranges_) {
    stt += (t - mt) * (t - mt);
    str += (t - mt) * (r - mr);
  }
  if (!(stt > 0)) return std::nullopt;
  return -str / stt;
}

void PoseTrack::reset() {
  last_.reset();
  evidence_ = 0;
  ranges_.clear();
}

}  // namespace dockring
