#include "detector/detector.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <utility>

#include "detector/grey_samples.h"

namespace dockring {

namespace {
using Clock = std::chrono::steady_clock;

// Ring candidates backed along this share of the perimeter in the frame have no gap to explain.
constexpr double kNothingToExplain = 0.95;

// True when the second look's ring `second` is to replace the first look's `first`.
bool outranks(const DetectedEllipse& second, const DetectedEllipse& first,
              const SecondLookOptions& look) {
  if (holdsCentreOf(second.ellipse, first.ellipse)) return true;
  return ringSigned(second) && second.ellipse.a > look.replaceScale * first.ellipse.a;
}

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}
}  // namespace

void addStageTimes(const StageTimes& spent, StageTimes* ms) {
  ms->edges += spent.edges;
  ms->arcs += spent.arcs;
  ms->grouping += spent.grouping;
  ms->fit += spent.fit;
  ms->validate += spent.validate;
  ms->refine += spent.refine;
  ms->total += spent.total;
}

std::string DetectorOptions::Check() const {
  for (const std::string& problem :
       {edges.Check(), arcs.Check(), grouping.Check(), fit.Check(), validation.Check(),
        selection.Check(), refinement.Check(), refit.Check(), visible.Check(), secondLook.Check(),
        thinBand.Check(), blurCorrection.Check(), concentric.Check(), all.Check(), coarse.Check(),
        faintSide.Check(), hatchLook.Check(), loneDisk.Check(), blurredLook.Check()}) {
    if (!problem.empty()) return problem;
  }
  return "";
}

std::string AllModeOptions::Check() const {
  if (!(cannyLow > 0 && cannyLow <= cannyHigh)) {
    return "all.canny_low must be > 0 and <= all.canny_high";
  }
  if (!(supportCosine >= -1 && supportCosine <= 1)) return "all.support_cosine must be in [-1, 1]";
  if (maxTriplets < 1) return "all.max_triplets must be >= 1";
  if (minArcLength < 3) return "all.min_arc_length must be >= 3";
  if (cornerMinStraight < 0) return "all.corner_min_straight must be >= 0";
  if (!(sameFitTolerance >= 0)) return "all.same_fit_tolerance must be >= 0";
  if (!(minArcInlierShare >= 0 && minArcInlierShare <= 1)) {
    return "all.min_arc_inlier_share must be in [0, 1]";
  }
  if (!(largeTwoArcAxis >= 0)) return "all.large_two_arc_axis must be >= 0";
  if (!(largeTwoArcSupport >= 0 && largeTwoArcSupport <= 1)) {
    return "all.large_two_arc_support must be in [0, 1]";
  }
  if (!(maxCrossedShare >= 0 && maxCrossedShare <= 1)) {
    return "all.max_crossed_share must be in [0, 1]";
  }
  if (!(maxCrossedShareTwoArcs >= 0 && maxCrossedShareTwoArcs <= 1)) {
    return "all.max_crossed_share_two_arcs must be in [0, 1]";
  }
  if (!(minInsideShare > 0 && minInsideShare <= 1)) {
    return "all.min_inside_share must be in (0, 1]";
  }
  return explained.Check();
}

std::string SecondLookOptions::Check() const {
  if (!(cannyLow > 0 && cannyLow <= cannyHigh)) {
    return "second_look.canny_low must be > 0 and <= second_look.canny_high";
  }
  if (!(noiseFactor >= 0)) return "second_look.noise_factor must be >= 0";
  if (!(groupingShare > 0 && groupingShare <= 1)) {
    return "second_look.grouping_share must be in (0, 1]";
  }
  if (!(smallRingShare >= 0 && smallRingShare < 1)) {
    return "second_look.small_ring_share must be in [0, 1)";
  }
  if (minArcLength < 3) return "second_look.min_arc_length must be >= 3";
  if (textureBlock < 4) return "second_look.texture_block must be >= 4";
  if (!(maxTextureDensity > 0 && maxTextureDensity <= 1)) {
    return "second_look.max_texture_density must be in (0, 1]";
  }
  if (!(replaceScale >= 1)) return "second_look.replace_scale must be >= 1";
  if (!(nearMissSupport >= 0 && nearMissSupport <= 1)) {
    return "second_look.near_miss_support must be in [0, 1]";
  }
  return "";
}

