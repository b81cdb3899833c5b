#include "detector/grey_samples.h"

#include <catch2/catch.hpp>

namespace {

using dockring::Ellipse;

// A frame of grey `left` left of x = 100 and `right` from there on.
cv::Mat halves(int left, int right) {
  cv::Mat image(200, 200, CV_8UC1, cv::Scalar(left));
  image(cv::Rect(100, 0, 100, 200)).setTo(right);
  return image;
}

}  // namespace

TEST_CASE("greys around an ellipse on an even frame are its grey") {
  const cv::Mat image(200, 200, CV_8UC1, cv::Scalar(77));
  const Ellipse e{100, 100, 40, 25, 0.3};
  CHECK(dockring::meanGreyAt(image, e, 1.5) == 77);
  CHECK(dockring::medianGreyAt(image, e, 1.5) == 77);
  for (double g : dockring::sectorMedianGreys(image, e, 1.5)) CHECK(g == 77);
}

TEST_CASE("a circle across two halves: each sector reads its half, the mean lies between") {
  const cv::Mat image = halves(40, 200);
  const Ellipse e{100.5, 100, 50, 50, 0};
  // Parameter 0 points right (+x): sectors 0-3 and 12-15 lie on the bright half.
  const auto greys = dockring::sectorMedianGreys(image, e, 1.0);
  for (int k = 0; k < dockring::kGreySectors; ++k) CHECK(greys[k] == (k < 4 || k >= 12 ? 200 : 40));
  CHECK(dockring::meanGreyAt(image, e, 1.0) == Approx(120).margin(10));
  // The median of 32 points follows whichever half holds more of them.
  CHECK(dockring::medianGreyAt(image, {130, 100, 50, 50, 0}, 1.0) == 200);
}

TEST_CASE("points off the frame are skipped; a sector with none reads -1") {
  const cv::Mat image = halves(40, 200);
  CHECK(dockring::meanGreyAt(image, {-500, -500, 10, 10, 0}, 1.0) == -1);
  CHECK(dockring::medianGreyAt(image, {-500, -500, 10, 10, 0}, 1.0) == -1);
  // Centred on the top edge: the upper half of the circle (sectors 8-15, y < 0) is off it.
  const auto greys = dockring::sectorMedianGreys(image, {150, 0, 30, 30, 0}, 1.0);
  for (int k = 1; k < 8; ++k) CHECK(greys[k] == 200);
  for (int k = 9; k < 16; ++k) CHECK(greys[k] == -1);
}
