#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "detector/detector.h"
#include "eval/dataset.h"
#include "eval/matching.h"
#include "tests/test_data.h"
#include "tests/test_scenes.h"

using dockring::DetectMode;
using dockring::Ellipse;

namespace {
// A ring as the paper sees it: dark hatch, bright face, mid-grey body around.
cv::Mat ringScene(const Ellipse& inner, cv::Size size) {
  cv::Mat img(size, CV_8UC1, cv::Scalar(70));
  Ellipse face = inner;
  face.a *= 1.3;
  face.b *= 1.3;
  dockring::test::fillEllipse(img, face, 190);
  dockring::test::fillEllipse(img, inner, 25);
  dockring::test::addNoise(img, 4, 9);
  return img;
}
}  // namespace

TEST_CASE("ring mode finds the inner boundary of drawn rings at many poses") {
  std::mt19937 rng(31);
  dockring::EllipseDetector detector;
  for (int i = 0; i < 30; ++i) {
    const Ellipse truth = dockring::test::randomEllipse(rng, {640, 480}, 15, 150, 0.5);
    const auto d = detector.detect(ringScene(truth, {640, 480}), DetectMode::Ring);
    INFO("ring " << i << ": " << truth.x << "," << truth.y << " a " << truth.a << " b " << truth.b);
    REQUIRE(d.ellipses.size() == 1);
    CHECK(dockring::ellipseIoU(d.ellipses[0].ellipse, truth) > 0.95);
    CHECK(std::hypot(d.ellipses[0].ellipse.x - truth.x, d.ellipses[0].ellipse.y - truth.y) < 1.0);
  }
}

TEST_CASE("ring mode takes rings up to about 72 degrees from face-on, all mode flatter ones") {
  const cv::Size size(640, 480);
  const Ellipse steep{320, 240, 120, 42, 0.2}, flat{320, 240, 120, 30, 0.2};  // b/a 0.35, 0.25
  dockring::EllipseDetector detector;
  const auto s = detector.detect(ringScene(steep, size), DetectMode::Ring);
  REQUIRE(s.ellipses.size() == 1);
  CHECK(dockring::ellipseIoU(s.ellipses[0].ellipse, steep) > 0.9);
  const cv::Mat flatRing = ringScene(flat, size);
  CHECK(detector.detect(flatRing, DetectMode::Ring).ellipses.empty());
  bool inAll = false;
  for (const auto& e : detector.detect(flatRing, DetectMode::All).ellipses) {
    inAll = inAll || dockring::ellipseIoU(e.ellipse, flat) > 0.9;
  }
  CHECK(inAll);
  dockring::DetectorOptions flatter;
  flatter.fit.minAxisRatioRing = 0.2;
  dockring::EllipseDetector lenient(flatter);
  const auto f = lenient.detect(flatRing, DetectMode::Ring);
  REQUIRE(f.ellipses.size() == 1);
  CHECK(dockring::ellipseIoU(f.ellipses[0].ellipse, flat) > 0.9);
}

TEST_CASE("ring mode returns nothing on flat gray, noise, rectangles and a bright disk") {
  dockring::EllipseDetector detector;
  const cv::Size size(480, 360);
  cv::Mat flat(size, CV_8UC1, cv::Scalar(128));
  cv::Mat noise = flat.clone();
  dockring::test::addNoise(noise, 50, 3);
  cv::Mat rects(size, CV_8UC1, cv::Scalar(40));
  std::mt19937 rng(4);
  for (int k = 0; k < 12; ++k) {
    const int x = rng() % 400, y = rng() % 300;
    cv::rectangle(rects, {x, y}, {x + 20 + int(rng() % 60), y + 20 + int(rng() % 60)},
                  cv::Scalar(100 + rng() % 150), cv::FILLED);
  }
  const Ellipse disk{240, 180, 80, 60, 0.3};
  cv::Mat bright = dockring::test::ellipseImage(size, disk, 220, 40);
  for (const cv::Mat* img : {&flat, &noise, &rects, &bright}) {
    CHECK(detector.detect(*img, DetectMode::Ring).ellipses.empty());
  }
  // The bright-inside disk is an ellipse all the same: --all reports it.
  const auto all = detector.detect(bright, DetectMode::All);
  REQUIRE(!all.ellipses.empty());
  CHECK(all.ellipses[0].polarity == dockring::Polarity::BrightInside);
  CHECK(dockring::ellipseIoU(all.ellipses[0].ellipse, disk) > 0.95);
}

