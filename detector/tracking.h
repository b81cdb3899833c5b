// Ring mode over a video: search first where the ring is predicted (the last two rings, when
// they agree, extrapolated at constant velocity and scale rate; else the last ring where it was,
// for a few frames after a miss): along the predicted ellipse's normals, then by detection in a
// window about it, and the full frame only when neither finds it.
#pragma once

#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "detector/detector.h"
#include "detector/profile_search.h"

namespace dockring {

// ProfileSearchOptions with the wide first search every 6 px, at most 128 samples
// (TrackingOptions::profile).
inline ProfileSearchOptions sparseFirstSearch() {
  ProfileSearchOptions o;
  o.firstSampleSpacing = 6.0;
  o.firstMaxSamples = 128;
  return o;
}

struct TrackingOptions {
  // The search window is the predicted ring's bounding box scaled by this about its centre.
  double roiScale = 1.3;
  // Windows are at least this many pixels on each side (small rings move fast in the image).
  int minRoiSide = 96;
  // ...and reach this share of the ring's last move a frame further on every side: the motion
  // model's error grows with the motion (a ring 40 px across moving 50 px a frame at 12 MP).
  double windowMoveShare = 1.0;
  // A window covering more than this share of the frame is not worth it: search the full frame.
  double maxRoiShare = 0.6;
  // The window's answer counts only when its size is within this factor of the prediction.
  double maxSizeChange = 1.4;
  // Every this many frames the full frame is searched anyway: a track that locked onto a smaller
  // ellipse (a marker in the hatch) is corrected within that many frames.
  int fullSearchEvery = 15;
  // The search along the normals reaches this share of the predicted semi-major axis either
  // side of the prediction (plus minProfileRange pixels): room for the motion model's error.
  double profileRangeShare = 0.1;
  int minProfileRange = 4;
  // An answer along the normals backed by less than this share of its samples (a ring partly
  // hidden, or texture that happens to rise where the ring was) must keep the predicted size
  // within weakProfileSizeChange: a hidden ring keeps its size, a fit to texture rarely does.
  double firmProfileSupport = 0.9;
  double weakProfileSizeChange = 1.1;
  // ...plus this share of the ring's last move a frame: the motion model's error grows with
  // the motion.
  double profileMoveShare = 0.25;
  // Two rings a frame apart are one track when the second lies within the larger of the first's
  // semi-major axis and this share of the frame's short side of it: a ring's image motion grows
  // with the frame (a small ring at 5 MP moves further a frame than its own size).
  double maxMoveShare = 0.05;
  // After the ring was missed, its predicted place is still searched along the normals for this
  // many frames (blur, a glint, a frame without it), the reach growing by half each frame; only a
  // fresh track also tries the window, which could lock a coasting track onto the hatch marker.
  int coastFrames = 2;
  // A confirmed track that both searches about the prediction missed waits this many frames
  // before the full frame is searched (0: the same frame). A frame without the ring (a glint,
  // heavy blur) then costs only the cheap searches; a ring that jumped is found a frame later.
  int missesBeforeFullSearch = 1;
  // ...but only while the track is steady: its last two rings differ in size by at most this
  // factor a frame. A ring growing faster (a fast approach, a camera of few frames a second: 30 %
  // a frame over twelve frames of the whole approach, against 5-11 % over sixty) has left the
  // prediction's reach when both searches miss it, so the full frame is searched at once.
  double steadyScaleChange = 1.15;
  // While it waits, the whole frame gets the detector's quick look (the half-scale first look
  // whose ring stands only in full view and confirmed at full resolution): a ring the camera's
  // jolt threw out of the prediction's reach is found in that frame, at a fraction of the full
  // search's cost on a frame without the ring.
  bool quickLookWhileWaiting = true;
  // The search along the normals, its wide first search a sample every 6 px (the final every 3):
  // a tracked frame's cost is mostly that search's long profiles (7-9 % cheaper frames, the same
  // answers on the bench's sequences).
  ProfileSearchOptions profile = sparseFirstSearch();
  // The window is searched only when the normals backed at least this share of their fit (a
  // ring partly hidden does, a frame without the ring, most misses, does not), or when it
  // covers at most maxCheapWindowShare of the frame, or the ring lies within the smallest
  // window (minRoiSide): a small ring that moved further than predicted, whose window costs
  // little to search even on a frame without it. (At 480x360 the smallest window with the last
  // move's margin is 5-7 % of the frame, and a small jolted ring waited for the quick look,
  // which cannot see it: docs/large-frames.md, 2026-12-24.)
  double minWindowSupport = 0.3;
  double maxCheapWindowShare = 0.05;
  // When the window or the full search found a steady track's ring beyond the normals' reach
  // of its prediction, the next frame also searches along the normals where the course before
  // that jump leads, and a ring found there passes the jumped frame over: a camera jolt throws
  // the view for one frame, and without this the track took the throw as motion and paid a
  // window or full search or two to come back.
  bool lookBackAfterJump = true;

