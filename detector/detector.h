// The docking-ring detector end to end: edges -> arcs -> grouping -> fit -> validation ->
// selection. Pure computation: no I/O, no threads; one instance per thread, its buffers reused
// from frame to frame.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "detector/arcs.h"
#include "detector/blur_correction.h"
#include "detector/concentric.h"
#include "detector/edges.h"
#include "detector/ellipse_fit.h"
#include "detector/explained_selection.h"
#include "detector/faint_side.h"
#include "detector/grouping.h"
#include "detector/hatch_look.h"
#include "detector/lone_disk.h"
#include "detector/profile_search.h"
#include "detector/refinement.h"
#include "detector/selection.h"
#include "detector/thin_band.h"
#include "detector/validation.h"
#include "detector/visible_support.h"

namespace dockring {

// Frames above this many pixels are refused (detect() throws std::length_error naming the size):
// the detector's buffers take about 12 bytes a pixel, so a 20000x20000 frame would need 5 GB.
constexpr long long kMaxDetectPixels = 100LL * 1000 * 1000;

// Empty when a frame of `size` is within kMaxDetectPixels, else "WxH, the limit is N pixels":
// the one wording for every place that refuses such a frame.
std::string oversizeReason(cv::Size size);

// True when most of the ring face's outer edge (1.3x the ellipse `e`) lies in a frame of
// `size`, so that a concentric partner could have been seen.
bool faceInFrame(const Ellipse& e, cv::Size size);

enum class DetectMode {
  Ring,  // the docking ring: at most one dark-inside ellipse
  All,   // every ellipse of either polarity, best first
};

// Ring mode's second look at a frame where the first found no ring: edges at thresholds low
// enough for a face and hatch 10 grey levels apart, and shorter arcs for rings a few pixels
// across. Only frames without a ring pay for it.
struct SecondLookOptions {
  bool enabled = true;
  // Canny thresholds of the second look (a step of 1 grey level gives magnitude 4)...
  double cannyLow = 14.0;
  double cannyHigh = 32.0;
  // ... raised to this many times the frame's median gradient magnitude when that is higher,
  // so sensor noise and texture stay below them.
  double noiseFactor = 4.0;
  // T_p of the second look.
  int minArcLength = 7;
  // The second look's grouping bounds (pairs, triplets, pair fits), as a share of the first's.
  double groupingShare = 0.25;
  // Also taken when the first look's ring is smaller than this share of the frame's short
  // side and either darkness lies around it (it may be a marker inside a hatch too faint for
  // the first look) or the first look rejected an ellipse over replaceScale times larger whose
  // arcs fit and whose perimeter support reached nearMissSupport (it may be a port beside a
  // ring whose shaded side was too faint).
  double smallRingShare = 0.12;
  double nearMissSupport = 0.35;
  // The second look's ring then replaces the first's when it encloses it, or when it has a
  // concentric partner and a semi-major axis over this many times the first's.
  double replaceScale = 2.0;
  // The second look's ring needs a concentric partner where its face would lie in the frame:
  // at thresholds this low, a lone dark disk (an arm's round end, a dark part) is too easily
  // found.
  bool requirePartner = true;
  // The second look's edges are cleared in each square block of this many pixels where they
  // cover more than maxTextureDensity of it: at its low thresholds a textured panel's edges
  // are most of a ring-free frame's arcs, and a ring's outline, even a small one's, covers
  // little of a block this size. maxTextureDensity 1 keeps every edge. Chosen on the hard
  // yardstick's seed 1 and a synth approach at 1280x720 (docs/large-frames.md).
  int textureBlock = 64;
  double maxTextureDensity = 0.15;