TEST_CASE("all mode finds several ellipses of both polarities, best first") {
  cv::Mat img(360, 640, CV_8UC1, cv::Scalar(120));
  const Ellipse dark{150, 180, 90, 60, 0.2}, bright{450, 170, 70, 50, 1.2};
  dockring::test::fillEllipse(img, dark, 20);
  dockring::test::fillEllipse(img, bright, 230);
  dockring::EllipseDetector detector;
  const auto d = detector.detect(img, DetectMode::All);
  std::vector<Ellipse> found;
  for (const auto& e : d.ellipses) found.push_back(e.ellipse);
  CHECK(dockring::matchEllipses(found, {dark, bright}).truePositives == 2);
  for (size_t i = 1; i < d.ellipses.size(); ++i) {
    CHECK(d.ellipses[i - 1].quality >= d.ellipses[i].quality);
  }
}

TEST_CASE("all mode's answers are the same when fits beside a taken candidate are not validated") {
  // Ellipses of both polarities, two of them a coin's concentric rims, in mild noise: many
  // groups per outline, each fitting about the same ellipse.
  cv::Mat img(360, 640, CV_8UC1, cv::Scalar(120));
  dockring::test::fillEllipse(img, {150, 180, 90, 60, 0.2}, 20);
  dockring::test::fillEllipse(img, {450, 170, 80, 60, 1.2}, 230);
  dockring::test::fillEllipse(img, {450, 170, 66, 50, 1.2}, 150);
  dockring::test::fillEllipse(img, {560, 300, 30, 22, 0.7}, 30);
  dockring::test::fillEllipse(img, {300, 100, 40, 30, 0}, 40);  // two dark ones close by
  dockring::test::fillEllipse(img, {300, 200, 35, 28, 0.3}, 40);
  dockring::test::addNoise(img, 4, 9);
  dockring::DetectorOptions every;
  every.all.sameFitTolerance = 0;
  dockring::EllipseDetector skipping, validatingAll(every);
  const auto a = skipping.detect(img, DetectMode::All),
             b = validatingAll.detect(img, DetectMode::All);
  REQUIRE(b.ellipses.size() >= 6);
  REQUIRE(a.ellipses.size() == b.ellipses.size());
  // The same ellipses (the order of near-equal qualities may differ: another group's fit of an
  // outline may be the one validated).
  for (const auto& x : a.ellipses) {
    const bool inB = std::any_of(b.ellipses.begin(), b.ellipses.end(), [&](const auto& y) {
      return y.polarity == x.polarity && dockring::ellipseIoU(x.ellipse, y.ellipse) > 0.95;
    });
    CHECK(inB);
  }
}

TEST_CASE("all mode edges its frames with its own thresholds, ring mode with the edges'") {
  const Ellipse e{160, 120, 70, 50, 0.4};
  const cv::Mat img = dockring::test::ellipseImage({320, 240}, e, 40, 160);
  // Thresholds no edge of this image reaches: in `all`, only all mode goes blind...
  dockring::DetectorOptions blindAll;
  blindAll.all.cannyLow = 3000;
  blindAll.all.cannyHigh = 4000;
  dockring::EllipseDetector a(blindAll);
  CHECK(a.detect(img, DetectMode::All).ellipses.empty());
  CHECK(a.detect(img, DetectMode::Ring).ellipses.size() == 1);
  // ... and in `edges`, only ring mode (its second look too: it lowers them, never raises).
  dockring::DetectorOptions blindRing;
  blindRing.edges.cannyLow = 3000;
  blindRing.edges.cannyHigh = 4000;
  blindRing.secondLook.enabled = false;
  dockring::EllipseDetector r(blindRing);
  CHECK(r.detect(img, DetectMode::Ring).ellipses.empty());
  const auto all = r.detect(img, DetectMode::All);
  REQUIRE(all.ellipses.size() >= 1);
  CHECK(dockring::ellipseIoU(all.ellipses[0].ellipse, e) > 0.95);
}

