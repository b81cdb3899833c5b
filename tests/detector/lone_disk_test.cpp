#include "detector/lone_disk.h"

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

namespace {

using dockring::DetectedEllipse;
using dockring::Ellipse;
using dockring::LoneDiskOptions;

// A dark disk of radius 40 at (100, 100) on ground of grey `left` left of x = 110 and `right`
// to its right: across the border it lies over two things.
cv::Mat diskOn(int left, int right) {
  cv::Mat image(200, 220, CV_8UC1, cv::Scalar(left));
  image(cv::Rect(110, 0, 110, 200)).setTo(right);
  cv::circle(image, {100, 100}, 40, cv::Scalar(20), cv::FILLED);
  return image;
}

// The same disk on a face lit from the left: grey 220 at x = 0 falling to 60 at the far side.
cv::Mat diskOnShadedFace() {
  cv::Mat image(200, 220, CV_8UC1);
  for (int x = 0; x < image.cols; ++x) image.col(x).setTo(220 - 160 * x / (image.cols - 1));
  cv::circle(image, {100, 100}, 40, cv::Scalar(20), cv::FILLED);
  return image;
}

const Ellipse kDisk{100, 100, 40, 40, 0};

DetectedEllipse lone() {
  DetectedEllipse c;
  c.ellipse = kDisk;
  c.polarity = dockring::Polarity::DarkInside;
  c.support = 1.0;
  return c;
}

}  // namespace

TEST_CASE("surroundings lit smoothly, or with one glint, are even; a step is not") {
  CHECK(dockring::surroundUnevenness(diskOn(180, 180), kDisk, 1.15) == 0);
  // A gradient of 160 grey levels across the frame, about 75 across the disk's surroundings.
  CHECK(dockring::surroundUnevenness(diskOnShadedFace(), kDisk, 1.15) < 5);
  cv::Mat glint = diskOn(180, 180);
  cv::circle(glint, {146, 100}, 4, cv::Scalar(255), cv::FILLED);
  CHECK(dockring::surroundUnevenness(glint, kDisk, 1.15) < 5);
  // Over a bright face and dark ground: the step leaves far more than any smooth light fits.
  CHECK(dockring::surroundUnevenness(diskOn(180, 60), kDisk, 1.15) > 20);
}

TEST_CASE("a lone disk over a bright face and dark ground is passed over, one on a face not") {
  CHECK(dockring::isLoneDisk(diskOn(180, 60), lone(), {}));
  CHECK_FALSE(dockring::isLoneDisk(diskOn(180, 180), lone(), {}));
  CHECK_FALSE(dockring::isLoneDisk(diskOnShadedFace(), lone(), {}));
  LoneDiskOptions lenient;
  lenient.maxUnevenness = 100;
  CHECK_FALSE(dockring::isLoneDisk(diskOn(180, 60), lone(), lenient));
  LoneDiskOptions off;
  off.enabled = false;
  CHECK_FALSE(dockring::isLoneDisk(diskOn(180, 60), lone(), off));
}

TEST_CASE("a disk with a concentric partner, or partly hidden, is never a lone disk") {
  const cv::Mat image = diskOn(180, 60);
  DetectedEllipse paired = lone();
  paired.partnerScale = 1.3;
  CHECK_FALSE(dockring::isLoneDisk(image, paired, {}));
  DetectedEllipse hidden = lone();
  hidden.visibleShare = 0.8;
  CHECK_FALSE(dockring::isLoneDisk(image, hidden, {}));
}

TEST_CASE("LoneDiskOptions::Check names the bad value") {
  CHECK(LoneDiskOptions{}.Check().empty());
  LoneDiskOptions o;
  o.scale = 1.0;
  CHECK(o.Check().find("lone_disk.scale") != std::string::npos);
  o = {};
  o.maxUnevenness = -1;
  CHECK(o.Check().find("lone_disk.max_unevenness") != std::string::npos);
  o = {};
  o.minVisibleShare = 1.5;
  CHECK(o.Check().find("lone_disk.min_visible_share") != std::string::npos);
}
