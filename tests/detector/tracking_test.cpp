#include <catch2/catch.hpp>

#include "detector/tracking.h"
#include "tests/test_scenes.h"

using dockring::Ellipse;

namespace {
cv::Mat ringFrame(const Ellipse& inner) {
  cv::Mat img(480, 640, CV_8UC1, cv::Scalar(70));
  Ellipse face = inner;
  face.a *= 1.3;
  face.b *= 1.3;
  dockring::test::fillEllipse(img, face, 190);
  dockring::test::fillEllipse(img, inner, 25);
  dockring::test::addNoise(img, 3, 11);
  return img;
}
}  // namespace

TEST_CASE("the tracker searches the predicted window and falls back when the ring jumps or goes") {
  dockring::RingTracker tracker;
  Ellipse ring{200, 200, 50, 40, 0.3};
  // A smooth approach: after two agreeing frames the window answers.
  for (int i = 0; i < 6; ++i) {
    const auto d = tracker.track(ringFrame(ring));
    REQUIRE(d.ellipses.size() == 1);
    CHECK(dockring::ellipseIoU(d.ellipses[0].ellipse, ring) > 0.95);
    if (i == 2) {
      CHECK(tracker.answeredFromWindow());
      CHECK(tracker.lastWindow().area() < 640 * 480 / 2);
      CHECK(tracker.lastWindow().contains(cv::Point(int(ring.x), int(ring.y))));
    }
    ring.x += 6;
    ring.a *= 1.03;
    ring.b *= 1.03;
  }
  // The ring jumps across the frame: the window misses, the full frame finds it.
  tracker.track(ringFrame(ring));
  ring.x = 480;
  ring.y = 330;
  auto d = tracker.track(ringFrame(ring));
  CHECK_FALSE(tracker.answeredFromWindow());
  REQUIRE(d.ellipses.size() == 1);
  CHECK(dockring::ellipseIoU(d.ellipses[0].ellipse, ring) > 0.95);
  // The ring vanishes: nothing, then the next frames search the full frame.
  d = tracker.track(cv::Mat(480, 640, CV_8UC1, cv::Scalar(70)));
  CHECK(d.ellipses.empty());
  d = tracker.track(ringFrame(ring));
  CHECK_FALSE(tracker.answeredFromWindow());
  CHECK(tracker.lastWindow().area() == 0);
  REQUIRE(d.ellipses.size() == 1);
}

TEST_CASE("a confirmed track coasts over a few missed frames, then gives up") {
  dockring::TrackingOptions o;
  o.coastFrames = 2;
  dockring::RingTracker tracker({}, o);
  const Ellipse ring{300, 220, 60, 45, 0.2};
  const cv::Mat blank(480, 640, CV_8UC1, cv::Scalar(70));
  for (int i = 0; i < 3; ++i) tracker.track(ringFrame(ring));
  REQUIRE(tracker.answeredFromWindow());
  // Two frames without the ring: each still searched in a (growing) window first.
  tracker.track(blank);
  const int firstMiss = tracker.lastWindow().area();
  CHECK(firstMiss > 0);
  tracker.track(blank);
  CHECK(tracker.lastWindow().area() > firstMiss);
  // Back where it was: the window finds it and the track goes on.
  auto d = tracker.track(ringFrame(ring));
  CHECK(tracker.answeredFromWindow());
  REQUIRE(d.ellipses.size() == 1);
  CHECK(dockring::ellipseIoU(d.ellipses[0].ellipse, ring) > 0.95);
  d = tracker.track(ringFrame(ring));
  CHECK(tracker.answeredFromWindow());
  // Three misses, more than coast_frames: the next frame goes straight to the full search.
  for (int i = 0; i < 3; ++i) tracker.track(blank);
  d = tracker.track(ringFrame(ring));
  CHECK(tracker.lastWindow().area() == 0);
  CHECK_FALSE(tracker.answeredFromWindow());
  REQUIRE(d.ellipses.size() == 1);
}

TEST_CASE("a window answer is in full-frame coordinates and matches the full search") {
  dockring::RingTracker tracker;
  dockring::EllipseDetector full;
  const Ellipse ring{400, 260, 70, 55, 1.0};
  const cv::Mat frame = ringFrame(ring);
  for (int i = 0; i < 3; ++i) tracker.track(frame);
  const auto tracked = tracker.track(frame);
  REQUIRE(tracker.answeredFromWindow());
  const auto reference = full.detect(frame, dockring::DetectMode::Ring);
  REQUIRE(tracked.ellipses.size() == 1);
  REQUIRE(reference.ellipses.size() == 1);
  CHECK(dockring::ellipseIoU(tracked.ellipses[0].ellipse, reference.ellipses[0].ellipse) > 0.98);
}

TEST_CASE("TrackingOptions::Check names bad fields") {
  dockring::TrackingOptions o;
  CHECK(o.Check().empty());
  o.roiScale = 0.5;
  CHECK(o.Check().find("roi_scale") != std::string::npos);
  o = {};
  o.coastFrames = -1;
  CHECK(o.Check().find("coast_frames") != std::string::npos);
  CHECK_THROWS_AS(dockring::RingTracker({}, o), std::invalid_argument);
}
