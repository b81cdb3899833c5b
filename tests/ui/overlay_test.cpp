#include "ui/overlay.h"

#include <catch2/catch.hpp>

namespace {

int magentaNear(const cv::Mat& frame, cv::Point at, int radius) {
  int n = 0;
  for (int y = at.y - radius; y <= at.y + radius; ++y) {
    for (int x = at.x - radius; x <= at.x + radius; ++x) {
      const cv::Vec3b c = frame.at<cv::Vec3b>(y, x);
      n += c[0] > 150 && c[1] < 100 && c[2] > 150;
    }
  }
  return n;
}

}  // namespace

TEST_CASE("the pose marks are the ring centre's cross and the normal's arrow") {
  cv::Mat frame(240, 320, CV_8UC3, cv::Scalar(30, 30, 30));
  dockring::drawPoseMarks({{100, 120}, {160, 150}}, &frame);
  CHECK(magentaNear(frame, {100, 120}, 3) > 5);  // the cross
  CHECK(magentaNear(frame, {130, 135}, 2) > 0);  // along the arrow
  CHECK(magentaNear(frame, {160, 150}, 3) > 2);  // its head
  CHECK(magentaNear(frame, {250, 60}, 10) == 0);
}
