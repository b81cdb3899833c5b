// A defocused ring whose face is thin comes out small: the stronger face-to-body edge beside the
// hatch's pulls its gradient peak inward. The two-step model along the normals puts it back.
#include <catch2/catch.hpp>

#include <opencv2/imgproc.hpp>

#include "detector/detector.h"
#include "tests/test_scenes.h"

namespace {

using dockring::DetectMode;
using dockring::Ellipse;

// The hatch's edge, tilted so that the face (out to 1.3x) is 4.2 px wide along the minor axis.
const Ellipse kHatchEdge{200.4, 150.7, 28.0, 14.0, 1.6};

// Hatch 120 inside a face of 235 on a body of 60, blurred by a Gaussian of `sigma` px.
cv::Mat ringImage(double sigma) {
  const int supersample = 4;
  cv::Mat big(300 * supersample, 400 * supersample, CV_8UC1, cv::Scalar(60));
  cv::ellipse(big, dockring::test::supersampledBox(kHatchEdge, 1.3, supersample), cv::Scalar(235),
              cv::FILLED);
  cv::ellipse(big, dockring::test::supersampledBox(kHatchEdge, 1.0, supersample), cv::Scalar(120),
              cv::FILLED);
  cv::Mat image;
  cv::resize(big, image, cv::Size(400, 300), 0, 0, cv::INTER_AREA);
  if (sigma > 0) cv::GaussianBlur(image, image, cv::Size(0, 0), sigma);
  return image;
}

dockring::Detection detectWith(const cv::Mat& image, bool correction) {
  dockring::DetectorOptions options;
  options.blurCorrection.enabled = correction;
  dockring::EllipseDetector detector(options);
  return detector.detect(image, DetectMode::Ring);
}

}  // namespace

TEST_CASE("a defocused ring with a thin face: corrected to its true size", "[blur]") {
  const cv::Mat image = ringImage(3.2);
  const auto plain = detectWith(image, false);
  const auto corrected = detectWith(image, true);
  REQUIRE(plain.ellipses.size() == 1);
  REQUIRE(corrected.ellipses.size() == 1);
  // Without the correction the minor axis is short by about 2 px (IoU under 0.8).
  CHECK(kHatchEdge.b - plain.ellipses[0].ellipse.b > 1.5);
  CHECK(std::abs(corrected.ellipses[0].ellipse.b - kHatchEdge.b) < 0.8);
  CHECK(std::abs(corrected.ellipses[0].ellipse.a - kHatchEdge.a) < 0.8);
  CHECK(dockring::ellipseIoU(corrected.ellipses[0].ellipse, kHatchEdge) >= 0.9);
}

TEST_CASE("a moderately defocused ring: the face's level held where it is thin", "[blur]") {
  // At sigma 2 a narrower, brighter face fits the thin side nearly as well as the true one;
  // with the level of the wide side held the correction stays within the truth's 0.9 IoU.
  const auto corrected = detectWith(ringImage(2.0), true);
  REQUIRE(corrected.ellipses.size() == 1);
  CHECK(dockring::ellipseIoU(corrected.ellipses[0].ellipse, kHatchEdge) >= 0.9);
  CHECK(std::abs(corrected.ellipses[0].ellipse.b - kHatchEdge.b) < 1.0);
}

TEST_CASE("the blur is estimated; a sharp ring is left as found", "[blur]") {
  dockring::BlurScratch scratch;
  const dockring::BlurCorrectionOptions options;
  {
    dockring::EllipseDetector detector(dockring::DetectorOptions{});
    const cv::Mat image = ringImage(3.2);
    auto d = detectWith(image, false);
    REQUIRE(d.ellipses.size() == 1);
    detector.detect(image, DetectMode::Ring);
    // The detector's own smoothing (sigma 0.8) adds to the 3.2 px drawn.
    const double sigma =
        dockring::correctForBlur(detector.edges().gray, options, &scratch, &d.ellipses[0]);
    CHECK(sigma > 2.8);
    CHECK(sigma < 3.9);
  }
  const cv::Mat sharp = ringImage(0);
  dockring::EllipseDetector detector(dockring::DetectorOptions{});
  auto d = detectWith(sharp, false);
  REQUIRE(d.ellipses.size() == 1);
  detector.detect(sharp, DetectMode::Ring);
  const Ellipse before = d.ellipses[0].ellipse;
  CHECK(dockring::correctForBlur(detector.edges().gray, options, &scratch, &d.ellipses[0]) <
        options.minSigma);
  CHECK(d.ellipses[0].ellipse.a == before.a);
  CHECK(d.ellipses[0].ellipse.b == before.b);
  CHECK(d.ellipses[0].ellipse.x == before.x);
}

TEST_CASE("blur-correction options are checked", "[blur]") {
  dockring::BlurCorrectionOptions o;
  CHECK(o.Check().empty());
  o.normals = 4;
  CHECK_FALSE(o.Check().empty());
  o = {};
  o.maxShift = 0;
  CHECK_FALSE(o.Check().empty());
}