EllipseDetector::EllipseDetector(const DetectorOptions& options) : options_(options) {
  const std::string problem = options_.Check();
  if (!problem.empty()) throw std::invalid_argument(problem);
}

bool faceInFrame(const Ellipse& e, cv::Size size) {
  Ellipse face = e;
  face.a *= 1.3;
  face.b *= 1.3;
  int inside = 0;
  for (int k = 0; k < 64; ++k) {
    const Eigen::Vector2d p = ellipsePoint(face, 2 * M_PI * k / 64);
    inside += p.x() >= 0 && p.y() >= 0 && p.x() < size.width && p.y() < size.height;
  }
  return inside >= 0.8 * 64;
}

std::string oversizeReason(cv::Size size) {
  if (static_cast<long long>(size.width) * size.height <= kMaxDetectPixels) return "";
  return std::to_string(size.width) + "x" + std::to_string(size.height) + ", the limit is " +
         std::to_string(kMaxDetectPixels) + " pixels";
}

Detection EllipseDetector::detect(const cv::Mat& image, DetectMode mode) {
  Detection result;
  detect(image, mode, &result);
  return result;
}

void EllipseDetector::detect(const cv::Mat& image, DetectMode mode, Detection* out) {
  Detection& result = *out;
  result.ellipses.clear();
  result.ms = {};
  const auto start = Clock::now();
  arcs_.points.clear();
  arcs_.arcs.clear();
  candidates_.clear();
  largestNearMiss_ = 0;
  lastReduction_ = 1;
  firstLookInDoubt_ = false;
  if (!detectable(image)) return;
  if (mode == DetectMode::Ring && detectCoarse(image, out)) return;
  mode_ = mode;
  ArcOptions arcOptions = options_.arcs;
  arcOptions.keepBrightInside = arcOptions.keepBrightInside && mode == DetectMode::All;
  if (mode == DetectMode::All) {
    arcOptions.minLength = options_.all.minArcLength;
    arcOptions.cornerMinStraight = options_.all.cornerMinStraight;
  }
  grouping_ = options_.grouping;
  // All-ellipses mode has its own edge thresholds and support direction (AllModeOptions).
  EdgeOptions edgeOptions = options_.edges;
  validation_ = options_.validation;
  if (mode == DetectMode::All) {
    edgeOptions.cannyLow = options_.all.cannyLow;
    edgeOptions.cannyHigh = options_.all.cannyHigh;
    validation_.supportCosine = options_.all.supportCosine;
    validation_.minInsideShare = options_.all.minInsideShare;
    grouping_.maxTriplets = options_.all.maxTriplets;
    grouping_.pairBoundPerQuarter = options_.all.pairBoundPerQuarter;
    grouping_.tripletBoundPerQuarter = options_.all.tripletBoundPerQuarter;
  }
  search(image, edgeOptions, arcOptions, &result.ms, EdgePass::Detect);
  select(&result);
  // A port beside the hatch, answered where the hatch's own edge is too faint: its marker shows.
  const bool hatchBeside = mode == DetectMode::Ring && lookForHatchBesideAnswer(&result);

  const SecondLookOptions& look = options_.secondLook;
  // A small first-look ring is looked past when darkness lies around it, or a far larger
  // ellipse came close to passing.
  const bool small = !hatchBeside && !result.ellipses.empty() &&
                     smallRing(result.ellipses[0].ellipse) &&
                     (darkAroundRing(edges_.gray, result.ellipses[0].ellipse) ||
                      largestNearMiss_ > look.replaceScale * result.ellipses[0].ellipse.a);
  firstLookInDoubt_ = mode == DetectMode::Ring && (result.ellipses.empty() || small);
  // A marker's hatch is looked for around it first: found, the second look is spared (its ring
  // would have had to enclose the marker to replace it: the same hatch).
  const bool hatchTried = firstLookInDoubt_ && small && options_.hatchLook.beforeSecondLook;
  const Ellipse tried = hatchTried ? result.ellipses[0].ellipse : Ellipse{};
  const bool hatchFirst = hatchTried && lookForHatch(&result);
  if (firstLookInDoubt_ && look.enabled && !hatchFirst) {
    // A small ring may be a marker inside a faint hatch, or a port beside a ring whose shaded
    // side is faint: the second look may find the ring.
    const std::optional<DetectedEllipse> first =
        result.ellipses.empty() ? std::nullopt : std::optional(result.ellipses[0]);
    // Thresholds above the frame's noise: its median gradient magnitude, times a factor.
    const double noise = look.noiseFactor * medianGradientMagnitude(edges_);
    EdgeOptions faint = options_.edges;
    faint.cannyHigh = std::max(look.cannyHigh, noise);
    faint.cannyLow = std::min(faint.cannyHigh, std::max(look.cannyLow, 0.45 * noise));
    if (faint.cannyHigh < options_.edges.cannyHigh) {
      arcOptions.minLength = std::min(arcOptions.minLength, look.minArcLength);
      // Fainter edges bring many more arcs of texture: the grouping gets a share of its bounds.
      grouping_.maxPairs = std::max(1, int(look.groupingShare * grouping_.maxPairs));
      grouping_.maxTriplets = std::max(1, int(look.groupingShare * grouping_.maxTriplets));
      grouping_.maxPairFits = int(look.groupingShare * grouping_.maxPairFits);
      candidates_.clear();
      result.ellipses.clear();
      search(image, faint, arcOptions, &result.ms, EdgePass::Rethreshold);
      select(&result);
      for (auto& e : result.ellipses) e.secondLook = true;
      if (look.requirePartner && !result.ellipses.empty() && !ringSigned(result.ellipses[0]) &&
          faceInFrame(result.ellipses[0].ellipse, image.size())) {
        result.ellipses.clear();
      }
      // The first look's ring stands unless the second one found a ring around it, or a far
      // larger one with a concentric partner.
      if (first && (result.ellipses.empty() || !outranks(result.ellipses[0], *first, look))) {
        result.ellipses.assign(1, *first);
      }
    }
  }
  // Looked for again unless around the very ring it was not found around (the grey is the same).
  if (mode == DetectMode::Ring && !result.ellipses.empty() && !hatchFirst && !hatchBeside &&
      !(hatchTried && identicalEllipses(result.ellipses[0].ellipse, tried))) {
    lookForHatch(&result);
  }
  if (mode == DetectMode::Ring && result.ellipses.empty() && options_.thinBand.enabled) {
    findThinBandRing(image, arcOptions, &result);
  }

  auto t = Clock::now();
  for (auto& e : result.ellipses) {
    refineEllipse(edges_, validation_, options_.refinement, &refinePoints_, &e);
  }
  // A defocused ring comes out small where its face is thin: corrected for its neighbour.
  if (mode == DetectMode::Ring && options_.blurCorrection.enabled && !result.ellipses.empty()) {
    correctForBlur(edges_.gray, options_.blurCorrection, &blurScratch_, &result.ellipses[0]);
  }
  result.ms.refine = msSince(t);
  if (mode == DetectMode::Ring && result.ellipses.empty() && options_.blurredLook.enabled) {
    findBlurredRing(image, &result);
  }
  result.ms.total = msSince(start);
}

