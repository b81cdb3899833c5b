// The paper's failure cases, drawn by synth's hard yardstick renderer with exact truth: the ring
// is found where a part of it is hidden, faint or tiny, and the hard negatives are never the ring.
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include "detector/detector.h"
#include "detector/tracking.h"
#include "synth/hard_scene.h"
#include "synth/synth_sequence.h"

namespace {

using dockring::HardCondition;
using dockring::HardNegative;
using dockring::HardOccluder;
using dockring::HardSceneSpec;

HardSceneSpec ringSpec(HardCondition condition) {
  HardSceneSpec s;
  s.size = {640, 480};
  s.condition = condition;
  s.ring = {300, 250, 80, 62, 0.4};
  s.face = 200;
  s.hatch = 60;
  s.body = 95;
  s.degradation.noiseSigma = 2;
  s.seed = 5;
  return s;
}

// Grows the occluder's size until at most `visible` of the ring is in view.
void growUntilVisible(HardSceneSpec* s, double visible, double HardOccluder::*size) {
  for (double v = 1.0; v <= 400; v += 0.5) {
    s->occluders.back().*size = v;
    if (dockring::visibleShare(s->ring, s->occluders, s->size) <= visible) return;
  }
}

double ringIoU(const HardSceneSpec& spec, double* visible = nullptr,
               const dockring::DetectorOptions& options = {}) {
  const dockring::HardScene scene = dockring::renderHardScene(spec);
  if (visible) *visible = scene.visibleShare;
  dockring::EllipseDetector detector(options);
  const auto d = detector.detect(scene.image, dockring::DetectMode::Ring);
  if (d.ellipses.empty()) return 0.0;
  return dockring::ellipseIoU(d.ellipses[0].ellipse, *scene.truth);
}

bool anyRing(const HardSceneSpec& spec, const dockring::DetectorOptions& options = {}) {
  const dockring::HardScene scene = dockring::renderHardScene(spec);
  dockring::EllipseDetector detector(options);
  return !detector.detect(scene.image, dockring::DetectMode::Ring).ellipses.empty();
}

// A grey arm from the top-left corner across the ring, of half width `radius`.
HardOccluder diagonalBar(double radius) {
  HardOccluder bar;
  bar.shape = HardOccluder::Shape::Bar;
  bar.from = {0, 0};
  bar.to = {640, 560};
  bar.radius = radius;
  bar.grey = 130;
  return bar;
}

// The visible-part test of dark-inside ellipse `e` on the edges of the spec's rendered still.
dockring::VisibleSupport visibleSupportOn(const HardSceneSpec& spec, const dockring::Ellipse& e) {
  dockring::EdgeMap edges;
  dockring::detectEdges(dockring::renderHardScene(spec).image, {}, &edges);
  std::vector<uint8_t> scratch;
  return dockring::visibleSupport(edges, e, dockring::Polarity::DarkInside, {}, {}, &scratch);
}

HardSceneSpec negativeSpec(HardNegative kind, double param) {
  HardSceneSpec s = ringSpec(HardCondition::Clean);
  s.negative = kind;
  s.distractor = {320, 240, 70, 58, 0.3};
  s.distractorParam = param;
  return s;
}

}  // namespace

TEST_CASE("a bar across a fifth of the ring: found, with the share seen reported", "[hard]") {
  HardSceneSpec s = ringSpec(HardCondition::Bar);
  s.occluders.push_back(diagonalBar(0));
  growUntilVisible(&s, 0.8, &HardOccluder::radius);
  double visible = 0;
  CHECK(ringIoU(s, &visible) >= 0.8);
  CHECK(visible == Approx(0.8).margin(0.02));
}

// An arm of the hatch's own grey across a quarter of the ring: where it crosses the hatch's
// edge there is an edge outside only.
HardSceneSpec darkArmSpec() {
  HardSceneSpec s = ringSpec(HardCondition::Bar);
  s.occluders.push_back(diagonalBar(0));
  s.occluders.back().grey = s.hatch;
  growUntilVisible(&s, 0.75, &HardOccluder::radius);
  return s;
}

TEST_CASE("an arm as dark as the hatch across a quarter of the ring: found", "[hard]") {
  const HardSceneSpec s = darkArmSpec();
  CHECK(ringIoU(s) >= 0.8);
  dockring::DetectorOptions twoSidedOnly;
  twoSidedOnly.visible.oneSidedCrossing = false;
  CHECK(ringIoU(s, nullptr, twoSidedOnly) < 0.8);
}

