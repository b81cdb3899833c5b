#include <cmath>
#include <tuple>

#include <catch2/catch.hpp>

#include "detector/tracking.h"
#include "tests/test_scenes.h"

using dockring::Ellipse;

namespace {
cv::Mat ringFrame(const Ellipse& inner) {
  return dockring::test::ringScene({640, 480}, inner, 3, 11);
}

// Four frames of `ring` moving 6 px a frame to the right: a confirmed track, on the normals.
void trackOnCourse(dockring::RingTracker* tracker, Ellipse* ring) {
  for (int i = 0; i < 4; ++i) {
    tracker->track(ringFrame(*ring));
    ring->x += 6;
  }
}
}  // namespace

using dockring::TrackSearch;

TEST_CASE(
    "the tracker follows the prediction along its normals, and falls back when the ring "
    "jumps or goes") {
  dockring::RingTracker tracker;
  Ellipse ring{200, 200, 50, 40, 0.3};
  // A smooth approach: after two agreeing frames the search along the normals answers.
  for (int i = 0; i < 6; ++i) {
    const auto d = tracker.track(ringFrame(ring));
    REQUIRE(d.ellipses.size() == 1);
    CHECK(dockring::ellipseIoU(d.ellipses[0].ellipse, ring) > 0.95);
    CHECK(tracker.answeredBy() == (i < 2 ? TrackSearch::Full : TrackSearch::Profile));
    ring.x += 6;
    ring.a *= 1.03;
    ring.b *= 1.03;
  }
  // The ring jumps across the frame: nothing backs the prediction, so no window is tried and
  // the full search waits a frame (missesBeforeFullSearch); the quick look over the whole frame
  // finds it meanwhile. The track's motion goes on from its last ring, so where the ring stays
  // the next frame's full search finds it.
  tracker.track(ringFrame(ring));
  ring.x = 480;
  ring.y = 330;
  auto d = tracker.track(ringFrame(ring));
  CHECK(tracker.answeredBy() == TrackSearch::Quick);
  CHECK(tracker.lastWindow().area() == 0);
  REQUIRE(d.ellipses.size() == 1);
  CHECK(dockring::ellipseIoU(d.ellipses[0].ellipse, ring) > 0.95);
  d = tracker.track(ringFrame(ring));
  CHECK(tracker.answeredBy() == TrackSearch::Full);
  REQUIRE(d.ellipses.size() == 1);
  CHECK(dockring::ellipseIoU(d.ellipses[0].ellipse, ring) > 0.95);
  // The ring vanishes for three frames, more than coastFrames: the first is searched about the
  // prediction only, the next in full too, and when it is back the full search finds it.
  for (int i = 0; i < 3; ++i) tracker.track(ringFrame(ring));
  const cv::Mat blank(480, 640, CV_8UC1, cv::Scalar(70));
  d = tracker.track(blank);
  CHECK(d.ellipses.empty());
  CHECK(tracker.answeredBy() != TrackSearch::Full);
  d = tracker.track(blank);
  CHECK(d.ellipses.empty());
  CHECK(tracker.answeredBy() == TrackSearch::Full);
  tracker.track(blank);
  d = tracker.track(ringFrame(ring));
  CHECK(tracker.answeredBy() == TrackSearch::Full);
  REQUIRE(d.ellipses.size() == 1);
}

TEST_CASE(
    "a jolt that throws the view for one frame is found by the quick look, and the track goes on") {
  auto jolted = [](const dockring::TrackingOptions& o) {
    dockring::RingTracker tracker({}, o);
    // Large enough for the quick look at half scale to take it (not a small ring in doubt).
    Ellipse ring{220, 220, 70, 56, 0.3};
    trackOnCourse(&tracker, &ring);
    REQUIRE(tracker.answeredBy() == TrackSearch::Profile);
    Ellipse thrown = ring;  // the jolt: the ring 100 px (more than its radius) off its course
    thrown.x += 90;
    thrown.y += 45;
    const auto d = tracker.track(ringFrame(thrown));
    const bool found =
        d.ellipses.size() == 1 && dockring::ellipseIoU(d.ellipses[0].ellipse, thrown) > 0.95;
    const TrackSearch search = tracker.answeredBy();
    ring.x += 6;  // back on its course
    const auto after = tracker.track(ringFrame(ring));
    const bool back =
        after.ellipses.size() == 1 && dockring::ellipseIoU(after.ellipses[0].ellipse, ring) > 0.95;
    return std::make_tuple(found, search, back, tracker.answeredBy());
  };
  const auto [found, search, back, searchAfter] = jolted({});
  CHECK(found);
  CHECK(search == TrackSearch::Quick);
  CHECK(back);
  CHECK(searchAfter == TrackSearch::Profile);
  // Without the quick look the jolted frame has no answer.
  dockring::TrackingOptions without;
  without.quickLookWhileWaiting = false;
  const auto [foundWithout, searchWithout, backWithout, afterWithout] = jolted(without);
  CHECK_FALSE(foundWithout);
  CHECK(searchWithout == TrackSearch::Profile);
  CHECK(backWithout);
}

