// The hatch around a marker: a small bright-rimmed ring inside a hatch whose own edge is too
// blurred for either edge-map look is answered as the hatch, found along the marker's scaled
// normals; a small ring on dark ground, with no hatch around it, keeps its answer.
#include <catch2/catch.hpp>

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "detector/detector.h"
#include "tests/test_scenes.h"

namespace {

using dockring::DetectMode;
using dockring::Ellipse;
using dockring::test::addNoise;
using dockring::test::fillEllipse;

// The hatch's edge (the ring's inner boundary) and the marker's bright rim, 0.16 to 0.21 of it.
const Ellipse kHatch{250.3, 180.6, 70.0, 48.0, 0.4};

Ellipse scaled(const Ellipse& e, double s) {
  return {e.x, e.y, e.a * s, e.b * s, e.angleRad};
}

// A face of grey 200 (1.3 of the hatch) on a body of 120, the hatch 20 grey levels darker than
// the face and its edge blurred by a Gaussian of 2.5 px.
cv::Mat blurredHatch() {
  cv::Mat image(360, 480, CV_8UC1, cv::Scalar(120));
  fillEllipse(image, scaled(kHatch, 1.3), 200);
  fillEllipse(image, kHatch, 180);
  cv::GaussianBlur(image, image, cv::Size(), 2.5);
  return image;
}

// The marker drawn sharp over `image` (its inside the hatch's grey), then the sensor's noise.
void addMarker(cv::Mat& image) {
  fillEllipse(image, scaled(kHatch, 0.21), 255);
  fillEllipse(image, scaled(kHatch, 0.16), 180);
  addNoise(image, 1.5, 11);
}

// The answer is the marker's own dark disk, not a hatch around it.
void requireMarkerAnswer(const dockring::Detection& d) {
  REQUIRE(d.ellipses.size() == 1);
  CHECK_FALSE(d.ellipses[0].aroundMarker);
  CHECK(d.ellipses[0].ellipse.a < 0.25 * kHatch.a);
}

// The answer is the hatch, found around the marker.
void requireHatchAnswer(const dockring::Detection& d) {
  REQUIRE(d.ellipses.size() == 1);
  CHECK(d.ellipses[0].aroundMarker);
  CHECK(dockring::ellipseIoU(d.ellipses[0].ellipse, kHatch) >= 0.9);
}

cv::Mat markerInHatch() {
  cv::Mat image = blurredHatch();
  addMarker(image);
  return image;
}

}  // namespace

TEST_CASE("a marker inside a blurred hatch: the hatch is answered", "[hatch]") {
  const cv::Mat image = markerInHatch();
  dockring::EllipseDetector detector;
  requireHatchAnswer(detector.detect(image, DetectMode::Ring));

  // Without the look, the marker's own dark disk is the answer.
  dockring::DetectorOptions off;
  off.hatchLook.enabled = false;
  dockring::EllipseDetector without(off);
  requireMarkerAnswer(without.detect(image, DetectMode::Ring));
}

TEST_CASE("the hatch look before the second look spares it, with the same answer", "[hatch]") {
  const cv::Mat image = markerInHatch();
  dockring::DetectorOptions after;
  after.hatchLook.beforeSecondLook = false;
  dockring::EllipseDetector first, last(after);
  const auto d = first.detect(image, DetectMode::Ring);
  const auto l = last.detect(image, DetectMode::Ring);
  for (const auto* found : {&d, &l}) {
    REQUIRE(found->ellipses.size() == 1);
    CHECK(found->ellipses[0].aroundMarker);
  }
  CHECK(dockring::ellipseIoU(d.ellipses[0].ellipse, l.ellipses[0].ellipse) >= 0.99);
  // The edge map left is the first look's where the hatch went first, the second look's
  // (thresholds far lower: many more edges) where it went last.
  dockring::EdgeMap firstLook;
  dockring::detectEdges(image, first.options().edges, &firstLook);
  const int firstEdges = cv::countNonZero(firstLook.edges);
  CHECK(cv::countNonZero(first.edges().edges) == firstEdges);
  CHECK(cv::countNonZero(last.edges().edges) > firstEdges);
}

// The blurred hatch with its marker moved along the hatch's axis by `share` of the marker's
// semi-major axis: under perspective the images of concentric circles part.
cv::Mat markerOffCentre(double share) {
  cv::Mat image = blurredHatch();
  const double markerA = 0.16 * kHatch.a;
  Ellipse marker = scaled(kHatch, 0.16);
  marker.x += share * markerA * std::cos(kHatch.angleRad);
  marker.y += share * markerA * std::sin(kHatch.angleRad);
  fillEllipse(image,
              {marker.x, marker.y, marker.a * 0.21 / 0.16, marker.b * 0.21 / 0.16, marker.angleRad},
              255);
  fillEllipse(image, marker, 180);
  addNoise(image, 1.5, 11);
  return image;
}

