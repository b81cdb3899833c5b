// The coarse-to-fine path of ring mode on large frames (CoarseOptions).
#include <cmath>

#include <catch2/catch.hpp>

#include "detector/detector.h"
#include "tests/test_scenes.h"

namespace dockring {

namespace {

const cv::Size k5MP(2448, 2048);

double centreError(const Detection& d, const Ellipse& truth) {
  if (d.ellipses.empty()) return 1e9;
  return std::hypot(d.ellipses[0].ellipse.x - truth.x, d.ellipses[0].ellipse.y - truth.y);
}

// Detects the ring of `frame` with `detector`, and checks that its answer came at `reduction`
// and lies on `truth` as refitted at full resolution.
Detection foundAt(EllipseDetector* detector, const cv::Mat& frame, const Ellipse& truth,
                  int reduction) {
  const Detection d = detector->detect(frame, DetectMode::Ring);
  REQUIRE(d.ellipses.size() == 1);
  CHECK(detector->lastReduction() == reduction);
  CHECK(centreError(d, truth) < 0.3);
  CHECK(std::abs(d.ellipses[0].ellipse.a - truth.a) < 0.5);
  return d;
}

// Both answers are one ring, the same to the last bit.
void checkSameRing(const Detection& a, const Detection& b) {
  REQUIRE(a.ellipses.size() == 1);
  REQUIRE(b.ellipses.size() == 1);
  CHECK(a.ellipses[0].ellipse.x == b.ellipses[0].ellipse.x);
  CHECK(a.ellipses[0].ellipse.a == b.ellipses[0].ellipse.a);
}

DetectorOptions coarseOff() {
  DetectorOptions o;
  o.coarse.enabled = false;
  return o;
}

}  // namespace

TEST_CASE("a 5 MP ring found at half scale is refitted at full resolution", "[coarse]") {
  const Ellipse truth{1203.3, 987.6, 180.4, 131.2, 0.4};
  const cv::Mat frame = test::ringScene(k5MP, truth, 3.0, 5);
  EllipseDetector coarse, direct(coarseOff());
  const Detection c = coarse.detect(frame, DetectMode::Ring);
  const Detection d = direct.detect(frame, DetectMode::Ring);
  REQUIRE(c.ellipses.size() == 1);
  REQUIRE(d.ellipses.size() == 1);
  // The full-resolution refit, not the half scale's ellipse doubled (off by about a pixel).
  CHECK(centreError(c, truth) < 0.3);
  CHECK(std::abs(c.ellipses[0].ellipse.a - truth.a) < 0.5);
  CHECK(centreError(c, truth) <= centreError(d, truth) + 0.2);
  // What is drawn lies on the ring in full-resolution coordinates.
  const ArcSet& arcs = coarse.arcs();
  REQUIRE(!arcs.points.empty());
  int near = 0;
  for (const cv::Point& p : arcs.points) {
    const double dx = p.x - truth.x, dy = p.y - truth.y;
    const double u = dx * std::cos(truth.angleRad) + dy * std::sin(truth.angleRad);
    const double v = -dx * std::sin(truth.angleRad) + dy * std::cos(truth.angleRad);
    near += std::abs(std::hypot(u / truth.a, v / truth.b) - 1) * truth.b < 2.5;
  }
  CHECK(near > 0.95 * arcs.points.size());
}

TEST_CASE("rings too small for the half scale: missed, unless the full-resolution fallback is on",
          "[coarse]") {
  // Semi-major axis 8 px: 4 at half scale, under selection.minRingSemiAxis (5).
  const Ellipse truth{812.0, 640.0, 8.0, 7.0, 0.0};
  const cv::Mat frame = test::ringScene(k5MP, truth, 1.0, 9);
  EllipseDetector coarse;
  CHECK(coarse.detect(frame, DetectMode::Ring).ellipses.empty());
  DetectorOptions fallback;
  fallback.coarse.fullResolutionFallback = true;
  EllipseDetector withFallback(fallback);
  CHECK(centreError(withFallback.detect(frame, DetectMode::Ring), truth) < 0.5);
}

TEST_CASE("12 MP: the quick look's ring at quarter scale stands, refitted at full resolution",
          "[coarse]") {
  const cv::Size k12MP(4096, 3000);
  // 112 px at quarter scale: above the second look's small rings (12 % of 750), so not in doubt.
  const Ellipse truth{2050.4, 1490.2, 450.3, 331.7, 0.7};
  const cv::Mat frame = test::ringScene(k12MP, truth, 3.0, 11);
  EllipseDetector quick;
  const Detection q = foundAt(&quick, frame, truth, 4);
  DetectorOptions noQuick;
  noQuick.coarse.quickLookPixels = 0;
  EllipseDetector half(noQuick);
  const Detection h = half.detect(frame, DetectMode::Ring);
  REQUIRE(h.ellipses.size() == 1);
  CHECK(half.lastReduction() == 2);
  CHECK(centreError(q, truth) <= centreError(h, truth) + 0.2);
}

TEST_CASE("12 MP: a ring too small for the quick look is found at half scale", "[coarse]") {
  // Semi-major axis 16 px: 4 at quarter scale, under selection.minRingSemiAxis (5); 8 at half.
  const Ellipse truth{1500.0, 1100.0, 16.0, 14.0, 0.3};
  const cv::Mat frame = test::ringScene({4096, 3000}, truth, 1.0, 13);
  EllipseDetector detector;
  const Detection d = detector.detect(frame, DetectMode::Ring);
  CHECK(centreError(d, truth) < 0.5);
  CHECK(detector.lastReduction() == 2);
}

TEST_CASE("1280x720: the quick look's ring at half scale stands; in doubt, the direct path",
          "[coarse]") {
  const Ellipse truth{640.2, 360.7, 150.0, 100.0, 0.2};
  const cv::Mat frame = test::ringScene({1280, 720}, truth, 2.0, 3);
  EllipseDetector detector;
  foundAt(&detector, frame, truth, 2);
  // A small ring with darkness around it (a marker in a hatch, perhaps) is looked past: the
  // direct path, with its second look, answers.
  const Ellipse small{400.0, 300.0, 20.0, 16.0, 0.0};
  const cv::Mat dark = test::ringScene({1280, 720}, small, 1.0, 5);
  const Detection s = detector.detect(dark, DetectMode::Ring);
  CHECK(detector.lastReduction() == 1);
  CHECK(centreError(s, small) < 0.5);
}

TEST_CASE("detectQuick answers what detect() answers where the quick look stands, else nothing",
          "[coarse]") {
  const Ellipse truth{640.2, 360.7, 150.0, 100.0, 0.2};
  const cv::Mat frame = test::ringScene({1280, 720}, truth, 2.0, 3);
  EllipseDetector quick, full;
  Detection q;
  REQUIRE(quick.detectQuick(frame, &q));
  checkSameRing(q, full.detect(frame, DetectMode::Ring));
  CHECK(quick.lastReduction() == 2);
  CHECK(q.ms.total > 0);
  // The small ring in darkness, which only the direct path's second look takes: nothing.
  const cv::Mat dark = test::ringScene({1280, 720}, {400.0, 300.0, 20.0, 16.0, 0.0}, 1.0, 5);
  CHECK_FALSE(quick.detectQuick(dark, &q));
  CHECK(q.ellipses.empty());
  // A 12 MP frame: the quick look at a quarter scale.
  const Ellipse big{2048.3, 1500.6, 400.0, 300.0, 0.4};
  REQUIRE(quick.detectQuick(test::ringScene({4096, 3000}, big, 2.0, 3), &q));
  CHECK(quick.lastReduction() == 4);
  CHECK(centreError(q, big) < 0.3);
  // A frame too small for a quick look (320x240 is under coarse.quick_look_pixels): nothing.
  const Ellipse tiny{160.0, 120.0, 50.0, 40.0, 0.0};
  CHECK_FALSE(quick.detectQuick(test::ringScene({320, 240}, tiny, 2.0, 3), &q));
  CHECK(full.detect(test::ringScene({320, 240}, tiny, 2.0, 3), DetectMode::Ring).ellipses.size() ==
        1);
}

TEST_CASE("a tracker's quick look at a large ring runs at the ring's own scale", "[coarse]") {
  const Ellipse big{1224.4, 1020.7, 420.0, 330.0, 0.3};
  const cv::Mat frame = test::ringScene(k5MP, big, 2.0, 4);
  EllipseDetector detector;
  Detection q;
  // Without a size the quick look is at a quarter scale (5 MP is reduced by 2, the look by 2).
  REQUIRE(detector.detectQuick(frame, &q));
  CHECK(detector.lastReduction() == 4);
  const Ellipse untracked = q.ellipses[0].ellipse;
  // A track of 300 to 588 px: halved while its smallest ring keeps 24 px, to a reduction of 8.
  REQUIRE(detector.detectQuick(frame, &q, std::make_pair(300.0, 588.0)));
  CHECK(detector.lastReduction() == 8);
  CHECK(centreError(q, big) < 0.3);
  CHECK(std::abs(q.ellipses[0].ellipse.a - untracked.a) < 0.2);
  // At 12 px, once more: 300 / 16 keeps 12 px, 300 / 32 would not.
  DetectorOptions coarser;
  coarser.coarse.trackedQuickMinSemiAxis = 12;
  EllipseDetector near(coarser);
  REQUIRE(near.detectQuick(frame, &q, std::make_pair(300.0, 588.0)));
  CHECK(near.lastReduction() == 16);
  CHECK(centreError(q, big) < 0.3);
  // The same frame without the ring: nothing at the ring's scale either.
  const cv::Mat empty = test::ringScene(k5MP, {-4000, -4000, 420, 330, 0.3}, 2.0, 4);
  CHECK_FALSE(detector.detectQuick(empty, &q, std::make_pair(300.0, 588.0)));
  CHECK(q.ellipses.empty());
  coarser.coarse.trackedQuickMinSemiAxis = 7;
  CHECK(coarser.Check().find("tracked_quick_min_semi_axis") != std::string::npos);
}

TEST_CASE("frames within coarse.max_pixels and no quick look take the direct path", "[coarse]") {
  const Ellipse truth{640.2, 480.7, 150.0, 100.0, 0.2};
  const cv::Mat frame = test::ringScene({1280, 960}, truth, 2.0, 3);
  DetectorOptions noQuick;
  noQuick.coarse.quickLookPixels = 0;
  EllipseDetector coarse(noQuick), direct(coarseOff());
  checkSameRing(coarse.detect(frame, DetectMode::Ring), direct.detect(frame, DetectMode::Ring));
  CHECK(coarse.lastReduction() == 1);
  DetectorOptions bad;
  bad.coarse.maxPixels = 10;
  CHECK(bad.Check() == "coarse.max_pixels must be >= 4096");
}

namespace {

// A faint ring (hatch 96 inside a face of 112, 1.3x, on a body of 98) smeared along x by a
// motion of `motion` pixels, with noise of sigma 2.5: a few grey levels a pixel across its edges.
cv::Mat smearedFaintRing(cv::Size size, const Ellipse& inner, int motion) {
  cv::Mat img(size, CV_8UC1, cv::Scalar(98));
  Ellipse face = inner;
  face.a *= 1.3;
  face.b *= 1.3;
  test::fillEllipse(img, face, 112);
  test::fillEllipse(img, inner, 96);
  const cv::Mat kernel = cv::Mat::ones(1, motion, CV_32F) / motion;
  cv::filter2D(img, img, -1, kernel, cv::Point(-1, -1), 0, cv::BORDER_REPLICATE);
  test::addNoise(img, 2.5, 7);
  return img;
}

DetectorOptions blurredLookOn() {
  DetectorOptions o;
  o.blurredLook.enabled = true;
  return o;
}

}  // namespace

TEST_CASE("a faint ring smeared by motion: found on the frame halved, missed without it",
          "[coarse][blurred]") {
  const Ellipse truth{331.2, 242.7, 44.0, 37.0, 0.3};
  const cv::Mat frame = smearedFaintRing({640, 480}, truth, 12);
  EllipseDetector detector(blurredLookOn()), without;
  CHECK(without.detect(frame, DetectMode::Ring).ellipses.empty());
  const Detection d = detector.detect(frame, DetectMode::Ring);
  REQUIRE(d.ellipses.size() == 1);
  CHECK(detector.lastReduction() == 2);
  CHECK(ellipseIoU(d.ellipses[0].ellipse, truth) > 0.85);
  // Its arcs are drawn in full-resolution coordinates, on the ring.
  REQUIRE(!detector.arcs().points.empty());
  for (const cv::Point& p : detector.arcs().points) CHECK(std::abs(p.x - truth.x) < 70);
}

TEST_CASE(
    "the halved frame answers no ring under min_semi_axis, nor on a frame under "
    "min_short_side; a sharp ring is the full resolution's",
    "[coarse][blurred]") {
  const cv::Mat smallRing = smearedFaintRing({640, 480}, {331.2, 242.7, 15.0, 13.0, 0.3}, 8);
  const cv::Mat smallFrame = smearedFaintRing({320, 200}, {150.2, 100.7, 44.0, 37.0, 0.3}, 12);
  EllipseDetector detector(blurredLookOn());
  CHECK(detector.detect(smallRing, DetectMode::Ring).ellipses.empty());
  CHECK(detector.detect(smallFrame, DetectMode::Ring).ellipses.empty());
  // Both are answered from the halved frame with the bounds lowered: the bounds said no.
  DetectorOptions lowered = blurredLookOn();
  lowered.blurredLook.minSemiAxis = 0;
  lowered.blurredLook.minShortSide = 16;
  EllipseDetector anySize(lowered);
  CHECK(anySize.detect(smallRing, DetectMode::Ring).ellipses.size() == 1);
  CHECK(anySize.lastReduction() == 2);
  CHECK(anySize.detect(smallFrame, DetectMode::Ring).ellipses.size() == 1);
  CHECK(anySize.lastReduction() == 2);
  // A sharp ring is the full resolution's answer.
  const cv::Mat sharp = test::ringScene({640, 480}, {331.2, 242.7, 44.0, 37.0, 0.3}, 2.0, 3);
  REQUIRE(detector.detect(sharp, DetectMode::Ring).ellipses.size() == 1);
  CHECK(detector.lastReduction() == 1);
}

TEST_CASE("blurred_look is off by default and its options are checked", "[coarse][blurred]") {
  BlurredLookOptions o;
  CHECK(!o.enabled);
  CHECK(o.Check().empty());
  o.minSemiAxis = -1;
  CHECK(!o.Check().empty());
  o = {};
  o.minShortSide = 4;
  CHECK(!o.Check().empty());
  DetectorOptions d;
  d.blurredLook.minShortSide = 4;
  CHECK(d.Check().find("blurred_look") != std::string::npos);
}

TEST_CASE(
    "a blurred hatch without a partner beside a sharp partnered port: the quick look's "
    "hatch stands",
    "[coarse]") {
  // The hatch straight on a body of its face's grey (no partner), its edge blurred beyond the
  // first look's thresholds at full resolution but not at half scale; the port drawn sharp
  // after the blur, its bright lip its partner.
  cv::Mat frame(480, 640, CV_8UC1, cv::Scalar(150));
  const Ellipse hatch{400.0, 260.0, 110.0, 90.0, 0.3};
  test::fillEllipse(frame, hatch, 60);
  cv::GaussianBlur(frame, frame, cv::Size(), 2.5);
  const Ellipse port{110.0, 110.0, 34.0, 30.0, 0.0};
  test::fillEllipse(frame, {port.x, port.y, 1.25 * port.a, 1.25 * port.b, 0.0}, 230);
  test::fillEllipse(frame, port, 30);
  test::addNoise(frame, 1.5, 17);

  EllipseDetector detector;
  const Detection d = detector.detect(frame, DetectMode::Ring);
  REQUIRE(d.ellipses.size() == 1);
  CHECK(detector.lastReduction() == 2);
  CHECK(ellipseIoU(d.ellipses[0].ellipse, hatch) >= 0.9);

  // Where the quick look's ring needs a signature, the direct path answers the port.
  DetectorOptions o;
  o.coarse.quickLookNeedsSignature = true;
  EllipseDetector signedOnly(o);
  const Detection p = signedOnly.detect(frame, DetectMode::Ring);
  REQUIRE(p.ellipses.size() == 1);
  CHECK(ellipseIoU(p.ellipses[0].ellipse, port) >= 0.9);
}

}  // namespace dockring