TEST_CASE(
    "a ring without a concentric partner is taken by the quick look (at the track's size "
    "where a signature is asked)") {
  // A dark hatch straight on a face as bright as its surroundings: no outer edge, no partner
  // (as a face whose dark side is the body's grey).
  auto unpaired = [](const Ellipse& inner) {
    cv::Mat img(480, 640, CV_8UC1, cv::Scalar(190));
    dockring::test::fillEllipse(img, inner, 25);
    dockring::test::addNoise(img, 3, 11);
    return img;
  };
  const Ellipse thrown{310, 265, 70, 56, 0.3};
  const cv::Mat frame = unpaired(thrown);
  dockring::Detection d;
  // By default a ring in full view stands without a signature (the lone-disk test passed).
  dockring::EllipseDetector anyRing;
  REQUIRE(anyRing.detect(frame, dockring::DetectMode::Ring).ellipses.size() == 1);
  CHECK(anyRing.detectQuick(frame, &d));
  REQUIRE(d.ellipses.size() == 1);
  CHECK(dockring::ellipseIoU(d.ellipses[0].ellipse, thrown) > 0.95);
  CHECK(anyRing.detectQuick(frame, &d, std::make_pair(30.0, 50.0)));

  dockring::DetectorOptions signedOnly;
  signedOnly.coarse.quickLookNeedsSignature = true;
  dockring::EllipseDetector detector(signedOnly);
  REQUIRE(detector.detect(frame, dockring::DetectMode::Ring).ellipses.size() == 1);
  CHECK_FALSE(detector.detectQuick(frame, &d));  // a whole ellipse alone: maybe an occluder
  CHECK(detector.detectQuick(frame, &d, std::make_pair(60.0, 80.0)));
  REQUIRE(d.ellipses.size() == 1);
  CHECK(dockring::ellipseIoU(d.ellipses[0].ellipse, thrown) > 0.95);
  CHECK_FALSE(detector.detectQuick(frame, &d, std::make_pair(30.0, 50.0)));  // not its size

  dockring::RingTracker tracker;
  Ellipse ring{220, 220, 70, 56, 0.3};
  for (int i = 0; i < 4; ++i) {
    tracker.track(unpaired(ring));
    ring.x += 6;
  }
  REQUIRE(tracker.answeredBy() == TrackSearch::Profile);
  const auto jolt = tracker.track(frame);
  CHECK(tracker.answeredBy() == TrackSearch::Quick);
  REQUIRE(jolt.ellipses.size() == 1);
  CHECK(dockring::ellipseIoU(jolt.ellipses[0].ellipse, thrown) > 0.95);
}

TEST_CASE("with missesBeforeFullSearch 0 the frame the ring jumps in is searched in full") {
  dockring::TrackingOptions o;
  o.missesBeforeFullSearch = 0;
  dockring::RingTracker tracker({}, o);
  Ellipse ring{200, 200, 50, 40, 0.3};
  for (int i = 0; i < 4; ++i) tracker.track(ringFrame(ring));
  REQUIRE(tracker.answeredBy() == TrackSearch::Profile);
  ring.x = 480;
  ring.y = 330;
  const auto d = tracker.track(ringFrame(ring));
  CHECK(tracker.answeredBy() == TrackSearch::Full);
  REQUIRE(d.ellipses.size() == 1);
  CHECK(dockring::ellipseIoU(d.ellipses[0].ellipse, ring) > 0.95);
}