bool EllipseDetector::detectable(const cv::Mat& image) {
  if (image.empty() || image.rows < 8 || image.cols < 8) return false;
  if (const std::string reason = oversizeReason(image.size()); !reason.empty()) {
    throw std::length_error("frame too large (" + reason + ")");
  }
  return true;
}

void EllipseDetector::findThinBandRing(const cv::Mat& image, ArcOptions arcOptions,
                                       Detection* result) {
  // The first look's thresholds, bright-inside arcs alone: the rims' outlines.
  arcOptions.minLength = options_.arcs.minLength;
  arcOptions.keepBrightInside = true;
  arcOptions.keepDarkInside = false;
  grouping_ = options_.grouping;
  candidates_.clear();
  search(image, options_.edges, arcOptions, &result->ms, EdgePass::FirstLook);
  const auto t = Clock::now();
  keepDistinct(options_.selection, &candidates_, &polygonScratch_);
  const ThinBandOptions& o = options_.thinBand;
  int rims = 0;
  for (const DetectedEllipse& rim : candidates_) {
    if (rims >= o.maxRims) break;
    if (rim.polarity != Polarity::BrightInside || rim.support < o.minRimSupport) continue;
    ++rims;
    DetectedEllipse band;
    if (!findThinBand(image, rim.ellipse, o, options_.concentric, options_.fit, validation_,
                      &thinBandScratch_, &band) ||
        band.ellipse.a < options_.selection.minRingSemiAxis) {
      continue;
    }
    // What is drawn: the band's outer edge as found along the normals.
    arcs_.points = thinBandScratch_.outer.arcs.points;
    arcs_.arcs = thinBandScratch_.outer.arcs.arcs;
    result->ellipses.push_back(band);
    break;
  }
  result->ms.validate += msSince(t);
}

