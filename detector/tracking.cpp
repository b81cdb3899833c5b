#include "detector/tracking.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dockring {

std::string TrackingOptions::Check() const {
  if (!(roiScale >= 1.0)) return "tracking.roi_scale must be >= 1";
  if (minRoiSide < 16) return "tracking.min_roi_side must be >= 16";
  if (!(maxRoiShare > 0 && maxRoiShare <= 1)) return "tracking.max_roi_share must be in (0, 1]";
  if (!(maxSizeChange > 1)) return "tracking.max_size_change must be > 1";
  if (fullSearchEvery < 1) return "tracking.full_search_every must be >= 1";
  if (coastFrames < 0) return "tracking.coast_frames must be >= 0";
  return "";
}

RingTracker::RingTracker(const DetectorOptions& detector, const TrackingOptions& tracking)
    : detector_(detector), options_(tracking) {
  const std::string problem = options_.Check();
  if (!problem.empty()) throw std::invalid_argument(problem);
}

void RingTracker::reset() {
  last_.reset();
  beforeLast_.reset();
  missed_ = 0;
  sinceFullSearch_ = 0;
}

std::optional<Ellipse> RingTracker::predictRing() const {
  // Only a confirmed track is followed: two rings in a row of about one size and place. A single
  // wrong answer (a marker inside the hatch) then cannot steer the next search. A confirmed
  // track that misses is still looked for where it was, for a few frames.
  if (!last_ || !beforeLast_ || missed_ > options_.coastFrames) return std::nullopt;
  if (std::abs(std::log(last_->a / beforeLast_->a)) > std::log(options_.maxSizeChange) ||
      std::hypot(last_->x - beforeLast_->x, last_->y - beforeLast_->y) > last_->a) {
    return std::nullopt;
  }
  Ellipse p = *last_;
  if (missed_ == 0) {
    // Constant velocity and constant scale rate, the growth clamped against outliers.
    p.x += last_->x - beforeLast_->x;
    p.y += last_->y - beforeLast_->y;
    const double growth = std::clamp(last_->a / beforeLast_->a, 0.8, 1.25);
    p.a *= growth;
    p.b *= growth;
  }
  return p;
}

std::optional<cv::Rect> RingTracker::predictWindow(const Ellipse& p, cv::Size frame) const {
  // Half extents of the ellipse's bounding box.
  const double ca = std::cos(p.angleRad), sa = std::sin(p.angleRad);
  const double hx = std::hypot(p.a * ca, p.b * sa), hy = std::hypot(p.a * sa, p.b * ca);
  // A coasting prediction is less sure each frame: a wider window.
  const double scale = options_.roiScale * (1.0 + 0.25 * missed_);
  const double halfW = std::max(scale * hx, options_.minRoiSide / 2.0);
  const double halfH = std::max(scale * hy, options_.minRoiSide / 2.0);
  const cv::Rect window = cv::Rect(cv::Point(static_cast<int>(std::floor(p.x - halfW)),
                                             static_cast<int>(std::floor(p.y - halfH))),
                                   cv::Point(static_cast<int>(std::ceil(p.x + halfW)),
                                             static_cast<int>(std::ceil(p.y + halfH)))) &
                          cv::Rect(cv::Point(0, 0), frame);
  if (window.area() <= 0 || window.area() > options_.maxRoiShare * frame.area()) {
    return std::nullopt;
  }
  return window;
}

Detection RingTracker::track(const cv::Mat& frame) {
  Detection result;
  track(frame, &result);
  return result;
}

void RingTracker::track(const cv::Mat& frame, Detection* out) {
  Detection& result = *out;
  const std::optional<Ellipse> predicted = predictRing();
  const bool refresh = ++sinceFullSearch_ >= options_.fullSearchEvery;
  const std::optional<cv::Rect> window =
      predicted && !refresh ? predictWindow(*predicted, frame.size()) : std::nullopt;
  window_ = window.value_or(cv::Rect());
  fromWindow_ = false;
  result.ellipses.clear();
  result.ms = {};
  if (window) {
    detector_.detect(frame(*window), DetectMode::Ring, &result);
    for (auto& e : result.ellipses) {
      e.ellipse.x += window->x;
      e.ellipse.y += window->y;
    }
    // Only the predicted ring counts: a smaller ellipse inside the window (a marker in the
    // hatch) must not capture the track.
    // A coasting track has no fresh size to go by: there the answer must match it closer
    // (half the log range), or the ring face's outer rim, 1.3x larger, could take over.
    const double range = std::log(options_.maxSizeChange) * (missed_ > 0 ? 0.5 : 1.0);
    fromWindow_ = !result.ellipses.empty() &&
                  std::abs(std::log(result.ellipses[0].ellipse.a / predicted->a)) < range;
  }
  if (!fromWindow_) {
    sinceFullSearch_ = 0;
    const StageTimes spent = result.ms;
    detector_.detect(frame, DetectMode::Ring, &result);
    result.ms.edges += spent.edges;
    result.ms.arcs += spent.arcs;
    result.ms.grouping += spent.grouping;
    result.ms.fit += spent.fit;
    result.ms.validate += spent.validate;
    result.ms.refine += spent.refine;
    result.ms.total += spent.total;
  }
  if (!result.ellipses.empty()) {
    // Found in the window of a coasting track: the track goes on. Found by the full search
    // after misses: a new track, to be confirmed by the next frame.
    beforeLast_ = missed_ == 0 || fromWindow_ ? last_ : std::nullopt;
    last_ = result.ellipses.front().ellipse;
    missed_ = 0;
  } else {
    ++missed_;
  }
}

}  // namespace dockring