TEST_CASE("a dark disk with an arm as dark as it joined: not the ring", "[hard]") {
  // The same picture with no ring face (the disk on the body itself). The outside crossings
  // explain the disk's gaps as well as the ring's; nothing concentric vouches for the disk.
  HardSceneSpec s = darkArmSpec();
  s.body = 150;
  s.face = s.body;
  CHECK_FALSE(anyRing(s));
  const auto v = visibleSupportOn(s, s.ring);
  CHECK(v.explainedGaps == 2);
  CHECK(v.support > 0.9);
}

TEST_CASE("an arm's round end between black space and the Earth: not the ring", "[hard]") {
  // Frame 81 of the bench's 480x360 approach (seed 1), one without the ring: the end
  // effector's grey disk is dark against the Earth below and bright against space above,
  // where the Earth's limb crossing it explains the gap from outside. The disk's outline goes
  // on there with the other polarity, which no dark arm over a hatch's edge shows.
  dockring::ApproachOptions approach;
  approach.width = 480;
  approach.height = 360;
  approach.negatives = 50;
  const dockring::SynthFrame f = dockring::SynthSequence(approach).frame(81);
  REQUIRE_FALSE(f.truth);
  dockring::EllipseDetector detector;
  CHECK(detector.detect(f.image, dockring::DetectMode::Ring).ellipses.empty());
  dockring::DetectorOptions anyPolarity;
  anyPolarity.visible.oneSidedMaxOtherPolarity = 1;
  dockring::EllipseDetector lenient(anyPolarity);
  CHECK_FALSE(lenient.detect(f.image, dockring::DetectMode::Ring).ellipses.empty());
}

TEST_CASE("a blob over 40 % of the ring: found", "[hard]") {
  HardSceneSpec s = ringSpec(HardCondition::Blob);
  HardOccluder blob;
  blob.shape = HardOccluder::Shape::Disk;
  const Eigen::Vector2d on = dockring::ellipsePoint(s.ring, 1.0);
  blob.centre = {on.x(), on.y()};
  blob.grey = 150;
  s.occluders.push_back(blob);
  growUntilVisible(&s, 0.6, &HardOccluder::radius);
  CHECK(ringIoU(s) >= 0.8);
}

// A dark disk larger than the ring over its lower edge, as the yardstick's blob (seed 3, still
// 134): whole and well supported, it outranked the partly hidden ring.
HardSceneSpec diskOverRingSpec() {
  HardSceneSpec s = ringSpec(HardCondition::Blob);
  s.size = {480, 360};
  s.ring = {214, 180, 135, 92, 0.63};
  s.face = 157;
  s.hatch = 142;
  s.body = 108;
  s.degradation.noiseSigma = 1.4;
  HardOccluder disk;
  disk.shape = HardOccluder::Shape::Disk;
  disk.centre = {273, 274};
  disk.radius = 62;
  disk.grey = 36;
  s.occluders.push_back(disk);
  return s;
}

TEST_CASE("a dark disk over the ring's edge is passed over for the ring", "[hard]") {
  const HardSceneSpec s = diskOverRingSpec();
  CHECK(ringIoU(s) >= 0.8);
  dockring::DetectorOptions off;
  off.loneDisk.enabled = false;
  // The ring's marker, beside the disk, would also bring the ring back through the hatch look
  // around it: off too, so that the disk is answered without the lone-disk test.
  off.hatchLook.besideAnswer = false;
  CHECK(ringIoU(s, nullptr, off) < 0.5);
  off.loneDisk.enabled = true;
  CHECK(ringIoU(s, nullptr, off) >= 0.8);
}

TEST_CASE("a dark disk hiding most of the ring is not answered as the ring", "[hard]") {
  HardSceneSpec s = ringSpec(HardCondition::Blob);
  s.ring.b = 50;
  const Eigen::Vector2d on = dockring::ellipsePoint(s.ring, 0.5);
  HardOccluder disk;
  disk.shape = HardOccluder::Shape::Disk;
  disk.centre = {on.x(), on.y()};
  disk.radius = 110;
  disk.grey = 30;
  s.occluders.push_back(disk);
  const dockring::Ellipse diskEllipse{on.x(), on.y(), 110, 110, 0};
  const auto answer = [&](const dockring::DetectorOptions& options) {
    dockring::EllipseDetector detector(options);
    return detector.detect(dockring::renderHardScene(s).image, dockring::DetectMode::Ring);
  };
  CHECK(answer({}).ellipses.empty());
  dockring::DetectorOptions off;
  off.loneDisk.enabled = false;
  const auto d = answer(off);
  REQUIRE(d.ellipses.size() == 1);
  CHECK(dockring::ellipseIoU(d.ellipses[0].ellipse, diskEllipse) >= 0.8);
}

