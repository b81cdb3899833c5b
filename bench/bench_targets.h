// The performance targets of issue 6, checked against a bench run's summaries: each with its
// measured figure, its baseline from the same run, and whether it is met.
#pragma once

#include <string>
#include <vector>

#include "bench/stage_bench.h"

namespace dockring {

struct TargetCheck {
  std::string name;     // "480x360: mean total <= 1.5x cv::Canny"
  double measured = 0;  // the ratio measured
  double limit = 0;     // the ratio asked for
  bool atMost = true;   // measured must be <= limit (else >= limit)
  bool met = false;
  std::string unit = "x";  // of measured: a ratio, or " points" of found rate
};

// Ring mode: per size, mean total <= 1.5x mean Canny, p95 total <= 3x p95 Canny, EDCircles
// mean >= 3x detector mean; with tracking times, full / tracked >= 3x and, where the truth is
// known, the tracker's found rate at least the full frame's less 1 point. All mode: EDCircles mean
// >= 1.5x detector mean. Quantities missing from the run (EDCircles not built) are skipped.
std::vector<TargetCheck> checkTargets(const std::vector<SizeSummary>& summary, DetectMode mode);

// A markdown list of the checks: "- [met] 480x360: mean total <= 1.5x cv::Canny: 1.32x".
std::string targetsMarkdown(const std::vector<TargetCheck>& checks);

}  // namespace dockring