  std::string Check() const;
};

// All-ellipses mode's own settings, in place of the ring mode's. Tuned on the Prasad set alone
// (F 0.449 -> 0.490 there) and checked, untouched, on Prasad+ and Tableware: lower thresholds
// find the fainter outlines of everyday objects, and a tight support direction keeps texture from
// backing the extra ellipses they bring. Ring mode keeps EdgeOptions and ValidationOptions,
// tuned on its own yardstick.
struct AllModeOptions {
  // Canny thresholds of all mode, in place of edges.canny_low / canny_high.
  double cannyLow = 40.0;
  double cannyHigh = 100.0;
  // The support test's direction tolerance, in place of validation.support_cosine (0.99 is
  // about 8 degrees).
  double supportCosine = 0.99;
  // In place of grouping.max_triplets: the lower thresholds bring more arcs, and on Prasad the
  // triplets past the 300th added nothing (F the same at 300 as at 600, a point lower at 100).
  int maxTriplets = 300;
  // In place of arcs.min_length (T_p): fewer, longer arcs to group (F 0.487 -> 0.490 on
  // Prasad at 14, 0.488 at 16, and less grouping work).
  int minArcLength = 14;
  // In place of arcs.corner_min_straight: 0 cuts at every corner, as before ring mode's change
  // (F 0.612 -> 0.608 on Prasad+, 0.527 -> 0.522 on Tableware with ring mode's 6).
  int cornerMinStraight = 0;
  // In place of grouping.pair_bound_per_quarter: photos of textured scenes (Tableware) spent the
  // whole pair bound on quarter I.
  bool pairBoundPerQuarter = true;
  // In place of grouping.triplet_bound_per_quarter, for the same photos' triplets (Prasad
  // cannot tell: F 0.5290 on, 0.5293 off, one wrong answer more; docs/all-ellipses.md).
  bool tripletBoundPerQuarter = true;
  // Each arc of a group needs this share of its own points within validation.inlier_distance
  // of the fit (0: off): a bridge across two objects fits the long arcs and not the short one
  // (tuned on Prasad: F 0.5017 at 0.6, 0.5014 at 0.4 to 0.55 and off, 0.5011 at 0.65).
  double minArcInlierShare = 0.6;
  // A group whose fit lies within this perimeter offset (pixels, perimeterOffset) of a candidate
  // of its polarity already taken is not validated: a copy the selection would drop (5 % of the
  // time on Prasad+, F on Prasad the same from 0 to 2, 0.002 lower at 4).
  double sameFitTolerance = 2.0;
  // Two-arc candidates of at least this semi-major axis (pixels) need only largeTwoArcSupport,
  // in place of validation.min_support_two_arcs: an object's rim seen in two quarters is backed
  // along little more than half its perimeter, and the crossing test below keeps the bridges
  // out (tuned on Prasad, before the apart test: F 0.5261 at 20 px and 0.5; 0.5222 / 0.5251 at
  // 12 / 30 px; 0.5199 / 0.5206 at 0.45 / 0.55; 0.5136 without the lower bar).
  double largeTwoArcAxis = 20.0;
  double largeTwoArcSupport = 0.5;
  // A candidate is rejected when more than this share of its perimeter runs through edges that
  // do not back it (PerimeterSupport::crossedShare): a fit bridging two objects crosses their
  // outlines and texture, an object's own rim lies on its edge or on plain ground (tuned on
  // Prasad: right detections' median 0.05, wrong ones' 0.16). Two-arc candidates, backed along
  // less of the perimeter, have the lower bound.
  double maxCrossedShare = 0.35;
  double maxCrossedShareTwoArcs = 0.2;
  // In place of validation.min_inside_share: plates and wheels cut by the frame's edge (Prasad:
  // F 0.5261 at 0.4, 0.5243 at 0.5, 0.5244 at 0.3).
  double minInsideShare = 0.4;
  // Overlapping candidates told apart by the edge pixels they explain (explained_selection.h).
  ExplainedSelectionOptions explained;

