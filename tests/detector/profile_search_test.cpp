#include <catch2/catch.hpp>

#include <opencv2/imgproc.hpp>

#include "detector/profile_search.h"
#include "tests/test_scenes.h"

using dockring::DetectedEllipse;
using dockring::Ellipse;
using dockring::Polarity;

namespace {

cv::Mat ringImage(const Ellipse& inner, int seed) {
  return dockring::test::ringScene({480, 360}, inner, 4, seed);
}

bool search(const cv::Mat& img, const Ellipse& predicted, double range, DetectedEllipse* out,
            Polarity polarity = Polarity::DarkInside) {
  dockring::ProfileScratch scratch;
  return dockring::searchAlongNormals(img, predicted, polarity, range, {}, {}, {}, &scratch, out);
}

}  // namespace

TEST_CASE("a ring a few pixels off the prediction is found and refitted") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> off(-4, 4), scale(0.92, 1.08);
  for (int trial = 0; trial < 20; ++trial) {
    const Ellipse ring{240 + off(rng), 180 + off(rng), 70 + 3 * off(rng), 45 + 2 * off(rng),
                       0.2 * trial};
    Ellipse predicted = ring;
    predicted.x += off(rng);
    predicted.y += off(rng);
    predicted.a *= scale(rng);
    predicted.b *= scale(rng);
    DetectedEllipse found;
    REQUIRE(search(ringImage(ring, trial), predicted, 12, &found));
    INFO("trial " << trial);
    CHECK(dockring::ellipseIoU(found.ellipse, ring) > 0.98);
    CHECK(std::hypot(found.ellipse.x - ring.x, found.ellipse.y - ring.y) < 0.3);
    CHECK(found.support >= 0.9);
    CHECK(found.polarity == Polarity::DarkInside);
  }
}

TEST_CASE("the points found are kept as four arcs, one per quarter, on the ellipse") {
  const Ellipse ring{240, 180, 80, 50, 0.4};
  dockring::ProfileScratch scratch;
  DetectedEllipse found;
  REQUIRE(dockring::searchAlongNormals(ringImage(ring, 3), ring, Polarity::DarkInside, 6, {}, {},
                                       {}, &scratch, &found));
  REQUIRE(scratch.arcs.arcs.size() == 4);
  for (int q = 0; q < 4; ++q) {
    const dockring::Arc& arc = scratch.arcs.arcs[q];
    CHECK(static_cast<int>(arc.quadrant) == q);
    CHECK(arc.size() > 10);
    const dockring::EllipseFrame frame(ring);
    for (int i = arc.begin; i < arc.end; ++i) {
      const cv::Point p = scratch.arcs.points[i];
      CHECK(std::abs(frame.rayDistance(p.x, p.y)) < 1.5);
    }
  }
}

TEST_CASE("a BGR frame gives the gray frame's answer") {
  const Ellipse ring{230, 190, 60, 52, 1.1};
  const cv::Mat gray = ringImage(ring, 5);
  cv::Mat bgr;
  cv::cvtColor(gray, bgr, cv::COLOR_GRAY2BGR);
  DetectedEllipse a, b;
  REQUIRE(search(gray, ring, 8, &a));
  REQUIRE(search(bgr, ring, 8, &b));
  CHECK(std::abs(a.ellipse.x - b.ellipse.x) < 0.05);
  CHECK(std::abs(a.ellipse.a - b.ellipse.a) < 0.05);
}

TEST_CASE("no ring, the other polarity or an unsupported image: no answer") {
  const Ellipse ring{240, 180, 70, 50, 0.0};
  DetectedEllipse found;
  cv::Mat blank(360, 480, CV_8UC1, cv::Scalar(70));
  dockring::test::addNoise(blank, 4, 9);
  CHECK_FALSE(search(blank, ring, 12, &found));
  // Clutter: random bright blobs give edges along many normals, but no ellipse backs them.
  cv::Mat clutter = blank.clone();
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> x(0, 479), y(0, 359), r(3, 15);
  for (int i = 0; i < 120; ++i) cv::circle(clutter, {x(rng), y(rng)}, r(rng), 200, cv::FILLED);
  CHECK_FALSE(search(clutter, ring, 12, &found));
  // A bright-inside ellipse has the wrong polarity for a dark-inside search, and back.
  const cv::Mat bright = dockring::test::ellipseImage({480, 360}, ring, 200, 60);
  CHECK_FALSE(search(bright, ring, 12, &found));
  CHECK(search(bright, ring, 12, &found, Polarity::BrightInside));
  // Depths other than 8 bits, odd channel counts and tiny frames are left to the detector.
  cv::Mat deep;
  ringImage(ring, 1).convertTo(deep, CV_16U, 256);
  CHECK_FALSE(search(deep, ring, 12, &found));
  CHECK_FALSE(search(cv::Mat(360, 480, CV_8UC2, cv::Scalar(0, 0)), ring, 12, &found));
  CHECK_FALSE(search(cv::Mat(6, 6, CV_8UC1, cv::Scalar(0)), ring, 12, &found));
}