void EllipseDetector::search(const cv::Mat& image, const EdgeOptions& edgeOptions,
                             const ArcOptions& arcOptions, StageTimes* ms, EdgePass pass) {
  auto t = Clock::now();
  failedRefits_.clear();  // each look its own edge map
  switch (pass) {
    case EdgePass::Detect:
      detectEdges(image, edgeOptions, &edges_);
      firstLookEdgesSaved_ = false;
      break;
    case EdgePass::Rethreshold:
      // Kept only for the thin-band look, the one look that needs the first look's map again:
      // the rethreshold writes every mark of another buffer, swapped in (no copy).
      if (!firstLookEdgesSaved_ && options_.thinBand.enabled) {
        // Into storage that only grows: a tracker's windows change size from frame to frame.
        viewInto(&firstLookStorage_, edges_.edges.size(), CV_8UC1, &firstLookEdges_);
        std::swap(edges_.edges, firstLookEdges_);
        firstLookEdgesSaved_ = true;
      }
      rethresholdEdges(edgeOptions.cannyLow, edgeOptions.cannyHigh, &edges_);
      if (options_.secondLook.maxTextureDensity < 1) {
        clearDenseBlocks(options_.secondLook.textureBlock, options_.secondLook.maxTextureDensity,
                         &edges_.edges);
      }
      break;
    case EdgePass::FirstLook:
      // The next detectEdges views its own storage again, wherever this map lies.
      if (firstLookEdgesSaved_) std::swap(edges_.edges, firstLookEdges_);
      firstLookEdgesSaved_ = false;
      break;
  }
  ms->edges += msSince(t);

  t = Clock::now();
  if (pass == EdgePass::FirstLook && rimArcsKept_) {
    // The thin-band look's arcs are the first look's bright-inside ones, taken aside by it.
    arcs_.points.swap(rimArcs_.points);
    arcs_.arcs.swap(rimArcs_.arcs);
    rimArcsKept_ = false;
  } else {
    // Ring mode's first look extracts the bright-inside arcs with the rest, for the thin-band
    // look (the same edges and options but for the polarity), and sets them aside.
    const bool keepRims =
        pass == EdgePass::Detect && mode_ == DetectMode::Ring && options_.thinBand.enabled;
    ArcOptions withRims = arcOptions;
    withRims.keepBrightInside = withRims.keepBrightInside || keepRims;
    extractArcs(edges_, withRims, &arcs_);
    if (keepRims) takeArcsOfPolarity(Polarity::BrightInside, &arcs_, &rimArcs_);
    if (pass == EdgePass::Detect) rimArcsKept_ = keepRims;
  }
  ms->arcs += msSince(t);

  t = Clock::now();
  findTriplets(arcs_, grouping_, &groupingScratch_, &triplets_);
  ms->grouping += msSince(t);

  evaluateCandidates(ms);
}