  std::string Check() const;
};

// Ring mode on large frames (5-12 MP cameras): the frame averaged down by the smallest power of
// two that brings it to at most maxPixels, the ring found there by the whole method, then
// refitted at full resolution along its normals (the tracker's search, about the scaled-up
// ellipse). Costs a fraction of a full-resolution pass; a ring whose semi-major axis is under
// the factor times selection.minRingSemiAxis cannot be seen at the reduced scale.
struct CoarseOptions {
  bool enabled = true;
  // Frames of more pixels than this are reduced (2448x2048, 5 MP, by 2 to 1.25 MP; 4096x3000,
  // 12 MP, by 2 to 3.1 MP: a factor of 4 there lost the smallest rings of the approach).
  int maxPixels = 3200000;
  // When the reduced frame shows no ring, search the full frame at full resolution too: small
  // rings are found, at the full cost on every frame without a ring.
  bool fullResolutionFallback = false;
  // On a frame (or reduced frame) of more than this many pixels, a quick look goes first at
  // twice the reduction (half scale for 480x360 to 1280x720, a quarter for 5 and 12 MP): the
  // first look alone, its ring standing unless it is one the second look would look past (none,
  // or small with darkness around it or a far larger near miss; SecondLookOptions), refitted at
  // full resolution along its normals. Else the frame is searched as without it. A ring found
  // there costs a fraction of the search; a frame without one, the quick look more. 0: none.
  int quickLookPixels = 150000;
  // ...and only when its refit at full resolution is backed along this share of its normals:
  // an ellipse the reduced scale made of a ring and a round occluder over it is not.
  double quickLookMinSupport = 0.9;
  // The quick look's ring stands only with the ring's signature (ringSigned) where its face is
  // in the frame, or at the tracked ring's size: a round occluder over a partly hidden ring is a
  // whole ellipse. False (since 2026-12-25): any ring in full view stands, the lone-disk test
  // having passed over such occluders; a hatch whose face is as grey as the body around it,
  // clean at half scale, then stands where at full resolution a blur hides it.
  bool quickLookNeedsSignature = false;
  // A tracker's quick look (detectQuick with a size range) runs at the coarsest further halving
  // that keeps the smallest ring of the range this many pixels in semi-major axis, each block
  // read by its central pixels (sampleToGray): at 5 MP a track of semi-major axis 300 px or
  // more is looked for at a reduction of 8, not 4. At least 8: the quick look's arcs need a
  // ring that large.
  double trackedQuickMinSemiAxis = 24.0;
  // The refit at full resolution; a ring whose refit fails (partly hidden) keeps the reduced
  // scale's ellipse, scaled up.
  ProfileSearchOptions profile;

  std::string Check() const;
};

// Ring mode's last look at a frame with no ring: the whole method on the frame halved, where a
// blurred edge is twice as steep and the noise half as strong. A ring blurred by motion or
// focus to a few grey levels a pixel is below every threshold at full resolution and above them
// there. Taken only for a ring in full view with its concentric partner (where its face lies in
// the frame), at least minSemiAxis, and not backed by the full-resolution edges (support under
// selection.minSupportRing): a partly hidden ring's fit at half scale is loose, small rings are
// what half scale loses, and what the full resolution backs it has already judged.
struct BlurredLookOptions {
  // Off by default: a frame without a ring pays a whole search of the halved frame, which at
  // the second look's thresholds puts ring mode over 1.5x cv::Canny (docs/hard-cases.md).
  bool enabled = false;
  // Least semi-major axis, full-resolution pixels, of a ring taken from the halved frame
  // (tuned on the hard yardstick's seeds 1 and 3; docs/hard-cases.md).
  double minSemiAxis = 20.0;
  // Frames (and a tracker's windows) whose short side is under this many pixels are not halved.
  // Not tuned: every yardstick still and bench frame is larger.
  int minShortSide = 240;

  std::string Check() const;
};

struct DetectorOptions {
  EdgeOptions edges;
  ArcOptions arcs;
  GroupingOptions grouping;
  FitOptions fit;
  ValidationOptions validation;
  SelectionOptions selection;
  RefinementOptions refinement;
  RefitOptions refit;
  VisibleSupportOptions visible;
  SecondLookOptions secondLook;
  ThinBandOptions thinBand;
  BlurCorrectionOptions blurCorrection;
  ConcentricOptions concentric;
  AllModeOptions all;
  CoarseOptions coarse;
  FaintSideOptions faintSide;
  HatchLookOptions hatchLook;
  LoneDiskOptions loneDisk;
  BlurredLookOptions blurredLook;

