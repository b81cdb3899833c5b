#include "detector/detector.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

namespace dockring {

namespace {
using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}
}  // namespace

std::string DetectorOptions::Check() const {
  for (const std::string& problem : {edges.Check(), arcs.Check(), grouping.Check(), fit.Check(),
                                     validation.Check(), selection.Check(), refinement.Check()}) {
    if (!problem.empty()) return problem;
  }
  return "";
}

EllipseDetector::EllipseDetector(const DetectorOptions& options) : options_(options) {
  const std::string problem = options_.Check();
  if (!problem.empty()) throw std::invalid_argument(problem);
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
  if (image.empty() || image.rows < 8 || image.cols < 8) return;
  if (const std::string reason = oversizeReason(image.size()); !reason.empty()) {
    throw std::length_error("frame too large (" + reason + ")");
  }
  mode_ = mode;

  auto t = Clock::now();
  detectEdges(image, options_.edges, &edges_);
  result.ms.edges = msSince(t);

  t = Clock::now();
  ArcOptions arcOptions = options_.arcs;
  arcOptions.keepBrightInside = arcOptions.keepBrightInside && mode == DetectMode::All;
  extractArcs(edges_, arcOptions, &arcs_);
  result.ms.arcs = msSince(t);

  t = Clock::now();
  findTriplets(arcs_, options_.grouping, &groupingScratch_, &triplets_);
  result.ms.grouping = msSince(t);

  evaluateCandidates(&result.ms);

  t = Clock::now();
  keepDistinct(options_.selection, &candidates_, &polygonScratch_);
  if (mode == DetectMode::Ring) {
    const int ring = chooseRing(candidates_, options_.selection);
    if (ring >= 0) result.ellipses.push_back(candidates_[ring]);
  } else {
    for (const auto& c : candidates_) {
      if (c.support >= options_.selection.minSupportAll) result.ellipses.push_back(c);
    }
  }
  result.ms.validate += msSince(t);

  t = Clock::now();
  for (auto& e : result.ellipses) {
    refineEllipse(edges_, options_.validation, options_.refinement, &refinePoints_, &e);
  }
  result.ms.refine = msSince(t);
  result.ms.total = msSince(start);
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
  if (!fitted || e.b < fo.minSemiAxis || e.b < fo.minAxisRatio * e.a ||
      e.a > fo.maxSemiAxisPerDiagonal * diagonal) {
    return false;
  }
  t = Clock::now();
  DetectedEllipse c;
  c.ellipse = e;
  c.polarity = arcs_.arcs[ids[0]].polarity;
  c.arcScore = arcScore(arcs_.points, ranges_, e, options_.validation.inlierDistance);
  bool accepted = false;
  if (c.arcScore > options_.validation.minArcScore) {
    const double minSupport = count == 2                  ? options_.validation.minSupportTwoArcs
                              : mode_ == DetectMode::Ring ? options_.selection.minSupportRing
                                                          : options_.selection.minSupportAll;
    const PerimeterSupport s =
        perimeterSupport(edges_, e, c.polarity, options_.validation, minSupport);
    if (s.insideShare >= options_.validation.minInsideShare && s.support >= minSupport) {
      c.support = s.support;
      c.tightSupport = s.tightSupport;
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
  // Two-arc groups reach ellipses that occlusion or small size left with fewer quarters.
  int budget = options_.grouping.maxPairFits;
  for (const auto& pairs : groupingScratch_.pairs) {
    for (const ArcPair& p : pairs) {
      if (budget-- <= 0) return;
      // Both arcs already in one accepted candidate: the pair would refit that ellipse.
      if (inOneCandidate(p.first, p.second)) continue;
      const int ids[2] = {p.first, p.second};
      evaluateGroup(ids, 2, ms);
    }
  }
}

}  // namespace dockring