TEST_CASE("all mode drops arcs shorter than all.min_arc_length, ring mode than arcs.min_length") {
  cv::Mat img = dockring::test::ellipseImage({320, 240}, {160, 120, 70, 50, 0.4}, 40, 160);
  dockring::test::fillEllipse(img, {40, 40, 9, 7, 0}, 40);  // quarter arcs of 10-15 pixels
  dockring::DetectorOptions o;
  o.all.minArcLength = 40;
  dockring::EllipseDetector detector(o);
  auto shortest = [&] {
    int n = 1 << 30;
    for (const auto& arc : detector.arcs().arcs) n = std::min(n, arc.size());
    return n;
  };
  detector.detect(img, DetectMode::All);
  CHECK(shortest() >= 40);
  detector.detect(img, DetectMode::Ring);
  CHECK(shortest() < 40);
  CHECK(shortest() >= o.arcs.minLength);
}

TEST_CASE("tiny, empty and odd images give no ellipse and no crash") {
  dockring::EllipseDetector detector;
  CHECK(detector.detect(cv::Mat(), DetectMode::All).ellipses.empty());
  CHECK(detector.detect(cv::Mat(1, 1, CV_8UC1, cv::Scalar(3)), DetectMode::All).ellipses.empty());
  CHECK(
      detector.detect(cv::Mat(1, 5000, CV_8UC1, cv::Scalar(3)), DetectMode::All).ellipses.empty());
  cv::Mat checker(200, 200, CV_8UC1);
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 200; ++x) checker.at<uchar>(y, x) = ((x + y) % 2) * 255;
  CHECK_NOTHROW(detector.detect(checker, DetectMode::All));
}

TEST_CASE("the detector reports every stage's time") {
  dockring::EllipseDetector detector;
  const auto d = detector.detect(ringScene({200, 150, 60, 50, 0.1}, {400, 300}), DetectMode::Ring);
  CHECK(d.ms.edges > 0);
  CHECK(d.ms.arcs > 0);
  CHECK(d.ms.total >= d.ms.edges + d.ms.arcs + d.ms.grouping);
}

TEST_CASE("invalid options are refused at construction") {
  dockring::DetectorOptions o;
  o.validation.inlierDistance = -1;
  CHECK_THROWS_AS(dockring::EllipseDetector(o), std::invalid_argument);
  dockring::DetectorOptions swapped;
  swapped.all.cannyLow = 120;  // above all.canny_high
  CHECK(swapped.Check() == "all.canny_low must be > 0 and <= all.canny_high");
}

TEST_CASE("docking_lab photos: ring mode returns the inner ring (IoU >= 0.8, centre within 2 px)") {
  const std::string dir = dockring::test::datasetsDir() + "/docking_lab";
  std::string error;
  const auto truth = dockring::readTruthJsonl(dir + "/truth.jsonl", &error);
  INFO(error);
  REQUIRE(truth.size() == 2);
  dockring::EllipseDetector detector;
  for (const auto& t : truth) {
    const cv::Mat img = cv::imread(dir + "/" + t.image);
    REQUIRE(!img.empty());
    const auto d = detector.detect(img, DetectMode::Ring);
    INFO(t.image);
    REQUIRE(d.ellipses.size() == 1);
    const Ellipse& e = d.ellipses[0].ellipse;
    CHECK(dockring::ellipseIoU(e, *t.ellipse) >= 0.8);
    CHECK(std::hypot(e.x - t.ellipse->x, e.y - t.ellipse->y) <= 2.0);
  }
}

