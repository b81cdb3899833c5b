#include "bench/bench_targets.h"

#include <cstdio>

namespace dockring {

namespace {

std::string sizeName(const SizeSummary& s) {
  return s.size.area() == 0 ? "all sizes"
                            : std::to_string(s.size.width) + "x" + std::to_string(s.size.height);
}

void add(std::vector<TargetCheck>* checks, std::string name, double measured, double limit,
         bool atMost) {
  checks->push_back(
      {std::move(name), measured, limit, atMost, atMost ? measured <= limit : measured >= limit});
}

}  // namespace

std::vector<TargetCheck> checkTargets(const std::vector<SizeSummary>& summary, DetectMode mode) {
  std::vector<TargetCheck> checks;
  for (const SizeSummary& s : summary) {
    const std::string size = sizeName(s);
    const double total = s.mean.at("total");
    const bool haveEd = s.mean.count("edcircles") > 0;
    if (mode == DetectMode::All) {
      if (haveEd)
        add(&checks, size + ": EDCircles / detector >= 1.5x", s.mean.at("edcircles") / total, 1.5,
            false);
      continue;
    }
    const double canny = s.mean.at("canny");
    add(&checks, size + ": mean total <= 1.5x cv::Canny", total / canny, 1.5, true);
    const double cannyP95 = s.p95.count("canny") ? s.p95.at("canny") : canny;
    add(&checks, size + ": p95 total <= 3x p95 cv::Canny", s.p95.at("total") / cannyP95, 3.0, true);
    if (haveEd)
      add(&checks, size + ": EDCircles / detector >= 3x", s.mean.at("edcircles") / total, 3.0,
          false);
    if (s.mean.count("tracked")) {
      add(&checks, size + ": full-frame / tracking >= 3x", total / s.mean.at("tracked"), 3.0,
          false);
      if (s.full.positives > 0) {
        add(&checks, size + ": tracking's found rate within 1 point of the full frame's",
            s.tracked.rate() - s.full.rate(), -1.0, false);
        checks.back().unit = " points";
      }
    }
  }
  return checks;
}

std::string targetsMarkdown(const std::vector<TargetCheck>& checks) {
  std::string md = "\n### Targets (issue 6)\n\n";
  char line[200];
  for (const TargetCheck& c : checks) {
    std::snprintf(line, sizeof line, c.unit == "x" ? "- [%s] %s: %.2f%s\n" : "- [%s] %s: %+.1f%s\n",
                  c.met ? "met" : "NOT met", c.name.c_str(), c.measured, c.unit.c_str());
    md += line;
  }
  return md;
}

}  // namespace dockring
