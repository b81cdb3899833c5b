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

// The centre's move a frame from `before` to `last`, `gap` frames apart.
double movePerFrame(const Ellipse& before, const Ellipse& last, int gap) {
  return std::hypot(last.x - before.x, last.y - before.y) / gap;
}

// `last`, `gap` frames after `before`, carried `ahead` frames on at constant velocity and scale
// rate per frame, the growth clamped against outliers.
Ellipse extrapolated(const Ellipse& before, const Ellipse& last, int gap, int ahead) {
  Ellipse p = last;
  p.x += ahead * (last.x - before.x) / gap;
  p.y += ahead * (last.y - before.y) / gap;
  auto growth = [&](double now, double then) {
    return std::pow(std::clamp(std::pow(now / then, 1.0 / gap), 0.8, 1.25), ahead);
  };
  p.a *= growth(last.a, before.a);
  // The axes grow apart and the ellipse turns as the ring's tilt changes (20 degrees a frame
  // on a fast approach): without that a tilted ring's boundary leaves the normals' reach.
  p.b *= growth(last.b, before.b);
  p.angleRad += ahead * turnPerFrame(before, last, gap);
  return canonicalEllipse(p);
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
  beforeJump_.reset();
  lastOnCourse_ = false;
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
  // Carried over the frames missed since (the camera keeps closing while a glint hides the ring).
  return extrapolated(*beforeLast_, *last_, gap_, missed_ + 1);
}

std::optional<Ellipse> RingTracker::predictBack(cv::Size frame) const {
  if (!beforeJump_ || missed_ != 0) return std::nullopt;
  const TrackState& s = *beforeJump_;
  if (!sameTrack(s.beforeLast, s.last, s.gap, frame)) return std::nullopt;
  // Two frames on from the ring before the jump: the jumped frame is passed over.
  return extrapolated(s.beforeLast, s.last, s.gap, 2);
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
  return movePerFrame(*beforeLast_, *last_, gap_);
}

bool RingTracker::steady() const {
  if (!last_ || !beforeLast_) return false;
  return std::abs(std::log(last_->a / beforeLast_->a)) <=
         gap_ * std::log(options_.steadyScaleChange);
}

double RingTracker::profileRange(const Ellipse& p, double move, int missed) const {
  return (options_.profileRangeShare * p.a + options_.minProfileRange +
          options_.profileMoveShare * move) *
         (1.0 + 0.5 * missed);
}

bool RingTracker::searchProfile(const cv::Mat& frame, const Ellipse& p, double range,
                                Detection* result) {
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
  // After a jump the view may have come back (a jolt): the old course first, along the normals.
  // The prediction from the jump itself carries the jump on once more.
  const bool cameBack = !refresh && searchBack(frame, &result);
  bool found = cameBack;
  const double range = predicted ? profileRange(*predicted, lastMove(), missed_) : 0.0;
  double normalsSupport = 0;
  if (!found && predicted && !refresh) {
    answeredBy_ = TrackSearch::Profile;
    found = searchProfile(frame, *predicted, range, &result);
    normalsSupport = profileScratch_.support;
  }
  // A coasting track does not try the window: see TrackingOptions::coastFrames.
  if (!found && predicted && !refresh && missed_ == 0 &&
      (normalsSupport >= options_.minWindowSupport || cheapWindow(*predicted, frame.size()))) {
    answeredBy_ = TrackSearch::Window;
    found = searchWindow(frame, *predicted, &result);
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
      searchProfile(frame, *predicted, range, &result);
    }
  }
  // The total includes the search along the normals, which no stage time counts.
  result.ms.total = std::max(
      result.ms.total,
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  updateTrack(result, predicted, range, cameBack, frame.size());
}

bool RingTracker::searchBack(const cv::Mat& frame, Detection* result) {
  const std::optional<Ellipse> back = predictBack(frame.size());
  if (!back) return false;
  answeredBy_ = TrackSearch::Profile;
  const TrackState& s = *beforeJump_;
  const double move = movePerFrame(s.beforeLast, s.last, s.gap);
  return searchProfile(frame, *back, profileRange(*back, move, 1), result);
}

void RingTracker::updateTrack(const Detection& result, const std::optional<Ellipse>& predicted,
                              double range, bool cameBack, cv::Size frame) {
  const std::optional<TrackState> jump = std::move(beforeJump_);
  beforeJump_.reset();
  const bool onCourse = lastOnCourse_;
  lastOnCourse_ = !result.ellipses.empty() && answeredBy_ == TrackSearch::Profile;
  if (!result.ellipses.empty() && answeredBy_ == TrackSearch::Quick) {
    // Found by the quick look, out of the prediction's reach: a jolt throws the view for a
    // frame and it comes back, so the track's motion goes on from its last ring, as over a
    // missed frame (a view that stays thrown is found by the next frame's full search).
    ++missed_;
  } else if (!result.ellipses.empty() && cameBack) {
    // On the course before the jump: the jumped frame was a jolt, passed over as if missed.
    beforeLast_ = jump->last;
    gap_ = 2;
    last_ = result.ellipses.front().ellipse;
    missed_ = 0;
  } else if (!result.ellipses.empty()) {
    // Found about a coasting track's prediction: the track goes on. Found by the full search
    // after misses: the same track when it lies where the track could have gone, else a new
    // one, to be confirmed by the next frame.
    const Ellipse& ring = result.ellipses.front().ellipse;
    const bool continues = missed_ == 0 || answeredBy_ != TrackSearch::Full ||
                           (last_ && sameTrack(*last_, ring, missed_ + 1, frame));
    // Found by the window or the full search beyond the normals' reach of a steady track's
    // prediction: a jolt's or a real jump's; the next frame also looks along the old course.
    // Only from a course the normals followed: a ring the last frame found by a jump of its own
    // (a jolt after a missed frame) is no course to come back to.
    if (options_.lookBackAfterJump && continues && predicted && missed_ == 0 && steady() &&
        onCourse && std::hypot(ring.x - predicted->x, ring.y - predicted->y) > range) {
      beforeJump_ = TrackState{*last_, *beforeLast_, gap_};
    }
    beforeLast_ = continues ? last_ : std::nullopt;
    gap_ = missed_ + 1;
    last_ = ring;
    missed_ = 0;
  } else {
    ++missed_;
  }
}

}  // namespace dockring
