#include "eval/condition_bins.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>

namespace dockring {

bool isFound(const FrameOutcome& f) {
  return f.truth && f.detection && ellipseIoU(*f.detection, *f.truth) >= 0.8;
}

namespace {

// The label of `value` among ascending `edges` ("<e0", "e0-e1", ..., ">=en").
std::string binLabel(double value, const std::vector<double>& edges, const char* unit) {
  char text[48];
  if (value < edges.front()) {
    std::snprintf(text, sizeof text, "< %g%s", edges.front(), unit);
    return text;
  }
  for (size_t k = 1; k < edges.size(); ++k) {
    if (value < edges[k]) {
      std::snprintf(text, sizeof text, "%g-%g%s", edges[k - 1], edges[k], unit);
      return text;
    }
  }
  std::snprintf(text, sizeof text, ">= %g%s", edges.back(), unit);
  return text;
}

// Where a bin label sorts: "< a" first, "a-b" by a, ">= a" after them, names (conditions,
// "motion") last.
double labelOrder(const std::string& label) {
  if (label.rfind("< ", 0) == 0) return -1.0;
  if (label.rfind(">= ", 0) == 0) return 1e9;
  char* end = nullptr;
  const double value = std::strtod(label.c_str(), &end);
  return end != label.c_str() ? value : 2e9;
}

// Bins in first-seen order within fixed group order, so the table reads the same every run.
class Bins {
 public:
  void add(const std::string& group, const std::string& label, bool hit) {
    const auto key = std::make_pair(group, label);
    auto it = index_.find(key);
    if (it == index_.end()) {
      it = index_.emplace(key, bins_.size()).first;
      bins_.push_back({group, label, 0, 0});
    }
    bins_[it->second].frames += 1;
    bins_[it->second].hits += hit;
  }
  std::vector<BinCount> ordered() const {
    static const char* const kGroups[] = {"condition", "visible", "contrast", "blur",
                                          "radius",    "hard",    "negative"};
    std::vector<BinCount> out;
    for (const char* g : kGroups) {
      std::vector<BinCount> group;
      for (const BinCount& b : bins_) {
        if (b.group == g) group.push_back(b);
      }
      std::sort(group.begin(), group.end(), [](const BinCount& x, const BinCount& y) {
        return std::make_pair(labelOrder(x.label), x.label) <
               std::make_pair(labelOrder(y.label), y.label);
      });
      out.insert(out.end(), group.begin(), group.end());
    }
    return out;
  }

 private:
  std::map<std::pair<std::string, std::string>, size_t> index_;
  std::vector<BinCount> bins_;
};

}  // namespace

std::vector<BinCount> binOutcomes(const std::vector<TruthRecord>& truth,
                                  const std::vector<FrameOutcome>& frames) {
  Bins bins;
  for (size_t i = 0; i < truth.size() && i < frames.size(); ++i) {
    const TruthRecord& r = truth[i];
    const FrameOutcome& f = frames[i];
    if (!r.ellipse) {
      if (!r.negative.empty()) bins.add("negative", r.negative, f.detection.has_value());
      continue;
    }
    const bool found = isFound(f);
    if (!r.condition.empty()) bins.add("condition", r.condition, found);
    if (r.visibleShare) {
      bins.add("visible", binLabel(100 * *r.visibleShare, {50, 75, 90, 99.5}, " %"), found);
    }
    if (r.contrast) bins.add("contrast", binLabel(*r.contrast, {20, 40, 80}, " grey"), found);
    if (r.blurSigma) {
      const bool motion = r.motionPx && *r.motionPx > 1;
      bins.add("blur", motion ? "motion" : binLabel(*r.blurSigma, {0.5, 1.5, 2.5}, " px"), found);
    }
    bins.add("radius", binLabel(r.ellipse->a, {12, 25, 60, 150}, " px"), found);
    if (r.visibleShare && r.contrast && *r.visibleShare >= 0.75 && *r.contrast >= 20) {
      bins.add("hard", "visible >= 75 %, contrast >= 20", found);
    }
  }
  return bins.ordered();
}

std::string formatBins(const std::vector<BinCount>& bins) {
  std::ostringstream out;
  out << "| group | bin | frames | found / false alarms | rate |\n|---|---|---|---|---|\n";
  char rate[16];
  for (const BinCount& b : bins) {
    std::snprintf(rate, sizeof rate, "%.1f %%", 100 * b.rate());
    out << "| " << b.group << " | " << b.label << " | " << b.frames << " | " << b.hits << " | "
        << rate << " |\n";
  }
  return out.str();
}

nlohmann::ordered_json binsToJson(const std::vector<BinCount>& bins) {
  nlohmann::ordered_json j = nlohmann::ordered_json::array();
  for (const BinCount& b : bins) {
    j.push_back({{"group", b.group},
                 {"bin", b.label},
                 {"frames", b.frames},
                 {b.group == "negative" ? "false_alarms" : "found", b.hits},
                 {"rate", b.rate()}});
  }
  return j;
}

}  // namespace dockring
