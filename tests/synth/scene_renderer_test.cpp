#include <catch2/catch.hpp>

#include <opencv2/imgproc.hpp>

#include "synth/scene_renderer.h"

namespace {
struct Gradients {
  cv::Mat dx, dy;
  double magnitude(const Eigen::Vector2d& p) const {
    const int x = static_cast<int>(std::lround(p.x())), y = static_cast<int>(std::lround(p.y()));
    return std::hypot(dx.at<float>(y, x), dy.at<float>(y, x));
  }
};

Gradients gradientsOf(const cv::Mat& bgr) {
  cv::Mat gray;
  cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
  Gradients g;
  cv::Sobel(gray, g.dx, CV_32F, 1, 0);
  cv::Sobel(gray, g.dy, CV_32F, 0, 1);
  return g;
}
}  // namespace

TEST_CASE("the truth lies on the rendered ring edge, dark inside") {
  dockring::ApproachOptions o;
  o.frames = 30;
  o.seed = 8;
  const auto poses = dockring::planApproach(o);
  const dockring::SceneStyle style = dockring::styleForSeed(o.seed);
  for (int i : {10, 18, 25, 29}) {
    const auto e = dockring::imageOfCircle(poses[i], o.ringRadius, o.width, o.height);
    REQUIRE(e.has_value());
    REQUIRE(e->b > 12);
    const Gradients g =
        gradientsOf(dockring::renderScene(poses[i], o.ringRadius, style, o.width, o.height));
    int samples = 0, peaked = 0, outward = 0;
    for (double t = 0; t < 6.28; t += 0.05) {
      const Eigen::Vector2d p = dockring::ellipsePoint(*e, t), n = dockring::ellipseNormal(*e, t);
      if (p.x() < 3 || p.y() < 3 || p.x() > o.width - 4 || p.y() > o.height - 4) continue;
      ++samples;
      const double on = g.magnitude(p);
      if (on > g.magnitude(p + 2.5 * n) && on > g.magnitude(p - 2.5 * n)) ++peaked;
      const int x = static_cast<int>(std::lround(p.x())), y = static_cast<int>(std::lround(p.y()));
      if (g.dx.at<float>(y, x) * n.x() + g.dy.at<float>(y, x) * n.y() > 0) ++outward;
    }
    INFO("frame " << i);
    CHECK(samples > 100);
    CHECK(peaked >= 0.9 * samples);
    CHECK(outward >= 0.95 * samples);
  }
}

TEST_CASE("a negative frame has no dark hatch where the ring would be") {
  dockring::ApproachOptions o;
  o.frames = 30;
  auto poses = dockring::planApproach(o);
  dockring::ApproachPose pose = poses[25];
  const auto e = dockring::imageOfCircle(pose, o.ringRadius, o.width, o.height);
  const dockring::SceneStyle style = dockring::styleForSeed(o.seed);
  const cv::Mat with = dockring::renderScene(pose, o.ringRadius, style, o.width, o.height);
  pose.ringVisible = false;
  const cv::Mat without = dockring::renderScene(pose, o.ringRadius, style, o.width, o.height);
  cv::Mat mask = cv::Mat::zeros(with.size(), CV_8UC1);
  cv::ellipse(mask,
              cv::RotatedRect(cv::Point2f(e->x, e->y), cv::Size2f(1.6 * e->a, 1.6 * e->b),
                              e->angleRad * 180 / M_PI),
              cv::Scalar(255), cv::FILLED);
  // The hatch (with its small marker ring) is dark; the body panel behind it is not.
  CHECK(cv::mean(with, mask)[1] < 50);
  CHECK(cv::mean(without, mask)[1] > 60);
}

TEST_CASE("rendering is deterministic") {
  dockring::ApproachOptions o;
  o.frames = 5;
  const auto poses = dockring::planApproach(o);
  const auto style = dockring::styleForSeed(1);
  const cv::Mat a = dockring::renderScene(poses[3], o.ringRadius, style, 320, 240);
  const cv::Mat b = dockring::renderScene(poses[3], o.ringRadius, style, 320, 240);
  CHECK(cv::norm(a, b, cv::NORM_INF) == 0);
}
