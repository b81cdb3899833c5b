#include <catch2/catch.hpp>

#include <opencv2/imgproc.hpp>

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

TEST_CASE("a sequence through a wide-angle lens draws the ring where the lens puts it") {
  dockring::ApproachOptions o;
  o.width = 480;
  o.height = 360;
  o.frames = 40;
  o.seed = 6;
  const dockring::SynthSequence pinhole(o);
  o.distortion = {-0.3, 0.08, 0, 0};
  const dockring::SynthSequence lens(o);
  int compared = 0;
  for (int i = 30; i < 40; ++i) {
    const auto ideal = pinhole.frame(i), seen = lens.frame(i);
    if (!ideal.truth || !seen.truth) continue;
    // The same pose; a barrel lens pulls the ring toward the middle and shrinks it.
    CHECK(seen.pose.centre == ideal.pose.centre);
    const cv::Point2d middle((o.width - 1) / 2.0, (o.height - 1) / 2.0);
    CHECK(std::hypot(seen.truth->x - middle.x, seen.truth->y - middle.y) <
          std::hypot(ideal.truth->x - middle.x, ideal.truth->y - middle.y) + 1e-9);
    CHECK(seen.truth->a < ideal.truth->a);
    // The hatch is dark inside the distorted truth and the face bright just outside it, nearly
    // all round (an occluder of the degradations may cover some).
    cv::Mat gray;
    cv::cvtColor(seen.image, gray, cv::COLOR_BGR2GRAY);
    int brighterOutside = 0;
    for (int k = 0; k < 32; ++k) {
      const double t = 2 * M_PI * k / 32;
      auto at = [&](double scale) {
        dockring::Ellipse e = *seen.truth;
        e.a *= scale;
        e.b *= scale;
        const Eigen::Vector2d p = dockring::ellipsePoint(e, t);
        return double(gray.at<uint8_t>(cv::Point(std::lround(p.x()), std::lround(p.y()))));
      };
      brighterOutside += at(1.1) > at(0.9) + 30;
    }
    CHECK(brighterOutside >= 24);
    ++compared;
  }
  CHECK(compared >= 5);
}