  // The first problem of any stage's options, or an empty string.
  std::string Check() const;
};

// Wall time of each stage, milliseconds (the rows of the paper's Table 1).
struct StageTimes {
  double edges = 0, arcs = 0, grouping = 0, fit = 0, validate = 0, refine = 0, total = 0;
};

// Adds each of `spent`'s times to `ms`'s: one frame's searches, one after another.
void addStageTimes(const StageTimes& spent, StageTimes* ms);

struct Detection {
  std::vector<DetectedEllipse> ellipses;  // best first; at most one in ring mode
  StageTimes ms;
};

class EllipseDetector {
 public:
  explicit EllipseDetector(const DetectorOptions& options = {});

  // Detects in a gray, BGR or BGRA image of any depth (see detectEdges); images smaller than
  // 8x8 give no ellipse; other channel counts throw cv::Exception, frames above
  // kMaxDetectPixels std::length_error.
  Detection detect(const cv::Mat& image, DetectMode mode);
  // The same into `out`, whose ellipse list keeps its capacity: after a few frames of a given
  // size a call allocates nothing (tests/detector/allocation_test.cpp counts).
  void detect(const cv::Mat& image, DetectMode mode, Detection* out);

  // Ring mode's quick look alone (CoarseOptions::quickLookPixels): the frame's ring where the
  // quick look finds one that stands, refitted at full resolution, else none; frames too small
  // for a quick look give none. Without `trackedA`, a subset of what detect() answers, at a
  // fraction of its cost on a frame without a ring: a tracker's look over the whole frame. True
  // when it found the ring. With `trackedA` (a tracker's semi-major axis range, full resolution,
  // min <= max), a ring in full view without a concentric partner also stands when its size lies in
  // that range: where the track's ring is, a round occluder of its very size is unlikely, and a
  // ring whose face is faint on one side has no partner.
  bool detectQuick(const cv::Mat& image, Detection* out,
                   std::optional<std::pair<double, double>> trackedA = std::nullopt);

  // The intermediate results of the last detect(), for drawing and tests.
  const EdgeMap& edges() const { return edges_; }
  const ArcSet& arcs() const { return arcs_; }
  // Every validated candidate of the last detect(), distinct and best first.
  const std::vector<DetectedEllipse>& candidates() const { return candidates_; }
  const DetectorOptions& options() const { return options_; }
  // The factor the frame was reduced by where the last detect() found its answer (or looked
  // last): 1 on the direct path, CoarseOptions' factor, or twice it after a quick look.
  int lastReduction() const { return lastReduction_; }
  // True when the last detect()'s first look found no ring, or one the second look is there to
  // look past (small, with darkness around it or a far larger near miss), whether or not the
  // second look then ran.
  bool firstLookInDoubt() const { return firstLookInDoubt_; }

