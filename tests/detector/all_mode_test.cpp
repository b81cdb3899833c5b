// All mode's acceptance of two-arc candidates and its crossing test, on drawn scenes.
#include <catch2/catch.hpp>

#include "detector/detector.h"
#include "tests/test_scenes.h"

using dockring::DetectMode;
using dockring::Ellipse;

namespace {
const Ellipse kDisk{200, 150, 70, 60, 0.0};

// Where the disk's lower part is hidden: 6 px below its centre (the lower quarters' arcs that
// remain are shorter than all.min_arc_length), so a little over half its perimeter shows.
constexpr int kHiddenFrom = 156;

// A dark disk whose lower part is hidden under the background's grey.
cv::Mat halfHiddenDisk() {
  cv::Mat img = dockring::test::ellipseImage({400, 300}, kDisk, 40, 150);
  img(cv::Rect(0, kHiddenFrom, img.cols, img.rows - kHiddenFrom)).setTo(150);
  return img;
}

// Vertical stripes over the hidden part: many edges across the disk's unseen perimeter.
void stripeFrom(int top, cv::Mat* img) {
  for (int x = 0; x < img->cols; ++x) {
    const uchar v = (x / 5) % 2 ? 90 : 210;
    for (int y = top; y < img->rows; ++y) img->at<uchar>(y, x) = v;
  }
}

bool finds(const dockring::DetectorOptions& o, const cv::Mat& img, const Ellipse& truth) {
  dockring::EllipseDetector detector(o);
  for (const auto& d : detector.detect(img, DetectMode::All).ellipses) {
    if (dockring::ellipseIoU(d.ellipse, truth) > 0.9) return true;
  }
  return false;
}
}  // namespace

TEST_CASE("all mode takes a large rim seen in two quarters, backed along half its perimeter") {
  const cv::Mat img = halfHiddenDisk();
  const dockring::DetectorOptions defaults;
  CHECK(finds(defaults, img, kDisk));
  // The two-arc bar of validation.min_support_two_arcs alone (0.8) turns it away...
  dockring::DetectorOptions strict;
  strict.all.largeTwoArcAxis = 1e9;
  CHECK_FALSE(finds(strict, img, kDisk));
  // ... and the lower bar is for large ellipses only.
  dockring::DetectorOptions small;
  small.all.largeTwoArcAxis = 80;
  CHECK_FALSE(finds(small, img, kDisk));
}

TEST_CASE("all mode rejects a two-arc fit whose unbacked half runs through texture") {
  cv::Mat img = halfHiddenDisk();
  stripeFrom(kHiddenFrom + 2, &img);
  const dockring::DetectorOptions defaults;
  CHECK_FALSE(finds(defaults, img, kDisk));
  // Without the crossing bound the same fit passes the support bar: the stripes are the reason.
  dockring::DetectorOptions uncrossed;
  uncrossed.all.maxCrossedShareTwoArcs = 1;
  CHECK(finds(uncrossed, img, kDisk));
}

TEST_CASE("all mode's crossing bound also holds for three-arc fits") {
  // A whole dark disk over stripes that reach up into it: three and four quarters are seen,
  // and the lower perimeter runs through the stripes' edges.
  cv::Mat img = dockring::test::ellipseImage({400, 300}, kDisk, 40, 150);
  stripeFrom(int(kDisk.y + 0.3 * kDisk.b), &img);
  dockring::DetectorOptions loose;
  loose.all.maxCrossedShare = 1;
  loose.all.maxCrossedShareTwoArcs = 1;
  dockring::DetectorOptions tight = loose;
  tight.all.maxCrossedShare = 0.05;
  tight.all.maxCrossedShareTwoArcs = 0.05;
  CHECK(finds(loose, img, kDisk));
  CHECK_FALSE(finds(tight, img, kDisk));
}

TEST_CASE("all mode's options check their new bounds") {
  dockring::DetectorOptions o;
  CHECK(o.Check().empty());
  o.all.largeTwoArcSupport = 1.5;
  CHECK(o.Check() == "all.large_two_arc_support must be in [0, 1]");
  o = {};
  o.all.maxCrossedShare = -0.1;
  CHECK(o.Check() == "all.max_crossed_share must be in [0, 1]");
  o = {};
  o.all.maxCrossedShareTwoArcs = 2;
  CHECK(o.Check() == "all.max_crossed_share_two_arcs must be in [0, 1]");
  o = {};
  o.all.minInsideShare = 0;
  CHECK(o.Check() == "all.min_inside_share must be in (0, 1]");
  o = {};
  o.all.largeTwoArcAxis = -1;
  CHECK(o.Check() == "all.large_two_arc_axis must be >= 0");
}
