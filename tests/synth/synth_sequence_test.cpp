#include <catch2/catch.hpp>

#include "synth/synth_sequence.h"

TEST_CASE("a sequence gives truth exactly on ring frames, the same frames for the same seed") {
  dockring::ApproachOptions o;
  o.width = 320;
  o.height = 240;
  o.frames = 12;
  o.negatives = 3;
  const dockring::SynthSequence s1(o), s2(o);
  int negatives = 0;
  for (int i = 0; i < s1.size(); ++i) {
    const auto f = s1.frame(i);
    CHECK(f.truth.has_value() == f.pose.ringVisible);
    negatives += f.truth ? 0 : 1;
    CHECK(f.image.size() == cv::Size(320, 240));
    CHECK(f.image.type() == CV_8UC3);
  }
  CHECK(negatives == 3);
  CHECK(cv::norm(s1.frame(4).image, s2.frame(4).image, cv::NORM_INF) == 0);
}