TEST_CASE("a marker off the hatch's centre: the hatch is still answered", "[hatch]") {
  // 0.6 of the marker's semi-major axis (the bench's approach shows 0.59 at its end).
  const cv::Mat image = markerOffCentre(0.6);
  dockring::EllipseDetector detector;
  requireHatchAnswer(detector.detect(image, DetectMode::Ring));
  // With the reach and centre offset of before (0.1 and 0.5), the marker is the answer.
  dockring::DetectorOptions before;
  before.hatchLook.reachShare = 0.1;
  before.hatchLook.maxCentreOffset = 0.5;
  dockring::EllipseDetector old(before);
  requireMarkerAnswer(old.detect(image, DetectMode::Ring));

  // 0.9 of it (the seed-2 approach shows 0.75 at its end at 480x360): over the offset of before.
  const cv::Mat further = markerOffCentre(0.9);
  requireHatchAnswer(detector.detect(further, DetectMode::Ring));
  before = {};
  before.hatchLook.maxCentreOffset = 0.65;
  dockring::EllipseDetector narrower(before);
  requireMarkerAnswer(narrower.detect(further, DetectMode::Ring));
}

TEST_CASE("a small ring on dark ground keeps its answer", "[hatch]") {
  // The same marker alone: dark around it, but no hatch edge to find.
  cv::Mat image(360, 480, CV_8UC1, cv::Scalar(180));
  addMarker(image);
  dockring::EllipseDetector detector;
  const auto d = detector.detect(image, DetectMode::Ring);
  REQUIRE(d.ellipses.size() == 1);
  CHECK_FALSE(d.ellipses[0].aroundMarker);
  CHECK(dockring::ellipseIoU(d.ellipses[0].ellipse, scaled(kHatch, 0.16)) >= 0.8);
}

TEST_CASE("a step around the marker is not its hatch unless the hatch is as grey as around it",
          "[hatch]") {
  // A sharp dark-inside edge at the hatch's place, but the inside between it and the marker a
  // band of another grey (140 against the marker's surroundings of 180): no one hatch.
  cv::Mat image = blurredHatch();
  fillEllipse(image, scaled(kHatch, 0.85), 140);
  fillEllipse(image, scaled(kHatch, 0.5), 180);
  addMarker(image);
  dockring::DetectorOptions o;
  o.secondLook.enabled = false;  // the band's sharp edges would be a ring of their own there
  dockring::EllipseDetector detector(o);
  requireMarkerAnswer(detector.detect(image, DetectMode::Ring));
}

TEST_CASE("hatch look options are checked", "[hatch]") {
  dockring::HatchLookOptions o;
  CHECK(o.Check().empty());
  o.minScale = 1.0;
  CHECK_FALSE(o.Check().empty());
  o = {};
  o.maxScale = 1.5;
  CHECK_FALSE(o.Check().empty());
  o = {};
  o.scaleStep = 1.0;
  CHECK_FALSE(o.Check().empty());
  o = {};
  o.profile.minSupport = 2;
  CHECK_FALSE(o.Check().empty());
}

namespace {

// A hatch (grey 40) straight on a body of 150, its face as grey as the body so that no partner
// of its own shows, with a bright-rimmed marker at its middle; beside it a smaller port whose
// bright rim is its partner. The hatch's area is under twice the port's: without the marker's
// signature the partnered port outranks it.
const Ellipse kBareHatch{430.0, 260.0, 120.0, 100.0, 0.3};
const Ellipse kPort{140.0, 150.0, 85.0, 75.0, -0.2};

cv::Mat hatchBesidePort() {
  cv::Mat image(480, 640, CV_8UC1, cv::Scalar(150));
  fillEllipse(image, scaled(kPort, 1.25), 220);
  fillEllipse(image, kPort, 40);
  fillEllipse(image, kBareHatch, 40);
  fillEllipse(image, scaled(kBareHatch, 0.21), 255);
  fillEllipse(image, scaled(kBareHatch, 0.16), 40);
  addNoise(image, 1.5, 7);
  return image;
}

dockring::DetectedEllipse partneredMarker(const Ellipse& e) {
  dockring::DetectedEllipse m;
  m.ellipse = e;
  m.partnerScale = 1.3;
  return m;
}

}  // namespace

