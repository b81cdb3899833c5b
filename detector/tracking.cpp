#include "detector/tracking.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace dockring {

namespace {

// The axis direction's change a frame from `before` to `now`, `gap` frames apart; none when
// either is nearly a circle, whose axis direction means nothing.
double turnPerFrame(const Ellipse& before, const Ellipse& now, int gap) {
  constexpr double kMinFlattening = 0.1;
  if (1 - before.b / before.a < kMinFlattening || 1 - now.b / now.a < kMinFlattening) return 0;
  // Axis directions are defined modulo pi: the change is taken in (-pi/2, pi/2].
  const double turn = std::remainder(now.angleRad - before.angleRad, M_PI);
  return std::clamp(turn / gap, -0.5, 0.5);
}

}  // namespace

std::string TrackingOptions::Check() const {
  if (!(roiScale >= 1.0)) return "tracking.roi_scale must be >= 1";
  if (minRoiSide < 16) return "tracking.min_roi_side must be >= 16";
  if (!(windowMoveShare >= 0 && windowMoveShare <= 4))
    return "tracking.window_move_share must be in [0, 4]";
  if (!(maxRoiShare > 0 && maxRoiShare <= 1)) return "tracking.max_roi_share must be in (0, 1]";
  if (!(maxSizeChange > 1)) return "tracking.max_size_change must be > 1";
  if (fullSearchEvery < 1) return "tracking.full_search_every must be >= 1";
  if (coastFrames < 0) return "tracking.coast_frames must be >= 0";
  if (!(profileRangeShare >= 0 && profileRangeShare <= 1))
    return "tracking.profile_range_share must be in [0, 1]";
  if (minProfileRange < 1) return "tracking.min_profile_range must be >= 1";
  if (!(profileMoveShare >= 0 && profileMoveShare <= 2))
    return "tracking.profile_move_share must be in [0, 2]";
  if (!(firmProfileSupport >= 0 && firmProfileSupport <= 1))
    return "tracking.firm_profile_support must be in [0, 1]";
  if (!(weakProfileSizeChange >= 1)) return "tracking.weak_profile_size_change must be >= 1";
  if (!(maxMoveShare >= 0 && maxMoveShare <= 1)) return "tracking.max_move_share must be in [0, 1]";
  if (!(minWindowSupport >= 0 && minWindowSupport <= 1))
    return "tracking.min_window_support must be in [0, 1]";
  if (missesBeforeFullSearch < 0) return "tracking.misses_before_full_search must be >= 0";
  if (!(steadyScaleChange >= 1)) return "tracking.steady_scale_change must be >= 1";
  if (!(maxCheapWindowShare >= 0 && maxCheapWindowShare <= 1))
    return "tracking.max_cheap_window_share must be in [0, 1]";
  return profile.Check();
}

RingTracker::RingTracker(const DetectorOptions& detector, const TrackingOptions& tracking)
    : detector_(detector), options_(tracking) {
  const std::string problem = options_.Check();
  if (!problem.empty()) throw std::invalid_argument(problem);
}

void RingTracker::reset() {
  last_.reset();
  beforeLast_.reset();
  gap_ = 1;
  missed_ = 0;
  sinceFullSearch_ = 0;
}

void RingTracker::setDetectorOptions(const DetectorOptions& options) {
  detector_ = EllipseDetector(options);
}

bool RingTracker::sameTrack(const Ellipse& previous, const Ellipse& next, int frames,
                            cv::Size frame) const {
  const double reach =
      std::max(previous.a, options_.maxMoveShare * std::min(frame.width, frame.height));
  return std::abs(std::log(next.a / previous.a)) <= frames * std::log(options_.maxSizeChange) &&
         std::hypot(next.x - previous.x, next.y - previous.y) <= frames * reach;
}