void EllipseDetector::select(Detection* result) {
  const auto t = Clock::now();
  if (mode_ == DetectMode::All) {
    keepExplaining(options_.selection, options_.all.explained, edges_, validation_, &candidates_,
                   &explainedScratch_, &polygonScratch_);
    result->ellipses.assign(candidates_.begin(), candidates_.end());
    result->ms.validate += msSince(t);
    return;
  }
  keepDistinct(options_.selection, &candidates_, &polygonScratch_);
  if (mode_ == DetectMode::Ring) {
    if (options_.concentric.enabled) {
      for (DetectedEllipse& c : candidates_) {
        if (!ringEligible(c, options_.selection)) continue;
        c.partnerScale = concentricPartner(edges_, c.ellipse, c.polarity, validation_,
                                           options_.concentric, &partnerScratch_);
      }
      markMarkerHolders();
    }
    int ring = chooseRing(candidates_, options_.selection);
    while (ring >= 0 && isLoneDisk(edges_.gray, candidates_[ring], options_.loneDisk)) {
      candidates_[ring].passedOver = true;
      ring = chooseRing(candidates_, options_.selection);
    }
    if (ring >= 0) result->ellipses.push_back(candidates_[ring]);
  } else {
    for (const auto& c : candidates_) {
      if (c.support >= options_.selection.minSupportAll) result->ellipses.push_back(c);
    }
  }
  result->ms.validate += msSince(t);
}

double EllipseDetector::minAxisRatio() const {
  const FitOptions& fo = options_.fit;
  return mode_ == DetectMode::Ring ? std::max(fo.minAxisRatio, fo.minAxisRatioRing)
                                   : fo.minAxisRatio;
}

double EllipseDetector::supportBar(int count) const {
  if (mode_ == DetectMode::Ring && options_.visible.enabled) {
    return count == 2 ? options_.visible.minSupportTwoArcs : options_.visible.minSupport;
  }
  return count == 2                  ? validation_.minSupportTwoArcs
         : mode_ == DetectMode::Ring ? options_.selection.minSupportRing
                                     : options_.selection.minSupportAll;
}

bool EllipseDetector::wholeSupported(const Ellipse& e, int count, DetectedEllipse* c) {
  const AllModeOptions& all = options_.all;
  const bool allMode = mode_ == DetectMode::All;
  const double minSupport = allMode && count == 2 && e.a >= all.largeTwoArcAxis
                                ? std::min(all.largeTwoArcSupport, supportBar(count))
                                : supportBar(count);
  const PerimeterSupport s = perimeterSupport(edges_, e, c->polarity, validation_, minSupport);
  c->support = s.support;
  c->tightSupport = s.tightSupport;
  if (allMode && s.crossedShare > (count == 2 ? all.maxCrossedShareTwoArcs : all.maxCrossedShare)) {
    return false;
  }
  return s.insideShare >= validation_.minInsideShare && s.support >= minSupport;
}

bool EllipseDetector::ringSupported(const Ellipse& e, int count, DetectedEllipse* c) {
  const VisibleSupportOptions& vo = options_.visible;
  const double bar = supportBar(count);
  const double minVisible = e.a < vo.smallRing ? vo.minVisibleShareSmall : vo.minVisibleShare;
  const PerimeterSupport s =
      perimeterSupport(edges_, e, c->polarity, validation_, vo.minWholeSupport);
  c->support = s.support;
  c->tightSupport = s.tightSupport;
  if (s.insideShare < validation_.minInsideShare || s.support < vo.minWholeSupport) {
    return false;
  }
  // Backed nearly all round: no gap to explain.
  if (s.support >= kNothingToExplain) return true;
  // The part judged below keeps every backed sample and at least minVisible of the perimeter,
  // so a candidate backed along less than bar * minVisible of it cannot pass (most candidates
  // of a textured frame's second look lie just above minWholeSupport, and judging their gaps
  // was most of its cost). The support itself stays whole: the refit and the near-miss
  // test read it.
  if (s.support * s.insideShare >= bar * minVisible &&
      visiblePartSupported(e, bar, minVisible, c)) {
    return true;
  }
  return faintSideSupported(e, s, c);
}