TEST_CASE("a ring mostly outside the frame is not answered") {
  // Two thirds of the perimeter lie beyond the right edge (minInsideShare is a half).
  const Ellipse ring{520, 180, 80, 80, 0.0};
  cv::Mat img = ringImage(ring, 2);
  DetectedEllipse found;
  CHECK_FALSE(search(img, ring, 6, &found));
}

TEST_CASE("a ring partly hidden is not answered, but its support says it was near") {
  const Ellipse ring{240, 180, 80, 60, 0.3};
  cv::Mat img = ringImage(ring, 4);
  // Half the ring behind a panel of the background's gray.
  cv::rectangle(img, cv::Point(0, 0), cv::Point(240, 359), cv::Scalar(70), cv::FILLED);
  dockring::ProfileScratch scratch;
  DetectedEllipse found;
  CHECK_FALSE(dockring::searchAlongNormals(img, ring, Polarity::DarkInside, 6, {}, {}, {}, &scratch,
                                           &found));
  CHECK(scratch.support > 0.35);
  CHECK(scratch.support < 0.75);
  cv::Mat blank(360, 480, CV_8UC1, cv::Scalar(70));
  dockring::test::addNoise(blank, 4, 9);
  CHECK_FALSE(dockring::searchAlongNormals(blank, ring, Polarity::DarkInside, 6, {}, {}, {},
                                           &scratch, &found));
  CHECK(scratch.support < 0.3);
}

TEST_CASE("ProfileSearchOptions::Check names bad fields") {
  dockring::ProfileSearchOptions o;
  CHECK(o.Check().empty());
  o.minSupport = 0;
  CHECK(o.Check().find("min_support") != std::string::npos);
  o = {};
  o.refineRange = 0;
  CHECK(o.Check().find("refine_range") != std::string::npos);
  o = {};
  o.sampleSpacing = 0.5;
  CHECK(o.Check().find("sample_spacing") != std::string::npos);
  o = {};
  o.firstSampleSpacing = o.sampleSpacing - 1;  // the wide search denser than the final one
  CHECK(o.Check().find("first_sample_spacing") != std::string::npos);
  for (int bad : {23, 513}) {
    o = {};
    o.firstMaxSamples = bad;
    CHECK(o.Check().find("first_max_samples") != std::string::npos);
  }
}

TEST_CASE("a large ring's wide search with few samples ends where the full one does") {
  // The final search is not capped: the answer is the same to a small fraction of a pixel.
  const Ellipse ring{640, 480, 330, 250, 0.3};
  const cv::Mat image = dockring::test::ringScene({1280, 960}, ring, 4, 2);
  Ellipse predicted = ring;
  predicted.x += 14;
  predicted.y -= 10;
  predicted.a *= 1.05;
  dockring::ProfileScratch scratch;
  DetectedEllipse full, capped;
  dockring::ProfileSearchOptions o;
  REQUIRE(dockring::searchAlongNormals(image, predicted, Polarity::DarkInside, 40, o, {}, {},
                                       &scratch, &full));
  o.firstMaxSamples = 24;
  REQUIRE(dockring::searchAlongNormals(image, predicted, Polarity::DarkInside, 40, o, {}, {},
                                       &scratch, &capped));
  CHECK(std::hypot(capped.ellipse.x - full.ellipse.x, capped.ellipse.y - full.ellipse.y) < 0.05);
  CHECK(std::abs(capped.ellipse.a - full.ellipse.a) < 0.05);
  CHECK(std::hypot(full.ellipse.x - ring.x, full.ellipse.y - ring.y) < 0.3);
  CHECK(capped.support >= 0.9);
}

TEST_CASE("edge points along the normals of a found ellipse lie on its boundary") {
  const Ellipse ring{240, 180, 80, 50, 0.4};
  Ellipse found = ring;  // as a detector reports it: a pixel or so off
  found.x += 1.2;
  found.a -= 0.8;
  const cv::Mat image = ringImage(ring, 5);
  dockring::ProfileScratch scratch;
  const int n =
      dockring::edgePointsAlongNormals(image, found, Polarity::DarkInside, 4, {}, 2.0, &scratch);
  // One sample every 3 px of the 410 px perimeter, nearly all on the edge.
  CHECK(n >= 120);
  REQUIRE(static_cast<int>(scratch.kept.size()) == n);
  const dockring::EllipseFrame truth(ring);
  for (const Eigen::Vector2d& p : scratch.kept)
    CHECK(std::abs(truth.rayDistance(p.x(), p.y())) < 0.6);
  // The other polarity's boundary is not there, and a blank frame has none.
  CHECK(dockring::edgePointsAlongNormals(image, found, Polarity::BrightInside, 4, {}, 2.0,
                                         &scratch) == 0);
  CHECK(dockring::edgePointsAlongNormals(cv::Mat(360, 480, CV_8UC1, cv::Scalar(90)), found,
                                         Polarity::DarkInside, 4, {}, 2.0, &scratch) == 0);
  CHECK(scratch.kept.empty());
}