TEST_CASE("a track growing fast is searched in full in the frame its prediction misses") {
  // A camera of few frames a second on a fast approach: the ring a third larger each frame.
  auto jumpAfterFastGrowth = [](const dockring::TrackingOptions& o) {
    dockring::RingTracker tracker({}, o);
    Ellipse ring{200, 200, 30, 24, 0.3};
    for (int i = 0; i < 3; ++i) {
      REQUIRE(tracker.track(ringFrame(ring)).ellipses.size() == 1);
      ring.a *= 1.3;
      ring.b *= 1.3;
    }
    ring.x = 450;
    ring.y = 300;
    const auto d = tracker.track(ringFrame(ring));
    const bool found =
        d.ellipses.size() == 1 && dockring::ellipseIoU(d.ellipses[0].ellipse, ring) > 0.95;
    return std::make_pair(found, tracker.answeredBy());
  };
  const auto [found, search] = jumpAfterFastGrowth({});
  CHECK(found);
  CHECK(search == TrackSearch::Full);
  // A steady track (here: any growth counted steady) waits a frame for the full search (the
  // quick look, which may find a ring this large meanwhile, off).
  dockring::TrackingOptions patient;
  patient.steadyScaleChange = 2.0;
  patient.quickLookWhileWaiting = false;
  const auto [waitedFound, waitedSearch] = jumpAfterFastGrowth(patient);
  CHECK_FALSE(waitedFound);
  CHECK(waitedSearch != TrackSearch::Full);
}

TEST_CASE(
    "a refresh frame whose full search misses a confirmed track is answered along the normals") {
  dockring::TrackingOptions o;
  o.fullSearchEvery = 4;
  // Without the detector's low-contrast second look, which would find this faint ring itself.
  dockring::DetectorOptions firstLookOnly;
  firstLookOnly.secondLook.enabled = false;
  dockring::RingTracker tracker(firstLookOnly, o);
  Ellipse ring{200, 200, 50, 40, 0.3};
  for (int i = 0; i < 5; ++i) {
    tracker.track(ringFrame(ring));
    REQUIRE(tracker.answeredBy() == (i < 2 ? TrackSearch::Full : TrackSearch::Profile));
  }
  // A faint frame: its edges stay under Canny's high threshold, so the full search finds
  // nothing, while the rise across the boundary is above the normals' contrast.
  cv::Mat faint(480, 640, CV_8UC1, cv::Scalar(80));
  dockring::test::fillRing(faint, ring, 108, 80);
  REQUIRE(dockring::EllipseDetector(firstLookOnly)
              .detect(faint, dockring::DetectMode::Ring)
              .ellipses.empty());
  const auto d = tracker.track(faint);
  CHECK(tracker.answeredBy() == TrackSearch::Profile);
  REQUIRE(d.ellipses.size() == 1);
  CHECK(dockring::ellipseIoU(d.ellipses[0].ellipse, ring) > 0.95);
  // Without a track to follow, the same frame has no answer.
  dockring::RingTracker fresh(firstLookOnly, o);
  CHECK(fresh.track(faint).ellipses.empty());
}

TEST_CASE("a confirmed track coasts over a missed frame along the normals") {
  dockring::RingTracker tracker;
  const Ellipse ring{300, 220, 60, 45, 0.2};
  const cv::Mat blank(480, 640, CV_8UC1, cv::Scalar(70));
  for (int i = 0; i < 3; ++i) tracker.track(ringFrame(ring));
  REQUIRE(tracker.answeredBy() == TrackSearch::Profile);
  // One frame without the ring: no answer, and neither the window nor the full frame searched
  // (the quick look over the frame found nothing).
  auto d = tracker.track(blank);
  CHECK(d.ellipses.empty());
  CHECK(tracker.answeredBy() == TrackSearch::Quick);
  CHECK(tracker.lastWindow().area() == 0);
  // Back where it was: the search along the normals finds it and the track goes on.
  d = tracker.track(ringFrame(ring));
  CHECK(tracker.answeredBy() == TrackSearch::Profile);
  REQUIRE(d.ellipses.size() == 1);
  CHECK(dockring::ellipseIoU(d.ellipses[0].ellipse, ring) > 0.95);
  d = tracker.track(ringFrame(ring));
  CHECK(tracker.answeredBy() == TrackSearch::Profile);
}