std::optional<Ellipse> RingTracker::predictRing(cv::Size frame) const {
  // Only a confirmed track is followed: two rings in a row of about one size and place. A single
  // wrong answer (a marker inside the hatch) then cannot steer the next search. A confirmed
  // track that misses is still looked for, for a few frames.
  if (!last_ || !beforeLast_ || missed_ > options_.coastFrames) return std::nullopt;
  if (!sameTrack(*beforeLast_, *last_, gap_, frame)) return std::nullopt;
  // Constant velocity and constant scale rate per frame, carried over the frames missed since
  // (the camera keeps closing while a glint hides the ring), the growth clamped against outliers.
  const int ahead = missed_ + 1;
  Ellipse p = *last_;
  p.x += ahead * (last_->x - beforeLast_->x) / gap_;
  p.y += ahead * (last_->y - beforeLast_->y) / gap_;
  auto growth = [&](double now, double before) {
    return std::pow(std::clamp(std::pow(now / before, 1.0 / gap_), 0.8, 1.25), ahead);
  };
  p.a *= growth(last_->a, beforeLast_->a);
  // The axes grow apart and the ellipse turns as the ring's tilt changes (20 degrees a frame
  // on a fast approach): without that a tilted ring's boundary leaves the normals' reach.
  p.b *= growth(last_->b, beforeLast_->b);
  p.angleRad += ahead * turnPerFrame(*beforeLast_, *last_, gap_);
  return canonicalEllipse(p);
}