TEST_CASE("a face and hatch 12 grey levels apart: found", "[hard]") {
  HardSceneSpec s = ringSpec(HardCondition::LowContrast);
  s.face = 140;
  s.hatch = 128;
  CHECK(ringIoU(s) >= 0.8);
}

TEST_CASE("a ring of 7 px inner radius: found", "[hard]") {
  HardSceneSpec s = ringSpec(HardCondition::Small);
  s.ring = {200, 150, 7, 6.5, 0.2};
  // The face 60 grey levels above the body: its outer edge, 2 px out, is the partner the
  // faint-edge look asks for, yet weak enough not to swallow the hatch's edge in the 3x3
  // derivatives.
  s.body = 140;
  CHECK(ringIoU(s) >= 0.8);
}

TEST_CASE("a ring whose arcs fit loosely is refitted to its perimeter's edges: found", "[hard]") {
  // Still 1 of the tuning seed: an arm hides 35 % of a 22 px ring; the arcs left beside it fit
  // an ellipse that misses the far side until refitted.
  const HardSceneSpec s = dockring::hardSceneSpec(1, 1, 330);
  REQUIRE(s.condition == HardCondition::Bar);
  CHECK(ringIoU(s) >= 0.8);
  dockring::DetectorOptions noRefit;
  noRefit.refit.enabled = false;
  CHECK(ringIoU(s, nullptr, noRefit) < 0.8);
}

TEST_CASE("a ring 8 px across: its quarter arcs are not cut at the pixel grid's steps", "[hard]") {
  // Still 41 of the seed-3 yardstick (tuning): a clean 8.4 x 6.2 px ring whose quarter arcs,
  // drawn by the pixel grid as runs of 3-5 straight pixels, the corner cut used to break into
  // pieces shorter than the shortest arc.
  const HardSceneSpec s = dockring::hardSceneSpec(3, 41, 330);
  REQUIRE(s.condition == HardCondition::Small);
  CHECK(ringIoU(s) >= 0.8);
  dockring::DetectorOptions cutEveryCorner;
  cutEveryCorner.arcs.cornerMinStraight = 0;
  CHECK(ringIoU(s, nullptr, cutEveryCorner) < 0.8);
}

TEST_CASE("an arm ending at a C stroke's gap does not explain the gap", "[hard]") {
  // The arm comes down across the stroke at one end of its gap and its round tip ends at the
  // other, beside the stroke's end. Inside the ellipse there is the stroke's end, outside the
  // tip's outline: two edges that do not run alike.
  HardSceneSpec s = negativeSpec(HardNegative::PartialCircle, 1.7);  // gap from 0.4 pi to pi
  const Eigen::Vector2d crossed = dockring::ellipsePoint(s.distractor, 0.4 * M_PI);
  const Eigen::Vector2d tip = dockring::ellipsePoint(s.distractor, M_PI);
  const Eigen::Vector2d along = (crossed - tip).normalized();
  HardOccluder arm;
  arm.shape = HardOccluder::Shape::Bar;
  arm.to = {tip.x(), tip.y()};
  arm.from = {crossed.x() + 400 * along.x(), crossed.y() + 400 * along.y()};
  arm.radius = 8;
  arm.grey = 130;
  s.occluders.push_back(arm);
  CHECK_FALSE(anyRing(s));
  dockring::DetectorOptions anyTwoEdges;
  anyTwoEdges.visible.crossingParallel = 0;
  CHECK(anyRing(s, anyTwoEdges));
}

TEST_CASE("crescents, partial circles, bolt circles and bright disks are not the ring", "[hard]") {
  CHECK_FALSE(anyRing(negativeSpec(HardNegative::Crescent, 0.35)));
  CHECK_FALSE(anyRing(negativeSpec(HardNegative::PartialCircle, 0.3)));  // a wedge cut out
  CHECK_FALSE(anyRing(negativeSpec(HardNegative::PartialCircle, 1.7)));  // a C stroke
  CHECK_FALSE(anyRing(negativeSpec(HardNegative::BoltCircle, 12)));
  CHECK_FALSE(anyRing(negativeSpec(HardNegative::BrightDisk, 0)));
}

TEST_CASE("the visible part: an occluder's gaps are explained, a partial circle's are not",
          "[hard]") {
  HardSceneSpec s = ringSpec(HardCondition::Bar);
  s.occluders.push_back(diagonalBar(18));
  s.degradation.noiseSigma = 0;
  const auto v = visibleSupportOn(s, s.ring);
  CHECK(v.explainedGaps == 2);
  CHECK(v.support > 0.95);
  CHECK(v.visibleShare == Approx(dockring::visibleShare(s.ring, s.occluders, s.size)).margin(0.04));

  // The same ellipse over a disk with a third cut out: the cut's gap stays unexplained.
  HardSceneSpec cut = negativeSpec(HardNegative::PartialCircle, 0.33);
  cut.degradation.noiseSigma = 0;
  const auto c = visibleSupportOn(cut, cut.distractor);
  CHECK(c.explainedGaps == 0);
  CHECK(c.support < 0.75);
}