bool EllipseDetector::visiblePartSupported(const Ellipse& e, double bar, double minVisible,
                                           DetectedEllipse* c) {
  const VisibleSupportOptions& vo = options_.visible;
  // Judged on the part in view: a long gap counts against the candidate unless an occluder or
  // the frame edge explains it (a crescent's or a partial circle's does not).
  VisibleSupportOptions twoSided = vo;
  twoSided.oneSidedCrossing = false;
  VisibleSupport v =
      visibleSupport(edges_, e, c->polarity, validation_, twoSided, &sampleStates_, bar);
  auto passes = [&](const VisibleSupport& s) {
    return s.visibleShare >= minVisible && s.support >= bar && s.explainedGaps <= vo.maxGaps;
  };
  if (!passes(v)) {
    // An occluder as dark as the hatch leaves crossings outside only; a dark disk with a bar
    // joined to it looks the same, so only a ring with its face's outer edge near may use them.
    if (!vo.oneSidedCrossing) return false;
    v = visibleSupport(edges_, e, c->polarity, validation_, vo, &sampleStates_, bar);
    if (!passes(v)) return false;
    const double partner = concentricPartner(edges_, e, c->polarity, validation_,
                                             options_.concentric, &partnerScratch_);
    if (partner <= 0 || partner > vo.oneSidedMaxPartnerScale) return false;
    // Under a dark arm the hidden part shows no edge; a round part's outline that goes on
    // around against a darker background (an end effector's disk over black space) shows
    // the other polarity there.
    if (otherPolaritySupport(e, c->polarity) > vo.oneSidedMaxOtherPolarity) return false;
  }
  c->tightSupport *= v.support / std::max(c->support, 1e-9);
  c->support = v.support;
  c->visibleShare = v.visibleShare;
  return true;
}

bool EllipseDetector::faintSideSupported(const Ellipse& e, const PerimeterSupport& s,
                                         DetectedEllipse* c) {
  const FaintSideOptions& o = options_.faintSide;
  if (!o.enabled || s.support < o.minEdgeSupport || s.insideShare < o.minInsideShare ||
      e.b < o.minSemiMinor) {
    return false;
  }
  if (weakestSectorStep(edges_.gray, e, c->polarity, o) < o.minStep) return false;
  const double partner =
      concentricPartner(edges_, e, c->polarity, validation_, options_.concentric, &partnerScratch_);
  return partner > 0 && partner <= o.maxPartnerScale;
}

double EllipseDetector::otherPolaritySupport(const Ellipse& e, Polarity polarity) const {
  return perimeterSupport(edges_, e, opposite(polarity), validation_).support;
}

bool EllipseDetector::refitSupported(int count, DetectedEllipse* c) {
  const RefitOptions& ro = options_.refit;
  if (!ro.enabled || c->support < ro.minSupport) return false;
  if (ro.maxSemiAxis > 0 && c->ellipse.a > ro.maxSemiAxis) return false;
  // Beside an ellipse this look already took, a refit would find that one again.
  for (const DetectedEllipse& taken : candidates_) {
    if (taken.polarity == c->polarity &&
        perimeterOffset(taken.ellipse, c->ellipse) <= ro.takenTolerance) {
      return false;
    }
  }
  // A refit that failed against a bar fails against any higher one.
  const FailedRefit start{c->ellipse, c->polarity, supportBar(count)};
  for (const FailedRefit& f : failedRefits_) {
    if (f.polarity == start.polarity && f.bar <= start.bar &&
        perimeterOffset(f.start, start.start) <= ro.repeatTolerance) {
      return false;
    }
  }
  // What fails below for the ellipse alone, whichever group brought it, fails near it too.
  auto failed = [&] {
    failedRefits_.push_back(start);
    return false;
  };
  ValidationOptions wide = validation_;
  wide.supportRadius = ro.gatherRadius;
  Ellipse e = c->ellipse;
  for (int round = 0; round < ro.rounds; ++round) {
    if (!fitToSupport(edges_, e, c->polarity, wide, &refinePoints_, &e)) return failed();
    if (e.b < options_.fit.minSemiAxis || e.b < minAxisRatio() * e.a) return failed();
  }
  // This group's arcs must lie on the refit; another group's may.
  c->arcScore = arcScore(arcs_.points, ranges_, e, validation_.inlierDistance);
  if (c->arcScore <= validation_.minArcScore) return false;
  // The refit makes a neat ellipse of any round outline: one that is the other polarity along
  // part of its perimeter (an arm's grey end against black space) is not a hatch's edge.
  if (otherPolaritySupport(e, c->polarity) > ro.maxOtherPolarity) return failed();
  c->ellipse = e;
  const bool supported =
      options_.visible.enabled ? ringSupported(e, count, c) : wholeSupported(e, count, c);
  return supported || failed();
}