TEST_CASE("a hatch with a marker at its middle outranks a partnered port beside it", "[hatch]") {
  const cv::Mat image = hatchBesidePort();
  dockring::EllipseDetector detector;
  const auto d = detector.detect(image, DetectMode::Ring);
  REQUIRE(d.ellipses.size() == 1);
  CHECK(dockring::ellipseIoU(d.ellipses[0].ellipse, kBareHatch) >= 0.9);
  CHECK(d.ellipses[0].holdsMarker);
  CHECK(d.ellipses[0].partnerScale == 0);

  // Only a partner signs: the port is the answer.
  dockring::DetectorOptions off;
  off.hatchLook.markerSigns = false;
  dockring::EllipseDetector partnerOnly(off);
  const auto p = partnerOnly.detect(image, DetectMode::Ring);
  REQUIRE(p.ellipses.size() == 1);
  CHECK(dockring::ellipseIoU(p.ellipses[0].ellipse, kPort) >= 0.9);
}

TEST_CASE("holdsMarker: a partnered dark-inside ring at the hatch's middle, as grey around",
          "[hatch]") {
  const cv::Mat image = hatchBesidePort();
  const dockring::HatchLookOptions o;
  const Ellipse marker = scaled(kBareHatch, 0.16);
  CHECK(dockring::holdsMarker(image, kBareHatch, partneredMarker(marker), o));

  dockring::DetectedEllipse unpartnered = partneredMarker(marker);
  unpartnered.partnerScale = 0;
  CHECK_FALSE(dockring::holdsMarker(image, kBareHatch, unpartnered, o));
  dockring::DetectedEllipse bright = partneredMarker(marker);
  bright.polarity = dockring::Polarity::BrightInside;
  CHECK_FALSE(dockring::holdsMarker(image, kBareHatch, bright, o));

  // Off the middle by more than maxCentreOffset of its semi-major axis.
  Ellipse off = marker;
  off.x += 1.2 * marker.a;
  CHECK_FALSE(dockring::holdsMarker(image, kBareHatch, partneredMarker(off), o));
  // Too large a share of the hatch to be its marker (under minScale times smaller).
  CHECK_FALSE(
      dockring::holdsMarker(image, kBareHatch, partneredMarker(scaled(kBareHatch, 0.6)), o));
  // A small ring on the body, not the hatch's inside, with the hatch drawn around it: the
  // port's middle holds the port's own grey, but the ellipse taken as its hatch reaches the
  // body (150) around it, far from the port's inside (40).
  CHECK_FALSE(
      dockring::holdsMarker(image, scaled(kPort, 2.5), partneredMarker(scaled(kPort, 0.2)), o));
}

TEST_CASE("a marker beside a partnered port: the hatch around the marker is answered", "[hatch]") {
  // The blurred hatch with its marker, and a sharp port with a bright rim to its left, larger
  // than the marker and too large a share of the frame for the second look. The frame is under
  // the quick look's size: the direct path alone.
  cv::Mat image(360, 400, CV_8UC1, cv::Scalar(120));
  const Ellipse port{58.0, 70.0, 45.0, 40.0, 0.0};
  fillEllipse(image, scaled(port, 1.25), 230);
  fillEllipse(image, port, 30);
  const Ellipse hatch{260.0, 200.0, 70.0, 48.0, 0.4};
  fillEllipse(image, scaled(hatch, 1.3), 200);
  fillEllipse(image, hatch, 180);
  cv::GaussianBlur(image, image, cv::Size(), 2.5);
  fillEllipse(image, scaled(hatch, 0.21), 255);
  fillEllipse(image, scaled(hatch, 0.16), 180);
  addNoise(image, 1.5, 13);

  dockring::EllipseDetector detector;
  const auto d = detector.detect(image, DetectMode::Ring);
  REQUIRE(d.ellipses.size() == 1);
  CHECK(d.ellipses[0].aroundMarker);
  CHECK(dockring::ellipseIoU(d.ellipses[0].ellipse, hatch) >= 0.9);

  dockring::DetectorOptions off;
  off.hatchLook.besideAnswer = false;
  dockring::EllipseDetector aroundAnswerOnly(off);
  const auto p = aroundAnswerOnly.detect(image, DetectMode::Ring);
  REQUIRE(p.ellipses.size() == 1);
  CHECK_FALSE(p.ellipses[0].aroundMarker);
  CHECK(dockring::ellipseIoU(p.ellipses[0].ellipse, port) >= 0.9);
}
