// EllipseDetector's coarse-to-fine path for large frames (CoarseOptions).
#include <chrono>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "detector/detector.h"
#include "detector/gray_reduction.h"

namespace dockring {

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

// The smallest power of two that brings `size` to at most `maxPixels`.
int reductionFactor(cv::Size size, int maxPixels) {
  int factor = 1;
  while (static_cast<double>(size.width / factor) * (size.height / factor) > maxPixels &&
         size.width / (2 * factor) >= 8 && size.height / (2 * factor) >= 8) {
    factor *= 2;
  }
  return factor;
}

// A reduced-scale ellipse in full-resolution coordinates (pixel centres: x' = (x + 0.5) f - 0.5).
Ellipse scaledUp(const Ellipse& e, int f) {
  return {(e.x + 0.5) * f - 0.5, (e.y + 0.5) * f - 0.5, e.a * f, e.b * f, e.angleRad};
}

void scaleArcs(const ArcSet& from, int f, ArcSet* to) {
  to->arcs = from.arcs;
  to->points.resize(from.points.size());
  for (size_t i = 0; i < from.points.size(); ++i) {
    to->points[i] = {from.points[i].x * f + f / 2, from.points[i].y * f + f / 2};
  }
}

}  // namespace

bool EllipseDetector::refitAtFullResolution(const cv::Mat& image, int reduction,
                                            DetectedEllipse* ring) {
  ring->ellipse = scaledUp(ring->ellipse, reduction);
  // The reduced scale's error is about a reduced pixel: search that far and a little more.
  const double range = 2.0 * reduction + 2;
  DetectedEllipse refit = *ring;
  if (!searchAlongNormals(image, ring->ellipse, ring->polarity, range, options_.coarse.profile,
                          options_.fit, options_.validation, &coarseProfile_, &refit) ||
      std::hypot(refit.ellipse.x - ring->ellipse.x, refit.ellipse.y - ring->ellipse.y) > range ||
      std::abs(refit.ellipse.a - ring->ellipse.a) > range) {
    return false;
  }
  ring->ellipse = refit.ellipse;
  ring->support = refit.support;
  ring->tightSupport = refit.tightSupport;
  ring->arcs = refit.arcs;
  ring->arcCount = refit.arcCount;
  return true;
}

bool EllipseDetector::quickRingStands(const Detection& quick, cv::Size size, int scale,
                                      std::optional<std::pair<double, double>> trackedA) const {
  if (quick.ellipses.empty() || quickDetector_->firstLookInDoubt()) return false;
  const DetectedEllipse& ring = quick.ellipses[0];
  // Only a ring in full view: at the reduced scale an occluder's edges beside a gap blur into
  // one another, and a gap's explanation is the direct path's to judge. Where asked, only the
  // ring's signature where its face is in the frame, unless it is the tracked ring's size
  // (CoarseOptions::quickLookNeedsSignature).
  if (ring.visibleShare < 1.0) return false;
  if (!options_.coarse.quickLookNeedsSignature || ringSigned(ring) ||
      !faceInFrame(ring.ellipse, size)) {
    return true;
  }
  const double a = ring.ellipse.a * scale;
  return trackedA && a >= trackedA->first && a <= trackedA->second;
}

void EllipseDetector::findBlurredRing(const cv::Mat& image, Detection* result) {
  const BlurredLookOptions& o = options_.blurredLook;
  if (std::min(image.cols, image.rows) < o.minShortSide) return;
  if (!blurredDetector_) {
    DetectorOptions half = options_;
    half.coarse.enabled = false;  // the halved frame is looked at whole, as a small frame is
    half.blurredLook.enabled = false;
    // A band too thin for the edge map is no blurred ring: its look is the full frame's.
    half.thinBand.enabled = false;
    blurredDetector_ = std::make_unique<EllipseDetector>(half);
  }
  const auto t = Clock::now();
  reduceToGray(image, 2, &blurredReduced_);
  const double resizeMs = msSince(t);
  Detection& half = blurredResult_;  // kept: its list's capacity is reused
  blurredDetector_->detect(blurredReduced_, DetectMode::Ring, &half);
  half.ms.edges += resizeMs;
  half.ms.total = 0;  // the caller's total counts it
  addStageTimes(half.ms, &result->ms);
  if (half.ellipses.empty()) return;
  DetectedEllipse ring = half.ellipses[0];
  ring.ellipse = scaledUp(ring.ellipse, 2);
  const bool partnered = ring.partnerScale > 0 || !faceInFrame(ring.ellipse, image.size());
  if (ring.visibleShare < 0.99 || !partnered || ring.ellipse.a < o.minSemiAxis) return;
  // An ellipse the full-resolution edges back was seen there and turned down (a blob's outline
  // joined to a partly hidden ring's): the halved frame is for what they cannot see.
  if (perimeterSupport(edges_, ring.ellipse, ring.polarity, validation_).support >=
      options_.selection.minSupportRing) {
    return;
  }
  result->ellipses.push_back(ring);
  // What is drawn: the arcs the halved frame's ring was found from, at full resolution.
  scaleArcs(blurredDetector_->arcs(), 2, &arcs_);
  lastReduction_ = 2;
}