 private:
  // Where a look's edge map comes from.
  enum class EdgePass {
    Detect,       // the frame's blur, derivatives and Canny
    Rethreshold,  // the last look's derivatives thresholded anew (the blur is the same)
    FirstLook,    // the first look's map again, restored if a later look replaced it
  };
  // Edges, arcs, grouping and candidates of one look at the frame.
  void search(const cv::Mat& image, const EdgeOptions& edges, const ArcOptions& arcs,
              StageTimes* ms, EdgePass pass);
  // The ring or all ellipses of the distinct candidates into `result`.
  void select(Detection* result);
  // Ring mode: candidates without a partner that hold a marker among the others (holdsMarker),
  // marked so (HatchLookOptions::markerSigns).
  void markMarkerHolders();
  // The support tests of a fitted group into `c`; true when it is supported: along the whole
  // perimeter (all mode), or on the part in view with its gaps explained (ring mode).
  // The least b / a of a fit in the detect() in progress (FitOptions).
  double minAxisRatio() const;
  // The support a candidate of `count` arcs must reach in the detect() in progress.
  double supportBar(int count) const;
  bool wholeSupported(const Ellipse& e, int count, DetectedEllipse* c);
  bool ringSupported(const Ellipse& e, int count, DetectedEllipse* c);
  // Whether the part of `e` in view, gaps an occluder or the frame edge explains left out, is
  // backed against `bar` (VisibleSupportOptions).
  bool visiblePartSupported(const Ellipse& e, double bar, double minVisible, DetectedEllipse* c);
  // Whether `e`, its edge support `s` short of the bar, is a ring with a faint side
  // (FaintSideOptions).
  bool faintSideSupported(const Ellipse& e, const PerimeterSupport& s, DetectedEllipse* c);
  // A candidate whose arcs gave a loose fit, refitted to the edges along its perimeter
  // (RefitOptions) and validated again.
  bool refitSupported(int count, DetectedEllipse* c);
  // Share of `e`'s perimeter backed by edges of the polarity opposite `polarity`.
  double otherPolaritySupport(const Ellipse& e, Polarity polarity) const;
  // Ring mode's last look at a frame with no ring: the frame's bright-inside outlines, each
  // looked inside for a band too thin for the edge map (ThinBandOptions); its ring, if any,
  // into `result`.
  void findThinBandRing(const cv::Mat& image, ArcOptions arcOptions, Detection* result);
  // Ring mode's answer, when it is a small ring with darkness around it, replaced by the hatch
  // found around it (HatchLookOptions), if any; true when one was found.
  bool lookForHatch(Detection* result);
  // Ring mode's answer replaced by the hatch found around another of the look's candidates, a
  // marker the answer does not hold, when that hatch is larger than the answer
  // (HatchLookOptions::besideAnswer); true when one was.
  bool lookForHatchBesideAnswer(Detection* result);
  // The hatch around `marker` when it is a small ring with darkness around it (the hatch
  // look's test) and findHatchAround finds one.
  bool hatchAround(const DetectedEllipse& marker, DetectedEllipse* hatch);
  // `hatch`, just found by hatchAround, as the answer, its points as the arcs drawn.
  void answerHatch(const DetectedEllipse& hatch, Detection* result);
  // Whether `e` is under SecondLookOptions::smallRingShare of the frame's short side.
  bool smallRing(const Ellipse& e) const;
  // Ring mode's look at the frame halved for a blurred ring (BlurredLookOptions), when no
  // other look found one; its ring, if taken, into `result`.
  void findBlurredRing(const cv::Mat& image, Detection* result);
  // Ring mode at a reduced scale, refitted at full resolution (CoarseOptions); false when the
  // frame is small enough for the direct path.
  bool detectCoarse(const cv::Mat& image, Detection* out);
  // Ring mode on `image` reduced by `f` (after a quick look at 2f, where CoarseOptions asks for
  // one) into `out`; returns the reduction of the answer: 2f when the quick look's stood.
  int detectReduced(const cv::Mat& image, int f, Detection* out);
  // `image` reduced by f (itself at f 1) into reduced_.
  const cv::Mat& reducedFrame(const cv::Mat& image, int f);
  // Whether a (reduced) frame of `size` gets a quick look (CoarseOptions::quickLookPixels).
  bool quickLookFits(cv::Size size) const;
  // False for a frame too small to hold an ellipse (under 8x8); throws std::length_error for
  // one above kMaxDetectPixels.
  static bool detectable(const cv::Mat& image);
  // The quick look (CoarseOptions) at `frame`, which is `image` reduced by `f` (f 1: `image`
  // itself), into `out`; true when its ring stands, confirmed and refitted into quickRing_.
  bool quickLook(const cv::Mat& image, const cv::Mat& frame, int f, Detection* out,
                 std::optional<std::pair<double, double>> trackedA = std::nullopt);
  // The quick look's detection at `reduced`, `image` reduced by `scale`, and its ring's
  // confirmation at full resolution (quickLook's).
  bool quickLookAt(const cv::Mat& image, const cv::Mat& reduced, int scale, Detection* out,
                   std::optional<std::pair<double, double>> trackedA);
  // The reduction, from `scale` on by powers of two, at which a tracked ring of semi-major axis
  // at least `minA` (full resolution) keeps CoarseOptions::trackedQuickMinSemiAxis reduced
  // pixels and a frame of `size` at least 64 on its short side.
  int trackedQuickScale(cv::Size size, int scale, double minA) const;
  // True when the quick look's answer `quick`, on a frame of `size` that is the full one
  // reduced by `scale`, is taken (CoarseOptions; `trackedA` as detectQuick's).
  bool quickRingStands(const Detection& quick, cv::Size size, int scale,
                       std::optional<std::pair<double, double>> trackedA) const;
  // `ring`, found on the frame reduced by `reduction`, scaled up and refitted along its
  // normals in `image` (the points into coarseProfile_); false, the ring only scaled up, when
  // the refit fails or moves it further than the reduced scale's error.
  bool refitAtFullResolution(const cv::Mat& image, int reduction, DetectedEllipse* ring);
  // Fits, validates and keeps one group of arcs; true when it became a candidate.
  bool evaluateGroup(const int* ids, int count, StageTimes* ms);
  void evaluateCandidates(StageTimes* ms);
  // True when an accepted candidate was grouped from both arcs.
  bool inOneCandidate(int arc1, int arc2) const;

