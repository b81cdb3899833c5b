// The band look at its smallest: a dark band 2.6 px wide between a bright disk and a bright rim
// is found by its edges along the rim's normals; a band that does not go all round is not.
#include <catch2/catch.hpp>

#include <opencv2/imgproc.hpp>

#include "detector/detector.h"
#include "tests/test_scenes.h"

namespace {

using dockring::DetectMode;
using dockring::Ellipse;

// The band's outer edge, the truth of the band look (semi-axes 13 x 11 px).
const Ellipse kBandOuter{160.3, 120.6, 13.0, 11.0, 0.5};

// A bright rim (1.2x the band) on a darker body, the dark band over `sweepDegrees` of its
// perimeter (a full ring at 360, a C at less, none at 0) and the bright disk inside (0.8x).
cv::Mat thinBandImage(double sweepDegrees) {
  const int supersample = 4;
  cv::Mat big(240 * supersample, 320 * supersample, CV_8UC1, cv::Scalar(90));
  using dockring::test::supersampledBox;
  cv::ellipse(big, supersampledBox(kBandOuter, 1.2, supersample), cv::Scalar(200), cv::FILLED);
  if (sweepDegrees > 0) {
    const cv::RotatedRect band = supersampledBox(kBandOuter, 1.0, supersample);
    cv::ellipse(big, band.center,
                cv::Size(cvRound(band.size.width / 2), cvRound(band.size.height / 2)), band.angle,
                0, sweepDegrees, cv::Scalar(150), cv::FILLED);
  }
  cv::ellipse(big, supersampledBox(kBandOuter, 0.8, supersample), cv::Scalar(200), cv::FILLED);
  cv::Mat image;
  cv::resize(big, image, cv::Size(320, 240), 0, 0, cv::INTER_AREA);
  // Its own generator: the global one's state, and so the image, would depend on the tests run
  // before this one.
  cv::RNG rng(7);
  cv::Mat noise(image.size(), CV_16SC1);
  rng.fill(noise, cv::RNG::NORMAL, 0, 2);
  image.convertTo(image, CV_16SC1);
  image += noise;
  image.convertTo(image, CV_8UC1);
  return image;
}

}  // namespace

TEST_CASE("a thin dark band between a bright disk and rim: its outer edge is the ring", "[band]") {
  const cv::Mat image = thinBandImage(360);
  dockring::EllipseDetector detector;
  const auto d = detector.detect(image, DetectMode::Ring);
  REQUIRE(d.ellipses.size() == 1);
  CHECK(dockring::ellipseIoU(d.ellipses[0].ellipse, kBandOuter) >= 0.8);
  CHECK(std::hypot(d.ellipses[0].ellipse.x - kBandOuter.x, d.ellipses[0].ellipse.y - kBandOuter.y) <
        1.0);
  // The partner inside: the band's outer edge, as the detections line names it.
  CHECK(d.ellipses[0].partnerScale > 0.6);
  CHECK(d.ellipses[0].partnerScale < 0.9);

  dockring::DetectorOptions off;
  off.thinBand.enabled = false;
  dockring::EllipseDetector without(off);
  CHECK(without.detect(image, DetectMode::Ring).ellipses.empty());
}

TEST_CASE("the thin-band look sees the first look's edges, not the second look's", "[band]") {
  const cv::Mat image = thinBandImage(360);
  dockring::EllipseDetector detector;
  const auto d = detector.detect(image, DetectMode::Ring);
  REQUIRE(d.ellipses.size() == 1);
  // The second look ran at lower thresholds between them; its map was put back, not recomputed.
  dockring::EdgeMap firstLook;
  dockring::detectEdges(image, detector.options().edges, &firstLook);
  CHECK(cv::countNonZero(detector.edges().edges != firstLook.edges) == 0);
  dockring::EdgeMap faint;
  dockring::detectEdges(image, detector.options().edges, &faint);
  dockring::rethresholdEdges(detector.options().secondLook.cannyLow,
                             detector.options().secondLook.cannyHigh, &faint);
  CHECK(cv::countNonZero(faint.edges != firstLook.edges) > 0);

  // The same ring as without the second look in between.
  dockring::DetectorOptions noSecond;
  noSecond.secondLook.enabled = false;
  dockring::EllipseDetector without(noSecond);
  const auto w = without.detect(image, DetectMode::Ring);
  REQUIRE(w.ellipses.size() == 1);
  CHECK(w.ellipses[0].ellipse.x == d.ellipses[0].ellipse.x);
  CHECK(w.ellipses[0].ellipse.a == d.ellipses[0].ellipse.a);
  CHECK(w.ellipses[0].ellipse.b == d.ellipses[0].ellipse.b);
}

TEST_CASE("a bright disk with no band, or a band that does not go all round: not the ring",
          "[band]") {
  dockring::EllipseDetector detector;
  CHECK(detector.detect(thinBandImage(0), DetectMode::Ring).ellipses.empty());
  CHECK(detector.detect(thinBandImage(270), DetectMode::Ring).ellipses.empty());
  CHECK(detector.detect(thinBandImage(300), DetectMode::Ring).ellipses.empty());
}

TEST_CASE("thin-band options are checked", "[band]") {
  dockring::ThinBandOptions o;
  CHECK(o.Check().empty());
  o.rimInnerScale = 1.0;
  CHECK_FALSE(o.Check().empty());
  o = {};
  o.minSupport = 0;
  CHECK_FALSE(o.Check().empty());
}