TEST_CASE("after a missed frame the velocity is per frame, not per answer") {
  dockring::RingTracker tracker;
  Ellipse ring{200, 220, 60, 45, 0.2};
  const cv::Mat blank(480, 640, CV_8UC1, cv::Scalar(70));
  for (int i = 0; i < 4; ++i, ring.x += 5) tracker.track(ringFrame(ring));
  tracker.track(blank);
  ring.x += 5;
  // Found 10 px from the ring two frames back: 5 px a frame.
  const auto d = tracker.track(ringFrame(ring));
  REQUIRE(d.ellipses.size() == 1);
  CHECK(tracker.answeredBy() == TrackSearch::Profile);
  const auto next = tracker.predictRing({640, 480});
  REQUIRE(next);
  CHECK(next->x == Approx(d.ellipses[0].ellipse.x + 5).margin(0.5));
  CHECK(next->a == Approx(d.ellipses[0].ellipse.a).margin(0.5));
}

TEST_CASE("a small ring moving further a frame than its own size stays on the cheap searches") {
  dockring::RingTracker tracker;
  // 18 px a frame, its semi-major axis 14 px: within 5 % of the frame's short side (24 px).
  Ellipse ring{120, 150, 14, 11, 0.4};
  for (int i = 0; i < 8; ++i, ring.x += 15, ring.y += 10) {
    const auto d = tracker.track(ringFrame(ring));
    INFO("frame " << i);
    REQUIRE(d.ellipses.size() == 1);
    CHECK(dockring::ellipseIoU(d.ellipses[0].ellipse, ring) > 0.85);
    if (i >= 2) CHECK(tracker.answeredBy() != TrackSearch::Full);
  }
}

TEST_CASE("the window reaches as far again as the ring's last move") {
  // 50 px a frame on a 1600x1200 frame, then 60 px further than predicted: the prediction's
  // own window (1.3 times the ring's box, 96 px at least) would hold under half of the ring.
  const auto frame = [](const Ellipse& e) {
    return dockring::test::ringScene({1600, 1200}, e, 3, 11);
  };
  for (const double share : {0.0, 1.0}) {
    dockring::TrackingOptions options;
    options.windowMoveShare = share;
    options.quickLookWhileWaiting = false;  // the window's reach alone
    dockring::RingTracker tracker({}, options);
    Ellipse ring{300, 500, 20, 17, 0.2};
    for (int i = 0; i < 3; ++i, ring.x += 50)
      REQUIRE(tracker.track(frame(ring)).ellipses.size() == 1);
    ring.x += 60;  // 50 predicted, 110 moved
    const auto d = tracker.track(frame(ring));
    INFO("window_move_share " << share);
    CHECK(tracker.answeredBy() == TrackSearch::Window);
    CHECK(d.ellipses.size() == (share > 0 ? 1u : 0u));
    if (!d.ellipses.empty()) CHECK(dockring::ellipseIoU(d.ellipses[0].ellipse, ring) > 0.9);
  }
}

TEST_CASE("a tilted ring's turn and its minor axis' own growth are predicted") {
  dockring::RingTracker tracker;
  // The tilt changing: the ellipse turns 20 degrees a frame and fills out, its major axis kept.
  Ellipse ring{320, 240, 110, 40, 0.2};
  for (int i = 0; i < 5; ++i) {
    const auto d = tracker.track(ringFrame(ring));
    INFO("frame " << i);
    REQUIRE(d.ellipses.size() == 1);
    CHECK(dockring::ellipseIoU(d.ellipses[0].ellipse, ring) > 0.95);
    if (i >= 2) CHECK(tracker.answeredBy() == TrackSearch::Profile);
    ring.angleRad += 20 * M_PI / 180;
    ring.b *= 1.06;
  }
  const auto next = tracker.predictRing({640, 480});
  REQUIRE(next);
  CHECK(std::abs(std::remainder(next->angleRad - ring.angleRad, M_PI)) < 2 * M_PI / 180);
  CHECK(next->b == Approx(ring.b).margin(1.5));
  CHECK(next->a == Approx(ring.a).margin(1.5));
}