std::string BlurredLookOptions::Check() const {
  if (!(minSemiAxis >= 0)) return "blurred_look.min_semi_axis must be >= 0";
  if (minShortSide < 16) return "blurred_look.min_short_side must be >= 16";
  return "";
}

std::string CoarseOptions::Check() const {
  if (maxPixels < 64 * 64) return "coarse.max_pixels must be >= 4096";
  if (quickLookPixels < 0) return "coarse.quick_look_pixels must be >= 0";
  if (!(quickLookMinSupport >= 0 && quickLookMinSupport <= 1)) {
    return "coarse.quick_look_min_support must be in [0, 1]";
  }
  if (!(trackedQuickMinSemiAxis >= 8)) return "coarse.tracked_quick_min_semi_axis must be >= 8";
  return profile.Check();
}

bool EllipseDetector::quickLook(const cv::Mat& image, const cv::Mat& frame, int f, Detection* out,
                                std::optional<std::pair<double, double>> trackedA) {
  const auto t = Clock::now();
  // From the reduced frame where there is one: a quarter of the pixels to read again.
  reduceToGray(f > 1 ? frame : image, 2, &quickReduced_);
  const double resizeMs = msSince(t);
  const bool stands = quickLookAt(image, quickReduced_, 2 * f, out, trackedA);
  out->ms.edges += resizeMs;
  return stands;
}

bool EllipseDetector::quickLookAt(const cv::Mat& image, const cv::Mat& reduced, int scale,
                                  Detection* out,
                                  std::optional<std::pair<double, double>> trackedA) {
  if (!quickDetector_) {
    DetectorOptions quick = options_;
    quick.coarse.enabled = false;
    quick.secondLook.enabled = false;
    quick.thinBand.enabled = false;
    quick.blurredLook.enabled = false;
    // Its answer stands only out of doubt, and the hatch look runs only on one in doubt.
    quick.hatchLook.enabled = false;
    // Its ring is refitted at full resolution if it stands: a refinement and blur correction
    // at the reduced scale would be replaced (the same answers on the hard yardstick's seeds).
    quick.refinement.enabled = false;
    quick.blurCorrection.enabled = false;
    quickDetector_ = std::make_unique<EllipseDetector>(quick);
  }
  quickDetector_->detect(reduced, DetectMode::Ring, out);
  if (!quickRingStands(*out, reduced.size(), scale, trackedA)) return false;
  // Confirmed at full resolution: its refit along the normals must hold, nearly all round.
  quickRing_ = out->ellipses[0];
  const auto t = Clock::now();
  const bool confirmed = refitAtFullResolution(image, scale, &quickRing_) &&
                         quickRing_.support >= options_.coarse.quickLookMinSupport;
  out->ms.refine += msSince(t);
  return confirmed;
}

int EllipseDetector::trackedQuickScale(cv::Size size, int scale, double minA) const {
  const int minSide = std::min(size.width, size.height);
  while (minA / (2 * scale) >= options_.coarse.trackedQuickMinSemiAxis &&
         minSide / (2 * scale) >= 64) {
    scale *= 2;
  }
  return scale;
}

bool EllipseDetector::quickLookFits(cv::Size size) const {
  const int quickPixels = options_.coarse.quickLookPixels;
  return quickPixels > 0 && static_cast<double>(size.width) * size.height > quickPixels;
}

const cv::Mat& EllipseDetector::reducedFrame(const cv::Mat& image, int f) {
  if (f == 1) return image;
  // Averaging f x f blocks: the reduced frame is also less noisy.
  reduceToGray(image, f, &reduced_, &reductionScratch_);
  return reduced_;
}