  DetectorOptions options_;
  GroupingOptions grouping_;            // of the look in progress
  ValidationOptions validation_;        // of the detect() in progress (all mode: its own cosine)
  DetectMode mode_ = DetectMode::Ring;  // of the detect() in progress
  EdgeMap edges_;
  // The first look's edge map while a second look's is in edges_, for the thin-band look (same
  // thresholds, so no suppression pass again).
  cv::Mat firstLookEdges_;  // a view into firstLookStorage_, which only grows
  cv::Mat firstLookStorage_;
  bool firstLookEdgesSaved_ = false;
  ArcSet arcs_;
  // The first look's bright-inside arcs, for the thin-band look (ring mode).
  ArcSet rimArcs_;
  bool rimArcsKept_ = false;
  GroupingScratch groupingScratch_;
  std::vector<ArcTriplet> triplets_;
  std::vector<std::pair<int, int>> ranges_;
  std::vector<DetectedEllipse> candidates_;
  std::vector<Eigen::Vector2d> refinePoints_;
  // The look in progress's refits that failed for their ellipse alone (RefitOptions::
  // repeatTolerance): where they started.
  struct FailedRefit {
    Ellipse start;
    Polarity polarity;
    double bar;  // supportBar of its arc count
  };
  std::vector<FailedRefit> failedRefits_;
  // Semi-major axis of the largest ellipse of this frame's first look that had good arcs and
  // some support but failed validation (SecondLookOptions::nearMissSupport).
  double largestNearMiss_ = 0;
  PolygonScratch polygonScratch_;
  ExplainedScratch explainedScratch_;
  std::vector<uint8_t> sampleStates_;
  std::vector<double> partnerScratch_;
  // The coarse path: the reduced frame, its own detector (coarse off), the full-resolution refit;
  // the quick look's frame and detector (the first look alone).
  cv::Mat reduced_, quickReduced_;
  cv::Mat sampled_, sampledStorage_;  // a tracker's quick look at its ring's scale (sampleToGray)
  cv::Mat reductionScratch_;          // reduceToGray's halves on the way to reduced_
  std::unique_ptr<EllipseDetector> coarseDetector_, quickDetector_;
  // The blurred look's halved frame and detector (BlurredLookOptions).
  cv::Mat blurredReduced_;
  std::unique_ptr<EllipseDetector> blurredDetector_;
  Detection blurredResult_;
  DetectedEllipse quickRing_;  // the quick look's ring, refitted at full resolution
  int lastReduction_ = 1;
  bool firstLookInDoubt_ = false;
  ProfileScratch coarseProfile_;
  ProfileScratch hatchProfile_;  // the hatch look's searches
  ThinBandScratch thinBandScratch_;
  BlurScratch blurScratch_;
};

}  // namespace dockring