TEST_CASE("an answer along the normals matches the full search and brings its points as arcs") {
  dockring::RingTracker tracker;
  dockring::EllipseDetector full;
  const Ellipse ring{400, 260, 70, 55, 1.0};
  const cv::Mat frame = ringFrame(ring);
  for (int i = 0; i < 3; ++i) tracker.track(frame);
  const auto tracked = tracker.track(frame);
  REQUIRE(tracker.answeredBy() == TrackSearch::Profile);
  CHECK(tracker.lastWindow().area() == 0);
  const auto reference = full.detect(frame, dockring::DetectMode::Ring);
  REQUIRE(tracked.ellipses.size() == 1);
  REQUIRE(reference.ellipses.size() == 1);
  CHECK(dockring::ellipseIoU(tracked.ellipses[0].ellipse, reference.ellipses[0].ellipse) > 0.98);
  CHECK(tracker.arcsOffset() == cv::Point());
  REQUIRE(tracker.arcs().arcs.size() == 4);
  for (int k : tracked.ellipses[0].arcs) CHECK(tracker.arcs().arcs[k].size() > 10);
  CHECK(std::string(dockring::trackSearchName(tracker.answeredBy())) == "profile");
}

TEST_CASE("a weakly backed answer along the normals must keep the predicted size") {
  const Ellipse ring{300, 240, 70, 55, 0.5};
  // The ring's right fifth hidden by a panel: the normals back about 80 % of the fit.
  auto hiddenFrame = [](const Ellipse& e) {
    cv::Mat frame = ringFrame(e);
    cv::rectangle(frame, cv::Point(int(e.x + 0.81 * e.a), 0), cv::Point(639, 479), cv::Scalar(70),
                  cv::FILLED);
    return frame;
  };
  for (const double scale : {1.0, 1.14}) {
    INFO("scale " << scale);
    dockring::RingTracker tracker;
    for (int i = 0; i < 3; ++i) tracker.track(ringFrame(ring));
    REQUIRE(tracker.answeredBy() == TrackSearch::Profile);
    Ellipse grown = ring;
    grown.a *= scale;
    grown.b *= scale;
    tracker.track(hiddenFrame(grown));
    if (scale == 1.0) {
      CHECK(tracker.answeredBy() == TrackSearch::Profile);  // a hidden ring keeps its size
    } else {
      CHECK(tracker.answeredBy() != TrackSearch::Profile);  // 14 % off: not on weak support
    }
  }
}

TEST_CASE("a partly hidden ring is found in the predicted window, in full-frame coordinates") {
  dockring::RingTracker tracker;
  dockring::EllipseDetector full;
  const Ellipse ring{300, 240, 90, 70, 0.5};
  for (int i = 0; i < 3; ++i) tracker.track(ringFrame(ring));
  REQUIRE(tracker.answeredBy() == TrackSearch::Profile);
  // A panel hides the ring's left 40 %: too little perimeter for the normals' support test,
  // enough arcs for detection.
  cv::Mat hidden = ringFrame(ring);
  cv::rectangle(hidden, cv::Point(0, 0), cv::Point(int(ring.x - 0.45 * ring.a), 479),
                cv::Scalar(70), cv::FILLED);
  const auto tracked = tracker.track(hidden);
  REQUIRE(tracker.answeredBy() == TrackSearch::Window);
  CHECK(tracker.lastWindow().area() < 640 * 480 / 2);
  CHECK(tracker.lastWindow().contains(cv::Point(int(ring.x), int(ring.y))));
  CHECK(tracker.arcsOffset() == tracker.lastWindow().tl());
  REQUIRE(tracked.ellipses.size() == 1);
  CHECK(dockring::ellipseIoU(tracked.ellipses[0].ellipse, ring) > 0.95);
  const auto reference = full.detect(hidden, dockring::DetectMode::Ring);
  REQUIRE(reference.ellipses.size() == 1);
  CHECK(dockring::ellipseIoU(tracked.ellipses[0].ellipse, reference.ellipses[0].ellipse) > 0.98);
}

TEST_CASE("TrackingOptions::Check names bad fields") {
  dockring::TrackingOptions o;
  CHECK(o.Check().empty());
  o.windowMoveShare = -1;
  CHECK(o.Check().find("window_move_share") != std::string::npos);
  o = {};
  o.roiScale = 0.5;
  CHECK(o.Check().find("roi_scale") != std::string::npos);
  o = {};
  o.coastFrames = -1;
  CHECK(o.Check().find("coast_frames") != std::string::npos);
  o = {};
  o.missesBeforeFullSearch = -1;
  CHECK(o.Check().find("misses_before_full_search") != std::string::npos);
  o = {};
  o.steadyScaleChange = 0.9;
  CHECK(o.Check().find("steady_scale_change") != std::string::npos);
  o = {};
  o.minWindowSupport = 1.5;
  CHECK(o.Check().find("min_window_support") != std::string::npos);
  o = {};
  o.maxMoveShare = -0.1;
  CHECK(o.Check().find("max_move_share") != std::string::npos);
  o = {};
  o.profileMoveShare = 3;
  CHECK(o.Check().find("profile_move_share") != std::string::npos);
  o = {};
  o.maxCheapWindowShare = 2;
  CHECK(o.Check().find("max_cheap_window_share") != std::string::npos);
  o = {};
  o.profile.minContrast = 0;
  CHECK(o.Check().find("profile_search.min_contrast") != std::string::npos);
  CHECK_THROWS_AS(dockring::RingTracker({}, o), std::invalid_argument);
}

