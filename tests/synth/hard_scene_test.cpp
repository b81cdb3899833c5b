#include <catch2/catch.hpp>

#include <set>

#include <opencv2/imgproc.hpp>

#include "synth/hard_scene.h"

using dockring::HardOccluder;

TEST_CASE("the visible share is exact for simple occluders and the frame edge") {
  const dockring::Ellipse circle{100, 100, 40, 40, 0};
  CHECK(dockring::visibleShare(circle, {}, {200, 200}) == Approx(1.0));
  // Half the circle left of x = 0.
  const dockring::Ellipse cut{0, 100, 40, 40, 0};
  CHECK(dockring::visibleShare(cut, {}, {200, 200}) == Approx(0.5).margin(0.01));
  // A disk of the same radius centred on the circle hides the arc within 60 degrees: a third.
  HardOccluder disk;
  disk.shape = HardOccluder::Shape::Disk;
  disk.centre = {140, 100};
  disk.radius = 40;
  CHECK(dockring::visibleShare(circle, {disk}, {200, 200}) == Approx(1.0 - 1.0 / 3).margin(0.01));
}

TEST_CASE("yardstick specs cycle the conditions, then the negatives, the same for a seed") {
  std::set<int> conditions, negatives;
  for (int i = 0; i < 2 * dockring::kHardConditions; ++i) {
    const auto s = dockring::hardSceneSpec(3, i, 2 * dockring::kHardConditions);
    CHECK(s.negative == dockring::HardNegative::None);
    conditions.insert(static_cast<int>(s.condition));
  }
  for (int i = 0; i < dockring::kHardNegatives; ++i) {
    const auto s = dockring::hardSceneSpec(3, 100 + i, 100);
    negatives.insert(static_cast<int>(s.negative));
  }
  CHECK(conditions.size() == dockring::kHardConditions);
  CHECK(negatives.size() == dockring::kHardNegatives);
  const auto a = dockring::hardSceneSpec(9, 4, 10), b = dockring::hardSceneSpec(9, 4, 10);
  CHECK(a.ring.x == b.ring.x);
  CHECK(a.occluders.size() == b.occluders.size());
}

TEST_CASE("occluded stills leave the share they were drawn for, within 10-50 % hidden") {
  for (int i = 0; i < 30; ++i) {
    const auto s = dockring::hardSceneSpec(2, i, 30);
    if (s.condition != dockring::HardCondition::Bar &&
        s.condition != dockring::HardCondition::Blob &&
        s.condition != dockring::HardCondition::FrameEdge) {
      continue;
    }
    const double v = dockring::visibleShare(s.ring, s.occluders, s.size);
    CHECK(v >= 0.48);
    CHECK(v <= 0.92);
  }
}

TEST_CASE("the drawn boundary lies on the truth: the hatch is dark inside, the face bright out") {
  dockring::HardSceneSpec s;
  s.size = {320, 240};
  s.ring = {160, 120, 50, 35, 0.6};
  s.face = 200;
  s.hatch = 50;
  const auto scene = dockring::renderHardScene(s);
  REQUIRE(scene.truth);
  cv::Mat gray;
  cv::cvtColor(scene.image, gray, cv::COLOR_BGR2GRAY);
  int checked = 0;
  for (double t = 0.1; t < 6.2; t += 0.4) {
    const Eigen::Vector2d p = dockring::ellipsePoint(*scene.truth, t);
    const Eigen::Vector2d n = dockring::ellipseNormal(*scene.truth, t);
    const Eigen::Vector2d in = p - 3 * n, out = p + 3 * n;
    // Away from the marker ring and the texture: hatch inside, face outside, mid-grey on it.
    CHECK(gray.at<uchar>(cvRound(in.y()), cvRound(in.x())) == 50);
    CHECK(gray.at<uchar>(cvRound(out.y()), cvRound(out.x())) >= 190);
    ++checked;
  }
  CHECK(checked > 10);
  CHECK(scene.contrast == Approx(150));
  CHECK(scene.visibleShare == Approx(1.0));
}

TEST_CASE("a ring-free still's arm leaves a partial circle's gap and a crescent's bite in view") {
  // Just inside the distractor's outline (0.97 of it: in a C stroke, a wedge-cut disk or a
  // crescent) the face shows through where the distractor has its gap or bite; with the still's arm
  // drawn, every such sample must still show the face.
  int checked = 0;
  for (int i = 0; i < 400 && checked < 12; ++i) {
    dockring::HardSceneSpec s = dockring::hardSceneSpec(1, i, 0);
    if (s.occluders.empty() || (s.negative != dockring::HardNegative::PartialCircle &&
                                s.negative != dockring::HardNegative::Crescent)) {
      continue;
    }
    s.degradation = {};
    dockring::HardSceneSpec bare = s;
    bare.occluders.clear();
    cv::Mat withArm, without;
    cv::cvtColor(dockring::renderHardScene(s).image, withArm, cv::COLOR_BGR2GRAY);
    cv::cvtColor(dockring::renderHardScene(bare).image, without, cv::COLOR_BGR2GRAY);
    dockring::Ellipse inner = s.distractor;
    inner.a *= 0.97;
    inner.b *= 0.97;
    int gap = 0, hidden = 0;
    for (int k = 0; k < 720; ++k) {
      const Eigen::Vector2d p = dockring::ellipsePoint(inner, 2 * M_PI * k / 720);
      const int x = cvRound(p.x()), y = cvRound(p.y());
      if (x < 0 || y < 0 || x >= without.cols || y >= without.rows) continue;
      if (std::abs(without.at<uchar>(y, x) - s.face) > 1) continue;
      ++gap;
      hidden += withArm.at<uchar>(y, x) != without.at<uchar>(y, x);
    }
    CHECK(gap > 0);
    CHECK(hidden == 0);
    ++checked;
  }
  CHECK(checked == 12);
}