namespace {

// All mode's F-measure on one public set, literature protocol (IoU >= 0.8, one-to-one).
double allModeF(dockring::DatasetKind kind, const std::string& folder) {
  std::string error;
  const auto set =
      dockring::loadDataset(kind, dockring::test::datasetsDir() + "/" + folder, &error);
  INFO(error);
  REQUIRE(set.size() > 90);
  dockring::EllipseDetector detector;
  dockring::MatchCounts total;
  for (const auto& image : set) {
    const cv::Mat img = cv::imread(image.imagePath);
    REQUIRE(!img.empty());
    std::vector<Ellipse> found;
    for (const auto& e : detector.detect(img, DetectMode::All).ellipses) found.push_back(e.ellipse);
    total += dockring::matchEllipses(found, image.truth);
  }
  WARN(folder << ": P " << total.precision() << " R " << total.recall() << " F "
              << total.fMeasure());
  return total.fMeasure();
}

}  // namespace

// Measured here 0.527 / 0.661 / 0.599; the bars sit a little below, above AAMED's on each set
// (0.494 / 0.611 / 0.527) and above this detector's before the crossing test and the large
// two-arc bar and the apart test (0.506 / 0.658 / 0.593). Prasad is the set all mode was tuned on,
// the others were not.
TEST_CASE("all mode on Prasad (IoU 0.8, one-to-one): F >= 0.515") {
  CHECK(allModeF(dockring::DatasetKind::Prasad, "prasad") >= 0.515);
}

TEST_CASE("all mode on Prasad+ and Tableware, not tuned on: F >= 0.655 and >= 0.59") {
  CHECK(allModeF(dockring::DatasetKind::PrasadPlus, "prasad_plus") >= 0.655);
  CHECK(allModeF(dockring::DatasetKind::Tableware, "tableware") >= 0.59);
}

namespace {
// A faint ring (steps of 25 and 30 grey, below the first look's thresholds) right of a panel of
// blocky texture (cells of 4 px, 60-140 grey) on flat grey.
cv::Mat faintRingBesideTexture(const Ellipse& inner) {
  cv::Mat img(480, 640, CV_8UC1, cv::Scalar(100));
  dockring::test::fillRing(img, inner, 125, 95);
  cv::Mat cells(48, 48, CV_8UC1);
  cv::RNG(5).fill(cells, cv::RNG::UNIFORM, 60, 141);
  cv::resize(cells, img(cv::Rect(64, 128, 192, 192)), {192, 192}, 0, 0, cv::INTER_NEAREST);
  dockring::test::addNoise(img, 2, 3);
  return img;
}
}  // namespace

TEST_CASE("the second look finds a faint ring beside texture, whose edges give it no arcs",
          "[texture]") {
  const Ellipse inner{440, 240, 80, 65, 0.3};
  const cv::Mat img = faintRingBesideTexture(inner);
  dockring::DetectorOptions o;
  o.coarse.enabled = false;  // the full-resolution looks alone
  dockring::DetectorOptions keepTexture = o;
  keepTexture.secondLook.maxTextureDensity = 1;

  dockring::EllipseDetector detector(o), keeping(keepTexture);
  const auto d = detector.detect(img, DetectMode::Ring);
  const size_t arcs = detector.arcs().arcs.size();
  const auto k = keeping.detect(img, DetectMode::Ring);
  const size_t arcsWithTexture = keeping.arcs().arcs.size();
  for (const auto* found : {&d, &k}) {
    REQUIRE(found->ellipses.size() == 1);
    CHECK(found->ellipses[0].secondLook);
    CHECK(std::hypot(found->ellipses[0].ellipse.x - inner.x,
                     found->ellipses[0].ellipse.y - inner.y) < 2);
    CHECK(found->ellipses[0].ellipse.a == Approx(inner.a).epsilon(0.05));
  }
  // The texture's arcs are most of the second look's when its blocks are kept.
  INFO(arcs << " " << arcsWithTexture);
  CHECK(arcsWithTexture > 3 * arcs);
}

TEST_CASE("the second look's texture options are checked") {
  dockring::DetectorOptions o;
  o.secondLook.textureBlock = 2;
  CHECK(o.Check() == "second_look.texture_block must be >= 4");
  o.secondLook.textureBlock = 32;
  o.secondLook.maxTextureDensity = 0;
  CHECK(o.Check() == "second_look.max_texture_density must be in (0, 1]");
}
