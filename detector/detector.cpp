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
                                     validation.Check(), selection.Check(),
                                     refinement.Check()}) {
    if (!problem.empty()) return problem;
  }
  return "";
}

EllipseDetector::EllipseDetector(const DetectorOptions& options) : options_(options) {
  const std::string problem = options_.Check();
  if (!problem.empty()) throw std::invalid_argument(problem);
}

Detection EllipseDetector::detect(const cv::Mat& image, DetectMode mode) {
  Detection result;
  const auto start = Clock::now();
  arcs_.points.clear();
  arcs_.arcs.clear();
  candidates_.clear();
  if (image.empty() || image.rows < 8 || image.cols < 8) return result;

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

  evaluateTriplets(&result.ms);

  t = Clock::now();
  keepDistinct(options_.selection, &candidates_);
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
  return result;
}

void EllipseDetector::evaluateTriplets(StageTimes* ms) {
  const double diagonal = std::hypot(edges_.edges.cols, edges_.edges.rows);
  const FitOptions& fo = options_.fit;
  for (const ArcTriplet& triplet : triplets_) {
    auto t = Clock::now();
    ranges_.clear();
    for (int id : triplet.arcs) ranges_.push_back({arcs_.arcs[id].begin, arcs_.arcs[id].end});
    Ellipse e;
    const bool fitted = fitEllipseDirect(arcs_.points, ranges_, &e);
    ms->fit += msSince(t);
    if (!fitted || e.b < fo.minSemiAxis || e.b < fo.minAxisRatio * e.a ||
        e.a > fo.maxSemiAxisPerDiagonal * diagonal) {
      continue;
    }
    t = Clock::now();
    DetectedEllipse c;
    c.ellipse = e;
    c.polarity = arcs_.arcs[triplet.arcs[0]].polarity;
    c.arcScore = arcScore(arcs_.points, ranges_, e, options_.validation.inlierDistance);
    if (c.arcScore > options_.validation.minArcScore) {
      const PerimeterSupport s = perimeterSupport(edges_, e, c.polarity, options_.validation);
      if (s.insideShare >= options_.validation.minInsideShare) {
        c.support = s.support;
        c.quality = c.arcScore * c.support;
        for (int k = 0; k < 3; ++k) c.arcs[k] = triplet.arcs[k];
        c.arcCount = 3;
        candidates_.push_back(c);
      }
    }
    ms->validate += msSince(t);
  }
}

}  // namespace dockring