TEST_CASE("a small ring the motion model overshoots is found in its window, not waited for") {
  // A ring 9 px across the semi-major axis at 480x360: its window (the smallest, 96 px and the
  // last move) covers over 5 % of the frame, and at the quick look's half scale the ring is too
  // small to see. Thrown 28 px off its prediction, only the window finds it this frame.
  dockring::RingTracker tracker;
  Ellipse ring{200, 160, 9, 6, 0.3};
  auto frame = [](const Ellipse& e) { return dockring::test::ringScene({480, 360}, e, 2, 5); };
  for (int i = 0; i < 4; ++i, ring.x += 2) {
    const auto d = tracker.track(frame(ring));
    REQUIRE(d.ellipses.size() == 1);
  }
  REQUIRE(tracker.answeredBy() == TrackSearch::Profile);
  ring.x += 20;
  ring.y -= 20;
  const auto d = tracker.track(frame(ring));
  CHECK(tracker.answeredBy() == TrackSearch::Window);
  REQUIRE(d.ellipses.size() == 1);
  CHECK(dockring::ellipseIoU(d.ellipses[0].ellipse, ring) > 0.8);
}

TEST_CASE("after a jolted frame the track looks back along its old course") {
  // A ring moving 6 px a frame; one frame the view is thrown by about its radius, beyond the
  // normals' reach, and the window finds it there. The next frame it is back on its course.
  auto run = [](bool lookBack, TrackSearch* afterJolt, TrackSearch* next) {
    dockring::TrackingOptions o;
    o.lookBackAfterJump = lookBack;
    dockring::RingTracker tracker({}, o);
    Ellipse ring{200, 220, 40, 32, 0.3};
    trackOnCourse(&tracker, &ring);
    REQUIRE(tracker.answeredBy() == TrackSearch::Profile);
    Ellipse thrown = ring;
    thrown.x += 34;
    thrown.y += 24;
    const auto jolt = tracker.track(ringFrame(thrown));
    REQUIRE(jolt.ellipses.size() == 1);
    CHECK(tracker.answeredBy() == TrackSearch::Window);
    ring.x += 6;
    const auto back = tracker.track(ringFrame(ring));
    *afterJolt = tracker.answeredBy();
    REQUIRE(back.ellipses.size() == 1);
    CHECK(dockring::ellipseIoU(back.ellipses[0].ellipse, ring) > 0.95);
    ring.x += 6;
    const auto after = tracker.track(ringFrame(ring));
    *next = tracker.answeredBy();
    REQUIRE(after.ellipses.size() == 1);
    CHECK(dockring::ellipseIoU(after.ellipses[0].ellipse, ring) > 0.95);
  };
  TrackSearch afterJolt, next;
  run(true, &afterJolt, &next);
  CHECK(afterJolt == TrackSearch::Profile);  // the old course, along the normals
  CHECK(next == TrackSearch::Profile);       // and the track's motion is the old one
  run(false, &afterJolt, &next);
  CHECK(afterJolt != TrackSearch::Profile);  // the throw taken as motion: a dearer search
}

TEST_CASE("a ring that really jumped is followed from where it jumped to") {
  dockring::RingTracker tracker;
  Ellipse ring{200, 220, 40, 32, 0.3};
  trackOnCourse(&tracker, &ring);
  // The ring jumps and goes on from there: every frame still has it, at its place.
  ring.x += 34;
  ring.y += 24;
  for (int i = 0; i < 5; ++i) {
    const auto d = tracker.track(ringFrame(ring));
    INFO("frame " << i << " after the jump");
    REQUIRE(d.ellipses.size() == 1);
    CHECK(dockring::ellipseIoU(d.ellipses[0].ellipse, ring) > 0.95);
    ring.x += 6;
  }
  CHECK(tracker.answeredBy() == TrackSearch::Profile);
}