TEST_CASE("a tracked video keeps the ring while an arm crosses it, and says how much it saw",
          "[hard]") {
  dockring::RingTracker tracker;
  double leastSeen = 1.0;
  int found = 0, frames = 0;
  for (int i = 0; i < 14; ++i) {
    HardSceneSpec s = ringSpec(HardCondition::Bar);
    s.seed = 100 + i;
    if (i >= 3) {  // the arm sweeps from left to right across the ring, frame by frame
      HardOccluder arm;
      arm.shape = HardOccluder::Shape::Bar;
      const double x = 180 + 24 * (i - 3);
      arm.from = {x - 60, 0};
      arm.to = {x + 60, 480};
      arm.radius = 16;
      arm.grey = 130;
      s.occluders.push_back(arm);
    }
    const dockring::HardScene scene = dockring::renderHardScene(s);
    const auto d = tracker.track(scene.image);
    ++frames;
    if (d.ellipses.empty()) continue;
    if (dockring::ellipseIoU(d.ellipses[0].ellipse, *scene.truth) >= 0.8) ++found;
    if (i >= 3) leastSeen = std::min(leastSeen, d.ellipses[0].visibleShare);
  }
  CHECK(found == frames);
  CHECK(leastSeen < 0.95);
}

namespace {

// The first answers of a default detector and of one with `other` options on stills of the
// seed-1 yardstick (330 ring frames, then the ring-free ones) where several groups of one
// outline fit nearly the same ellipse: ring frames of several conditions and ring-free ones.
// Pairs where both answer; REQUIREs that both answer or neither.
std::vector<std::pair<dockring::Ellipse, dockring::Ellipse>> refitStillAnswers(
    const dockring::DetectorOptions& other) {
  dockring::EllipseDetector byDefault, changed(other);
  std::vector<std::pair<dockring::Ellipse, dockring::Ellipse>> answers;
  for (int index : {18, 23, 27, 35, 46, 51, 94, 260, 330, 336, 341, 346}) {
    const dockring::HardScene scene =
        dockring::renderHardScene(dockring::hardSceneSpec(1, index, 330));
    const auto a = byDefault.detect(scene.image, dockring::DetectMode::Ring);
    const auto b = changed.detect(scene.image, dockring::DetectMode::Ring);
    REQUIRE(a.ellipses.size() == b.ellipses.size());
    if (!a.ellipses.empty()) answers.emplace_back(a.ellipses[0].ellipse, b.ellipses[0].ellipse);
  }
  return answers;
}

}  // namespace

TEST_CASE("a refit not tried again beside one that failed changes no answer", "[hard]") {
  // The refits the twins of a failed one would repeat are skipped. On 94 and 260 a tolerance
  // of 40 px skips refits of other ellipses and changes the answer.
  dockring::DetectorOptions exactRepeatsOnly;
  exactRepeatsOnly.refit.repeatTolerance = 0;
  const auto answers = refitStillAnswers(exactRepeatsOnly);
  for (const auto& [skipping, trying] : answers) {
    CHECK(skipping.x == trying.x);
    CHECK(skipping.a == trying.a);
  }
  CHECK(answers.size() >= 4);
}

TEST_CASE("a refit not tried beside a candidate the look took keeps each answer", "[hard]") {
  // Once one group of an outline passed, the refits of the others would find it again.
  // Skipping them moves an answer by about a pixel at most (the stills above), and on
  // seed 3's still 310 (a blob over half the ring) it keeps a refit of the blob's outline from
  // outranking the ring.
  dockring::DetectorOptions refitAll;
  refitAll.refit.takenTolerance = 0;
  for (const auto& [skipping, trying] : refitStillAnswers(refitAll)) {
    CHECK(dockring::ellipseIoU(skipping, trying) > 0.98);
  }
  dockring::EllipseDetector skipping;
  const dockring::HardScene blob = dockring::renderHardScene(dockring::hardSceneSpec(3, 310, 330));
  REQUIRE(blob.truth.has_value());
  const auto found = skipping.detect(blob.image, dockring::DetectMode::Ring);
  REQUIRE(!found.ellipses.empty());
  CHECK(dockring::ellipseIoU(found.ellipses[0].ellipse, *blob.truth) >= 0.8);
}