std::optional<cv::Rect> RingTracker::predictWindow(const Ellipse& p, cv::Size frame) const {
  // Half extents of the ellipse's bounding box.
  const double ca = std::cos(p.angleRad), sa = std::sin(p.angleRad);
  const double hx = std::hypot(p.a * ca, p.b * sa), hy = std::hypot(p.a * sa, p.b * ca);
  const double margin = options_.windowMoveShare * lastMove();
  const double halfW = std::max(options_.roiScale * hx, options_.minRoiSide / 2.0) + margin;
  const double halfH = std::max(options_.roiScale * hy, options_.minRoiSide / 2.0) + margin;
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

bool RingTracker::cheapWindow(const Ellipse& p, cv::Size frame) const {
  const std::optional<cv::Rect> window = predictWindow(p, frame);
  // A ring within the smallest window is too small for the quick look that follows a miss: its
  // window is the one search that finds it before the full frame is searched.
  const bool smallRing = options_.roiScale * p.a <= options_.minRoiSide / 2.0;
  return window && (smallRing || window->area() <= options_.maxCheapWindowShare * frame.area());
}

bool RingTracker::sizeAgrees(double a, double predictedA) const {
  return std::abs(std::log(a / predictedA)) <= std::log(options_.maxSizeChange);
}

const char* trackSearchName(TrackSearch search) {
  switch (search) {
    case TrackSearch::Window:
      return "window";
    case TrackSearch::Profile:
      return "profile";
    case TrackSearch::Quick:
      return "quick";
    case TrackSearch::Full:
      break;
  }
  return "full";
}

const ArcSet& RingTracker::arcs() const {
  return answeredBy_ == TrackSearch::Profile ? profileScratch_.arcs : detector_.arcs();
}

cv::Point RingTracker::arcsOffset() const {
  return answeredBy_ == TrackSearch::Window ? window_.tl() : cv::Point();
}

double RingTracker::lastMove() const {
  if (!last_ || !beforeLast_) return 0.0;
  return std::hypot(last_->x - beforeLast_->x, last_->y - beforeLast_->y) / gap_;
}

bool RingTracker::steady() const {
  if (!last_ || !beforeLast_) return false;
  return std::abs(std::log(last_->a / beforeLast_->a)) <=
         gap_ * std::log(options_.steadyScaleChange);
}

bool RingTracker::searchProfile(const cv::Mat& frame, const Ellipse& p, Detection* result) {
  const double move = lastMove();
  const double range = (options_.profileRangeShare * p.a + options_.minProfileRange +
                        options_.profileMoveShare * move) *
                       (1.0 + 0.5 * missed_);
  result->ellipses.resize(1);
  DetectedEllipse& found = result->ellipses[0];
  const DetectorOptions& d = detector_.options();
  const bool fitted = searchAlongNormals(frame, p, Polarity::DarkInside, range, options_.profile,
                                         d.fit, d.validation, &profileScratch_, &found);
  // A weakly backed answer is held to a tighter size bar than sizeAgrees'.
  const double sizeBar = found.support < options_.firmProfileSupport
                             ? std::min(options_.weakProfileSizeChange, options_.maxSizeChange)
                             : options_.maxSizeChange;
  if (!fitted || std::abs(std::log(found.ellipse.a / p.a)) > std::log(sizeBar) ||
      std::hypot(found.ellipse.x - p.x, found.ellipse.y - p.y) > range) {
    result->ellipses.clear();
    return false;
  }
  return true;
}

bool RingTracker::searchWindow(const cv::Mat& frame, const Ellipse& p, Detection* result) {
  const std::optional<cv::Rect> window = predictWindow(p, frame.size());
  if (!window) return false;
  window_ = *window;
  const StageTimes spent = result->ms;
  detector_.detect(frame(*window), DetectMode::Ring, result);
  addStageTimes(spent, &result->ms);
  for (auto& e : result->ellipses) {
    e.ellipse.x += window->x;
    e.ellipse.y += window->y;
  }
  // Only the predicted ring counts: a smaller ellipse inside the window (a marker in the
  // hatch) must not capture the track.
  if (!result->ellipses.empty() && sizeAgrees(result->ellipses[0].ellipse.a, p.a)) {
    return true;
  }
  result->ellipses.clear();
  return false;
}

Detection RingTracker::track(const cv::Mat& frame) {
  Detection result;
  track(frame, &result);
  return result;
}

void RingTracker::track(const cv::Mat& frame, Detection* out) {
  Detection& result = *out;
  const auto start = std::chrono::steady_clock::now();
  const std::optional<Ellipse> predicted = predictRing(frame.size());
  const bool refresh = ++sinceFullSearch_ >= options_.fullSearchEvery;
  window_ = cv::Rect();
  result.ellipses.clear();
  result.ms = {};
  bool found = false;
  if (predicted && !refresh) {
    answeredBy_ = TrackSearch::Profile;
    found = searchProfile(frame, *predicted, &result);
    // A coasting track does not try the window: see TrackingOptions::coastFrames.
    if (!found && missed_ == 0 &&
        (profileScratch_.support >= options_.minWindowSupport ||
         cheapWindow(*predicted, frame.size()))) {
      answeredBy_ = TrackSearch::Window;
      found = searchWindow(frame, *predicted, &result);
    }
  }
  const bool waitForFull =
      predicted && !refresh && missed_ < options_.missesBeforeFullSearch && steady();
  if (!found && waitForFull && options_.quickLookWhileWaiting) {
    answeredBy_ = TrackSearch::Quick;
    const StageTimes spent = result.ms;
    // A jolt throws the view, not the ring's size: the quick look may take an unpaired ring
    // of the track's size.
    const double a = predicted->a, change = options_.maxSizeChange;
    found = detector_.detectQuick(frame, &result, std::make_pair(a / change, a * change));
    addStageTimes(spent, &result.ms);
  }
  if (!found && !waitForFull) {
    answeredBy_ = TrackSearch::Full;
    sinceFullSearch_ = 0;
    const StageTimes spent = result.ms;
    detector_.detect(frame, DetectMode::Ring, &result);
    addStageTimes(spent, &result.ms);
    // The periodic full search missing a confirmed track (a blurred or faint frame) does not end
    // it: the normals may still find the ring where it was predicted.
    if (result.ellipses.empty() && predicted && refresh) {
      answeredBy_ = TrackSearch::Profile;
      searchProfile(frame, *predicted, &result);
    }
  }
  // The total includes the search along the normals, which no stage time counts.
  result.ms.total = std::max(
      result.ms.total,
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  if (!result.ellipses.empty() && answeredBy_ == TrackSearch::Quick) {
    // Found by the quick look, out of the prediction's reach: a jolt throws the view for a
    // frame and it comes back, so the track's motion goes on from its last ring, as over a
    // missed frame (a view that stays thrown is found by the next frame's full search).
    ++missed_;
  } else if (!result.ellipses.empty()) {
    // Found about a coasting track's prediction: the track goes on. Found by the full search
    // after misses: the same track when it lies where the track could have gone, else a new
    // one, to be confirmed by the next frame.
    const Ellipse& ring = result.ellipses.front().ellipse;
    const bool continues = missed_ == 0 || answeredBy_ != TrackSearch::Full ||
                           (last_ && sameTrack(*last_, ring, missed_ + 1, frame.size()));
    beforeLast_ = continues ? last_ : std::nullopt;
    gap_ = missed_ + 1;
    last_ = ring;
    missed_ = 0;
  } else {
    ++missed_;
  }
}

}  // namespace dockring
