// A ring whose hatch fades into its face on one side (light falling across it) is found by its
// grey stepping the right way all round; a ring whose hatch is cut (the face's grey fills a
// wedge) and an ellipse beside the outline are not.
#include <catch2/catch.hpp>

#include <opencv2/imgproc.hpp>

#include "detector/detector.h"
#include "detector/faint_side.h"
#include "tests/test_scenes.h"

namespace {

using dockring::DetectMode;
using dockring::Ellipse;
using dockring::Polarity;

const Ellipse kHatch{200.3, 150.6, 60.0, 52.0, 0.3};
constexpr double kFace = 200;

// The hatch `contrast(x)` grey levels below the face: one grey per column, so the contrast
// changes across the ring as light falling from one side would make it.
template <typename Contrast>
cv::Mat shadedRing(Contrast contrast, bool cutWedge) {
  const int supersample = 4;
  const cv::Size size(400 * supersample, 300 * supersample);
  cv::Mat face(size, CV_8UC1, cv::Scalar(60));
  cv::ellipse(face, dockring::test::supersampledBox(kHatch, 1.3, supersample), cv::Scalar(kFace),
              cv::FILLED);
  cv::Mat hatchMask(size, CV_8UC1, cv::Scalar(0));
  cv::ellipse(hatchMask, dockring::test::supersampledBox(kHatch, 1.0, supersample), cv::Scalar(255),
              cv::FILLED);
  if (cutWedge) {
    // A partial circle: a wedge of 70 degrees about the faint side shows the face.
    const cv::Point c(static_cast<int>(kHatch.x * supersample),
                      static_cast<int>(kHatch.y * supersample));
    cv::ellipse(hatchMask, c, cv::Size(100 * supersample, 100 * supersample), 0, 145, 215,
                cv::Scalar(0), cv::FILLED);
  }
  cv::Mat big = face.clone();
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      if (hatchMask.at<uchar>(y, x)) {
        big.at<uchar>(y, x) = cv::saturate_cast<uchar>(kFace - contrast(x / supersample));
      }
    }
  }
  cv::Mat image;
  cv::resize(big, image, cv::Size(400, 300), 0, 0, cv::INTER_AREA);
  dockring::test::addNoise(image, 1.0, 7);
  return image;
}

// 30 grey levels on the right, fading to 2.5 on the left.
double fading(int x) {
  return 2.5 + 27.5 * std::clamp((x - 140) / 120.0, 0.0, 1.0);
}

dockring::Detection detectWith(const cv::Mat& image, bool faintSide) {
  dockring::DetectorOptions options;
  options.faintSide.enabled = faintSide;
  // With blurred_look on, the frame halved finds this ring too (its faint side is twice as
  // steep there): the rule at full resolution is what is tested.
  options.blurredLook.enabled = false;
  dockring::EllipseDetector detector(options);
  return detector.detect(image, DetectMode::Ring);
}

}  // namespace

TEST_CASE("the grey steps the right way all round a ring with a faint side", "[faint]") {
  const cv::Mat image = shadedRing(fading, false);
  const dockring::FaintSideOptions options;
  const double step = dockring::weakestSectorStep(image, kHatch, Polarity::DarkInside, options);
  // The faint side's 2.5 to 4 grey levels (a sector spans part of the fade).
  CHECK(step > options.minStep);
  CHECK(step < 5);
  // Read as bright inside, the same boundary steps the wrong way.
  CHECK(dockring::weakestSectorStep(image, kHatch, Polarity::BrightInside, options) <
        options.minStep);
}

TEST_CASE("a cut hatch, or an ellipse beside the outline, has a sector without the step",
          "[faint]") {
  const dockring::FaintSideOptions options;
  const cv::Mat cut = shadedRing([](int) { return 30.0; }, true);
  CHECK(dockring::weakestSectorStep(cut, kHatch, Polarity::DarkInside, options) < options.minStep);
  // Inside the outline by 3 px all round: the steps lie off the perimeter.
  const cv::Mat whole = shadedRing([](int) { return 30.0; }, false);
  Ellipse inside = kHatch;
  inside.a -= 3;
  inside.b -= 3;
  CHECK(dockring::weakestSectorStep(whole, inside, Polarity::DarkInside, options) == 0);
  CHECK(dockring::weakestSectorStep(whole, kHatch, Polarity::DarkInside, options) > 20);
}

TEST_CASE("a motion-blurred hatch still steps at its perimeter: a ramp rises all along",
          "[faint]") {
  // The ring smeared 13 px sideways (a camera jolt): across the left and right sides the step
  // is a ramp, whose steepest pixel the noise puts anywhere along it.
  const cv::Mat sharp = shadedRing([](int) { return 30.0; }, false);
  cv::Mat blurred;
  cv::blur(sharp, blurred, cv::Size(13, 1));
  dockring::test::addNoise(blurred, 1.0, 11);
  dockring::FaintSideOptions options;
  CHECK(dockring::weakestSectorStep(blurred, kHatch, Polarity::DarkInside, options) >
        options.minStep);
  // Asking for the steepest pixel itself within max_rise_offset loses those sides.
  options.minNearRiseShare = 1;
  CHECK(dockring::weakestSectorStep(blurred, kHatch, Polarity::DarkInside, options) == 0);
}

TEST_CASE("a ring whose hatch fades on one side is found by its faint side", "[faint]") {
  const cv::Mat image = shadedRing(fading, false);
  const auto without = detectWith(image, false);
  const auto with = detectWith(image, true);
  // The edge map holds the bright side only: without the rule no ring stands.
  CHECK(without.ellipses.empty());
  REQUIRE(with.ellipses.size() == 1);
  CHECK(dockring::ellipseIoU(with.ellipses[0].ellipse, kHatch) > 0.95);
  CHECK(with.ellipses[0].support < 0.85);
}

TEST_CASE("a cut hatch as faint as the faint side is still no ring", "[faint]") {
  // The same shading, and the faint side cut away: the edge support is alike, the step is not.
  const cv::Mat image = shadedRing(fading, true);
  CHECK(detectWith(image, true).ellipses.empty());
}

TEST_CASE("faint-side options out of range are named", "[faint]") {
  dockring::DetectorOptions options;
  CHECK(options.Check().empty());
  options.faintSide.sectors = 2;
  CHECK(options.Check() == "faint_side.sectors must be in [4, 64]");
  options.faintSide = {};
  options.faintSide.reach = 12;
  CHECK(options.Check() == "faint_side.reach must be in [2, 8]");
  options.faintSide = {};
  options.faintSide.minStep = 0;
  CHECK(options.Check() == "faint_side.min_step must be > 0");
  options = {};
  options.faintSide.minNearRiseShare = 1.5;
  CHECK(options.Check() == "faint_side.min_near_rise_share must be in [0, 1]");
}
