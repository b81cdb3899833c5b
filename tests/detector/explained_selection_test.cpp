#include <catch2/catch.hpp>

#include "detector/explained_selection.h"
#include "tests/test_scenes.h"

using dockring::DetectedEllipse;
using dockring::Ellipse;
using dockring::Polarity;

namespace {

DetectedEllipse candidate(const Ellipse& e, Polarity polarity, double quality) {
  DetectedEllipse d;
  d.ellipse = e;
  d.polarity = polarity;
  d.quality = quality;
  d.support = 0.9;
  return d;
}

// keepExplaining with default options on `img`'s edges, all mode's support direction.
std::vector<DetectedEllipse> kept(const cv::Mat& img, std::vector<DetectedEllipse> c) {
  dockring::EdgeMap edges;
  dockring::detectEdges(img, {}, &edges);
  dockring::ValidationOptions validation;
  validation.supportCosine = 0.99;
  dockring::ExplainedScratch scratch;
  dockring::keepExplaining({}, {}, edges, validation, &c, &scratch, nullptr);
  return c;
}

}  // namespace

TEST_CASE("backing pixels lie on the ellipse, about one per pixel of its perimeter") {
  const Ellipse e{120, 100, 60, 40, 0.3};
  const cv::Mat img = dockring::test::ellipseImage({240, 200}, e, 40, 190);
  dockring::EdgeMap edges;
  dockring::detectEdges(img, {}, &edges);
  std::vector<cv::Point> backing;
  dockring::backingPixels(edges, e, Polarity::DarkInside, {}, &backing);
  CHECK(backing.size() >= 0.95 * dockring::ellipsePerimeter(e));
  const dockring::EllipseFrame frame(e);
  for (const cv::Point& p : backing) REQUIRE(std::abs(frame.rayDistance(p.x, p.y)) < 2.0);
  // The other polarity: the gradient points the other way everywhere.
  dockring::backingPixels(edges, e, Polarity::BrightInside, {}, &backing);
  CHECK(backing.empty());
}

TEST_CASE("two concentric rims overlapping by IoU 0.75 are both kept") {
  // A coin: a bright rim (outer boundary bright inside) around a darker face.
  const Ellipse outer{120, 110, 60, 50, 0.2}, inner{120, 110, 52, 43, 0.2};
  REQUIRE(dockring::ellipseIoU(outer, inner) > 0.7);
  REQUIRE(dockring::ellipseIoU(outer, inner) < 0.8);
  cv::Mat img(220, 240, CV_8UC1, cv::Scalar(60));
  dockring::test::fillEllipse(img, outer, 200);
  dockring::test::fillEllipse(img, inner, 100);
  const std::vector<DetectedEllipse> c = {candidate(outer, Polarity::BrightInside, 0.9),
                                          candidate(inner, Polarity::DarkInside, 0.8)};
  // By overlap alone (ring mode's keepDistinct) the inner rim would go.
  std::vector<DetectedEllipse> byOverlap = c;
  dockring::keepDistinct({}, &byOverlap);
  CHECK(byOverlap.size() == 1);
  const std::vector<DetectedEllipse> k = kept(img, c);
  REQUIRE(k.size() == 2);
  CHECK(k[0].ellipse.a == 60);
  CHECK(k[1].ellipse.a == 52);
}

TEST_CASE("a second fit backed by the pixels of a kept ellipse is dropped") {
  // One disk; a worse fit that follows its left side and cuts inside it elsewhere (IoU 0.75).
  const Ellipse disk{120, 100, 40, 40, 0}, lopsided{111, 100, 31, 40, 0};
  REQUIRE(dockring::ellipseIoU(disk, lopsided) > 0.6);
  REQUIRE(dockring::ellipseIoU(disk, lopsided) < 0.8);
  const cv::Mat img = dockring::test::ellipseImage({240, 200}, disk, 40, 190);
  dockring::EdgeMap edges;
  dockring::detectEdges(img, {}, &edges);
  std::vector<cv::Point> backing;
  dockring::backingPixels(edges, lopsided, Polarity::DarkInside, {}, &backing);
  REQUIRE(backing.size() > 20);  // its left side is backed: by the disk's pixels
  const std::vector<DetectedEllipse> k = kept(
      img,
      {candidate(disk, Polarity::DarkInside, 0.9), candidate(lopsided, Polarity::DarkInside, 0.8)});
  REQUIRE(k.size() == 1);
  CHECK(k[0].ellipse.a == 40);
  // Alone, the same fit is kept: it is the explained pixels that drop it.
  CHECK(kept(img, {candidate(lopsided, Polarity::DarkInside, 0.8)}).size() == 1);
}

TEST_CASE("the two edges of a thin drawn outline are one ellipse") {
  // A dark line 3 px wide on a light ground: its outer edge is dark inside, its inner edge bright
  // inside, each backed by pixels of its own, 3 px apart.
  const Ellipse outerEdge{120, 100, 51.5, 41.5, 0.4}, innerEdge{120, 100, 48.5, 38.5, 0.4};
  cv::Mat img(200, 240, CV_8UC1, cv::Scalar(200));
  dockring::test::fillEllipse(img, outerEdge, 50);
  dockring::test::fillEllipse(img, innerEdge, 200);
  REQUIRE(dockring::ellipseIoU(outerEdge, innerEdge) >= 0.8);
  const std::vector<DetectedEllipse> k =
      kept(img, {candidate(outerEdge, Polarity::DarkInside, 0.9),
                 candidate(innerEdge, Polarity::BrightInside, 0.85)});
  REQUIRE(k.size() == 1);
  CHECK(k[0].polarity == Polarity::DarkInside);
}

