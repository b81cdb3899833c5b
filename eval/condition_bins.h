// The hard yardstick's results per condition and per bin of visible share, contrast, blur and
// ring size (ring frames), and the false alarms per kind of distractor (ring-free frames).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/dataset.h"
#include "eval/sequence_metrics.h"

namespace dockring {

struct BinCount {
  std::string group;  // "condition", "visible", "contrast", "blur", "radius" or "negative"
  std::string label;  // the bin, e.g. "75-90 %"
  int frames = 0;     // frames in the bin
  int hits = 0;       // ring frames: found (IoU >= 0.8); ring-free frames: false alarms

  double rate() const { return frames ? double(hits) / frames : 0.0; }
};

// Counts `frames` (the outcomes of `truth`'s lines, in the same order) into the bins. Lines
// without the yardstick's fields count in no bin but "radius". Empty groups are left out.
std::vector<BinCount> binOutcomes(const std::vector<TruthRecord>& truth,
                                  const std::vector<FrameOutcome>& frames);

// A markdown table: group, bin, frames, found (or false alarms), rate.
std::string formatBins(const std::vector<BinCount>& bins);

nlohmann::ordered_json binsToJson(const std::vector<BinCount>& bins);

// Writes the bins as a bar chart (PNG); false with `error` set when it cannot be written.
bool plotBins(const std::vector<BinCount>& bins, const std::string& path, std::string* error);

// True when the detection is the truth (IoU >= 0.8): the one found criterion of eval.
bool isFound(const FrameOutcome& f);

}  // namespace dockring