  std::string Check() const;
};

// How the last track() found its answer (or, with none, the last search it tried).
enum class TrackSearch {
  Full,     // the whole frame
  Window,   // detection in the predicted window
  Profile,  // along the predicted ellipse's normals
  Quick,    // the detector's quick look over the whole frame (EllipseDetector::detectQuick)
};

// "full", "window", "profile" or "quick", as the detections lines name the search.
const char* trackSearchName(TrackSearch search);

class RingTracker {
 public:
  explicit RingTracker(const DetectorOptions& detector = {}, const TrackingOptions& tracking = {});

  // The ring of this frame, in full-frame coordinates. Times add up both searches when the
  // window search failed and the full frame was searched too.
  Detection track(const cv::Mat& frame);
  // The same into `out`, reusing its ellipse list: no allocation per frame after warm-up.
  void track(const cv::Mat& frame, Detection* out);

  // Forgets the past (a cut in the video, a new source).
  void reset();

  // Detects with `options` from the next frame on, keeping the track.
  void setDetectorOptions(const DetectorOptions& options);

  // The window the last track() searched by detection, empty when it tried none, and what gave
  // the answer.
  const cv::Rect& lastWindow() const { return window_; }
  TrackSearch answeredBy() const { return answeredBy_; }
  // True when the answer came from the prediction: the window or the normals.
  bool answeredFromWindow() const {
    return answeredBy_ == TrackSearch::Window || answeredBy_ == TrackSearch::Profile;
  }

  // The arcs behind the last answer, in full-frame coordinates once shifted by arcsOffset(): the
  // detector's arcs, or the points found along the normals as four arcs, one per quarter.
  const ArcSet& arcs() const;
  cv::Point arcsOffset() const;

  // Where the next frame's ring is expected: a confirmed track's constant-velocity and
  // constant-growth step per frame, or where it was while the track coasts; none without one.
  std::optional<Ellipse> predictRing(cv::Size frame) const;
  // Where the ring is expected if the last ring's jump beyond the prediction was a jolt
  // (TrackingOptions::lookBackAfterJump): the course before it, two frames on; none otherwise.
  std::optional<Ellipse> predictBack(cv::Size frame) const;
  // Whether the window about `p` is small enough to search on any miss.
  bool cheapWindow(const Ellipse& p, cv::Size frame) const;
  // Whether `next`, `frames` frames after `previous`, is the same ring.
  bool sameTrack(const Ellipse& previous, const Ellipse& next, int frames, cv::Size frame) const;

  // The detector of the last detection (full frame or window).
  const EllipseDetector& detector() const { return detector_; }

 private:
  std::optional<cv::Rect> predictWindow(const Ellipse& predicted, cv::Size frame) const;
  // The centre's move a frame between the last two rings of the track, 0 without two.
  double lastMove() const;
  // True when the last two rings grew by at most steadyScaleChange a frame.
  bool steady() const;
  // True when semi-axis `a` is within maxSizeChange of the prediction's.
  bool sizeAgrees(double a, double predictedA) const;
  // The normals' reach about `p` for a track moving `move` px a frame, `missed` frames since
  // its last ring.
  double profileRange(const Ellipse& p, double move, int missed) const;
  bool searchProfile(const cv::Mat& frame, const Ellipse& predicted, double range,
                     Detection* result);
  bool searchWindow(const cv::Mat& frame, const Ellipse& predicted, Detection* result);
  // Along the normals where the course before the last jump leads (predictBack); true when the
  // ring is there.
  bool searchBack(const cv::Mat& frame, Detection* result);
  // The track after a frame's `result`: `predicted` with the normals' `range`, `cameBack` when
  // searchBack found it.
  void updateTrack(const Detection& result, const std::optional<Ellipse>& predicted, double range,
                   bool cameBack, cv::Size frame);

  EllipseDetector detector_;
  TrackingOptions options_;
  // The last ring found, and the one found before it, `gap_` frames earlier (more than one when
  // the track coasted over missed frames).
  std::optional<Ellipse> last_, beforeLast_;
  int gap_ = 1;
  // The track before a jump (predictBack), for the frame after it.
  struct TrackState {
    Ellipse last, beforeLast;
    int gap;
  };
  std::optional<TrackState> beforeJump_;
  bool lastOnCourse_ = false;  // the last frame's ring was found along the normals
  int missed_ = 0;             // frames since last_
  cv::Rect window_;
  TrackSearch answeredBy_ = TrackSearch::Full;
  ProfileScratch profileScratch_;
  int sinceFullSearch_ = 0;
};

}  // namespace dockring
