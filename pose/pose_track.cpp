#include "pose/pose_track.h"

namespace dockring {

namespace {
// Poses kept for the closing speed: about a third of a second at 30 fps.
constexpr size_t kSpeedWindow = 10;
}  // namespace

PoseTrack::PoseTrack(const CameraModel& camera, const RingPoseOptions& options)
    : calibration_(camera), camera_(camera), options_(options) {}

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
  if (recent) preferContinuous(*last_, lastAmbiguous_, options_, &*pose);
  if (!recent) ranges_.clear();
  last_ = pose->solutions[0].pose;
  lastAmbiguous_ = pose->ambiguous;
  lastSeconds_ = seconds;
  ranges_.emplace_back(seconds, last_->position.norm());
  while (ranges_.size() > kSpeedWindow) ranges_.pop_front();
  return pose;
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
  ranges_.clear();
}

}  // namespace dockring
