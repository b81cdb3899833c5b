// Ring mode over a video: search first around where the ring is predicted (the last two rings,
// when they agree, extrapolated at constant velocity and scale rate; else the last ring where
// it was, for a few frames after a miss), and the full frame only when it is not there.
#pragma once

#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "detector/detector.h"

namespace dockring {

struct TrackingOptions {
  // The search window is the predicted ring's bounding box scaled by this about its centre.
  double roiScale = 1.3;
  // Windows are at least this many pixels on each side (small rings move fast in the image).
  int minRoiSide = 96;
  // A window covering more than this share of the frame is not worth it: search the full frame.
  double maxRoiShare = 0.6;
  // The window's answer counts only when its size is within this factor of the prediction.
  double maxSizeChange = 1.4;
  // Every this many frames the full frame is searched anyway: a track that locked onto a smaller
  // ellipse (a marker in the hatch) is corrected within that many frames.
  int fullSearchEvery = 15;
  // After the ring was missed, its last place is still searched first for this many frames
  // (blur, a glint), the window growing by a quarter each frame. Off by default: on the bundled
  // clip a coasting track lost 2.4 points of found rate to the hatch marker (86.3 % against
  // 88.7 % in full search), though it halves the time on clips that lose the ring often.
  int coastFrames = 0;

  std::string Check() const;
};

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

  // The window the last track() searched first, empty when it went straight to the full frame,
  // and whether the answer came from it.
  const cv::Rect& lastWindow() const { return window_; }
  bool answeredFromWindow() const { return fromWindow_; }

  // The detector of the last search; its arcs() are in that search's coordinates (the window's
  // when answeredFromWindow()).
  const EllipseDetector& detector() const { return detector_; }

 private:
  std::optional<Ellipse> predictRing() const;
  std::optional<cv::Rect> predictWindow(const Ellipse& predicted, cv::Size frame) const;

  EllipseDetector detector_;
  TrackingOptions options_;
  std::optional<Ellipse> last_,
      beforeLast_;  // the last ring found, and the one in the frame before
  int missed_ = 0;  // frames since last_
  cv::Rect window_;
  bool fromWindow_ = false;
  int sinceFullSearch_ = 0;
};

}  // namespace dockring