bool EllipseDetector::detectQuick(const cv::Mat& image, Detection* out,
                                  std::optional<std::pair<double, double>> trackedA) {
  const auto start = Clock::now();
  out->ellipses.clear();
  out->ms = {};
  candidates_.clear();
  arcs_.points.clear();
  arcs_.arcs.clear();
  firstLookInDoubt_ = false;
  if (!detectable(image) || !options_.coarse.enabled) return false;
  const int f = reductionFactor(image.size(), options_.coarse.maxPixels);
  if (!quickLookFits({image.cols / f, image.rows / f})) return false;
  // A tracked ring many pixels across is looked for at its own scale, read sparsely: on a
  // large frame without it, reading the frame was most of the look's cost.
  const int scale = trackedA ? trackedQuickScale(image.size(), 2 * f, trackedA->first) : 2 * f;
  bool stands = false;
  if (scale > 2 * f) {
    // Into storage that only grows: the scale changes as the tracked ring grows.
    viewInto(&sampledStorage_, {image.cols / scale, image.rows / scale}, CV_8UC1, &sampled_);
    sampleToGray(image, scale, &sampled_);
    const double sampleMs = msSince(start);
    stands = quickLookAt(image, sampled_, scale, out, trackedA);  // its detection starts the times
    out->ms.edges += sampleMs;
  } else {
    const cv::Mat& frame = reducedFrame(image, f);
    const double resizeMs = msSince(start);
    stands = quickLook(image, frame, f, out, trackedA);
    out->ms.edges += resizeMs;
  }
  out->ellipses.clear();
  if (stands) {
    out->ellipses.push_back(quickRing_);
    arcs_.points = coarseProfile_.arcs.points;
    arcs_.arcs = coarseProfile_.arcs.arcs;
    lastReduction_ = scale;
  }
  out->ms.total = msSince(start);
  return stands;
}

int EllipseDetector::detectReduced(const cv::Mat& image, int f, Detection* out) {
  const auto t = Clock::now();
  // At f 1 there is no reduced frame: the quick look alone, the direct path after it.
  if (f > 1 && !coarseDetector_) {
    DetectorOptions reduced = options_;
    reduced.coarse.enabled = false;
    coarseDetector_ = std::make_unique<EllipseDetector>(reduced);
  }
  const cv::Mat* frame = &reducedFrame(image, f);
  const double resizeMs = msSince(t);
  Detection& result = *out;
  StageTimes quickMs;
  if (quickLookFits(frame->size())) {
    const bool stands = quickLook(image, *frame, f, out);
    result.ms.edges += resizeMs;
    if (stands) return 2 * f;
    quickMs = result.ms;
  } else {
    quickMs.edges = resizeMs;
  }
  if (f == 1) {
    result.ellipses.clear();
    result.ms = quickMs;
    return 1;
  }
  coarseDetector_->detect(reduced_, DetectMode::Ring, out);
  addStageTimes(quickMs, &result.ms);
  return f;
}

bool EllipseDetector::detectCoarse(const cv::Mat& image, Detection* out) {
  if (!options_.coarse.enabled) return false;
  const int f = reductionFactor(image.size(), options_.coarse.maxPixels);
  // A frame small enough for neither a reduction nor a quick look: the direct path alone.
  if (f == 1 && !quickLookFits(image.size())) return false;
  const auto start = Clock::now();
  const int reduction = detectReduced(image, f, out);
  if (reduction == 1) return false;  // the quick look's ring did not stand: the direct path
  const EllipseDetector& used = reduction == f ? *coarseDetector_ : *quickDetector_;
  Detection& result = *out;
  firstLookInDoubt_ = used.firstLookInDoubt();
  candidates_ = used.candidates();
  for (DetectedEllipse& c : candidates_) c.ellipse = scaledUp(c.ellipse, reduction);
  scaleArcs(used.arcs(), reduction, &arcs_);
  if (result.ellipses.empty()) {
    if (!options_.coarse.fullResolutionFallback) {
      lastReduction_ = reduction;
      result.ms.total = msSince(start);
      return true;
    }
    candidates_.clear();  // the direct path at full resolution finds its own
    arcs_.points.clear();
    arcs_.arcs.clear();
    return false;
  }
  const auto refineStart = Clock::now();
  DetectedEllipse& ring = result.ellipses[0];
  bool refitted = true;
  if (reduction == 2 * f) {
    ring = quickRing_;  // refitted when it was confirmed
  } else {
    refitted = refitAtFullResolution(image, reduction, &ring);
  }
  if (refitted) {
    // The evidence of the full-resolution fit: its points, as four arcs, are what is drawn.
    arcs_.points = coarseProfile_.arcs.points;
    arcs_.arcs = coarseProfile_.arcs.arcs;
  }
  result.ms.refine += msSince(refineStart);
  lastReduction_ = reduction;
  result.ms.total = msSince(start);
  return true;
}

}  // namespace dockring