bool EllipseDetector::evaluateGroup(const int* ids, int count, StageTimes* ms) {
  const double diagonal = std::hypot(edges_.edges.cols, edges_.edges.rows);
  const FitOptions& fo = options_.fit;
  auto t = Clock::now();
  ranges_.clear();
  for (int k = 0; k < count; ++k)
    ranges_.push_back({arcs_.arcs[ids[k]].begin, arcs_.arcs[ids[k]].end});
  Ellipse e;
  const bool fitted = fitEllipseDirect(arcs_.points, ranges_, &e);
  ms->fit += msSince(t);
  if (!fitted || e.b < fo.minSemiAxis || e.b < minAxisRatio() * e.a ||
      e.a > fo.maxSemiAxisPerDiagonal * diagonal) {
    return false;
  }
  t = Clock::now();
  const Polarity polarity = arcs_.arcs[ids[0]].polarity;
  if (mode_ == DetectMode::All && options_.all.sameFitTolerance > 0) {
    // Most groups of a clear outline fit the same ellipse; the selection would drop the copies.
    for (const DetectedEllipse& taken : candidates_) {
      if (taken.polarity == polarity &&
          perimeterOffset(taken.ellipse, e) <= options_.all.sameFitTolerance) {
        ms->validate += msSince(t);
        return false;
      }
    }
  }
  DetectedEllipse c;
  c.ellipse = e;
  c.polarity = polarity;
  double worstArc = 0.0;
  c.arcScore = arcScore(arcs_.points, ranges_, e, validation_.inlierDistance, &worstArc);
  bool accepted = false;
  // All mode: a bridge across two objects fits most points of its long arcs and few of the
  // short one, and eq. 12 over all the points still passes it.
  const bool eachArcOn = mode_ != DetectMode::All || worstArc >= options_.all.minArcInlierShare;
  if (c.arcScore > validation_.minArcScore && eachArcOn) {
    bool supported = mode_ == DetectMode::Ring && options_.visible.enabled
                         ? ringSupported(e, count, &c)
                         : wholeSupported(e, count, &c);
    if (!supported && mode_ == DetectMode::Ring) {
      if (c.support >= options_.secondLook.nearMissSupport) {
        largestNearMiss_ = std::max(largestNearMiss_, e.a);
      }
      supported = refitSupported(count, &c);
    }
    if (supported) {
      c.quality = candidateQuality(c.arcScore, c.support, c.tightSupport);
      for (int k = 0; k < count; ++k) c.arcs[k] = ids[k];
      c.arcCount = count;
      candidates_.push_back(c);
      accepted = true;
    }
  }
  ms->validate += msSince(t);
  return accepted;
}

bool EllipseDetector::inOneCandidate(int arc1, int arc2) const {
  for (const DetectedEllipse& c : candidates_) {
    bool has1 = false, has2 = false;
    for (int k = 0; k < c.arcCount; ++k) {
      has1 = has1 || c.arcs[k] == arc1;
      has2 = has2 || c.arcs[k] == arc2;
    }
    if (has1 && has2) return true;
  }
  return false;
}

void EllipseDetector::evaluateCandidates(StageTimes* ms) {
  for (const ArcTriplet& triplet : triplets_) evaluateGroup(triplet.arcs, 3, ms);
  // Two-arc groups reach ellipses that occlusion or small size left with fewer quarters
  // (findTriplets leaves at most grouping_.maxPairFits of them).
  for (const auto& pairs : groupingScratch_.pairs) {
    for (const ArcPair& p : pairs) {
      // Both arcs already in one accepted candidate: the pair would refit that ellipse.
      if (inOneCandidate(p.first, p.second)) continue;
      const int ids[2] = {p.first, p.second};
      evaluateGroup(ids, 2, ms);
    }
  }
}

}  // namespace dockring