TEST_CASE("candidates below all mode's support bar neither stay nor take another's place") {
  const Ellipse disk{120, 100, 40, 40, 0};
  const cv::Mat img = dockring::test::ellipseImage({240, 200}, disk, 40, 190);
  DetectedEllipse weak = candidate(disk, Polarity::DarkInside, 0.95);
  weak.support = 0.3;
  DetectedEllipse strong = candidate({120.5, 100, 40.5, 40, 0}, Polarity::DarkInside, 0.9);
  const std::vector<DetectedEllipse> k = kept(img, {weak, strong});
  REQUIRE(k.size() == 1);
  CHECK(k[0].ellipse.x == 120.5);
}

TEST_CASE("a large plate's rims 10 px apart are two ellipses though they overlap by IoU 0.9") {
  // Two bright rings on a dark plate: four edges, each rim's outer one dark-outside. The outer
  // rims of radius 150 and 140 overlap by IoU 0.87, a copy by overlap alone.
  const Ellipse rimA{200, 180, 150, 140, 0.3}, rimB{200, 180, 140, 130.5, 0.3};
  REQUIRE(dockring::ellipseIoU(rimA, rimB) >= 0.8);
  REQUIRE(dockring::perimeterOffset(rimA, rimB) > 12);
  cv::Mat img(360, 400, CV_8UC1, cv::Scalar(40));
  dockring::test::fillEllipse(img, rimA, 200);
  dockring::test::fillEllipse(img, {200, 180, 146, 136, 0.3}, 40);
  dockring::test::fillEllipse(img, rimB, 200);
  dockring::test::fillEllipse(img, {200, 180, 136, 126.5, 0.3}, 40);
  const std::vector<DetectedEllipse> k = kept(img, {candidate(rimA, Polarity::BrightInside, 0.9),
                                                    candidate(rimB, Polarity::BrightInside, 0.85)});
  REQUIRE(k.size() == 2);
  CHECK(k[1].ellipse.a == 140);
  // With the far rim's support under all.far_overlap_min_support it goes.
  DetectedEllipse weak = candidate(rimB, Polarity::BrightInside, 0.85);
  weak.support = 0.6;
  CHECK(kept(img, {candidate(rimA, Polarity::BrightInside, 0.9), weak}).size() == 1);
  // A second fit of rim A 1 px off is a copy whatever backs it.
  CHECK(kept(img, {candidate(rimA, Polarity::BrightInside, 0.9),
                   candidate({201, 180, 150, 140, 0.3}, Polarity::BrightInside, 0.85)})
            .size() == 1);
}

TEST_CASE("a bridge between two kept outlines, backed by their pixels alone, goes") {
  // Two dark disks and an ellipse laid across both, touching each one's far side: the bridge
  // overlaps neither by overlapIoU, and every pixel backing it backs one of the disks.
  const Ellipse left{100, 100, 30, 30, 0}, right{245, 100, 30, 30, 0};
  const Ellipse bridge{172.5, 100, 102.5, 26, 0}, apart{330, 60, 25, 20, 0.4};
  REQUIRE(dockring::ellipseIoU(bridge, left) < 0.6);
  REQUIRE(dockring::ellipseIoU(bridge, right) < 0.6);
  cv::Mat img(200, 380, CV_8UC1, cv::Scalar(180));
  for (const Ellipse& e : {left, right, apart}) dockring::test::fillEllipse(img, e, 40);
  dockring::EdgeMap edges;
  dockring::detectEdges(img, {}, &edges);
  dockring::ValidationOptions validation;
  validation.supportCosine = 0.99;
  std::vector<cv::Point> backing;
  dockring::backingPixels(edges, bridge, Polarity::DarkInside, validation, &backing);
  REQUIRE(backing.size() >= 4);  // it is backed, only not by pixels of its own
  const std::vector<DetectedEllipse> c = {
      candidate(left, Polarity::DarkInside, 0.9), candidate(right, Polarity::DarkInside, 0.85),
      candidate(bridge, Polarity::DarkInside, 0.8), candidate(apart, Polarity::DarkInside, 0.7)};
  auto keep = [&](const dockring::ExplainedSelectionOptions& o) {
    std::vector<DetectedEllipse> out = c;
    dockring::ExplainedScratch scratch;
    dockring::keepExplaining({}, o, edges, validation, &out, &scratch, nullptr);
    return out;
  };
  const auto byDefault = keep({});
  REQUIRE(byDefault.size() == 3);
  CHECK(byDefault[2].ellipse.x == apart.x);  // the third disk, apart, with pixels of its own
  dockring::ExplainedSelectionOptions off;
  off.apartMinUnexplainedShare = 0;
  const auto withoutTest = keep(off);
  REQUIRE(withoutTest.size() == 4);
  CHECK(withoutTest[2].ellipse.a == bridge.a);
  off.apartMinUnexplainedShare = 1.5;
  CHECK(off.Check() == "all.apart_min_unexplained_share must be in [0, 1]");
}
