#include <catch2/catch.hpp>

#include "eval/condition_bins.h"

namespace {
const dockring::BinCount* find(const std::vector<dockring::BinCount>& bins, const std::string& g,
                               const std::string& label) {
  for (const auto& b : bins) {
    if (b.group == g && b.label == label) return &b;
  }
  return nullptr;
}
}  // namespace

TEST_CASE("outcomes are counted per condition, bin and distractor") {
  const dockring::Ellipse ring{100, 100, 30, 20, 0.2};
  std::vector<dockring::TruthRecord> truth(4);
  truth[0].ellipse = ring;
  truth[0].condition = "bar";
  truth[0].visibleShare = 0.6;
  truth[0].contrast = 50;
  truth[0].blurSigma = 0;
  truth[1].ellipse = ring;
  truth[1].condition = "low_contrast";
  truth[1].visibleShare = 1.0;
  truth[1].contrast = 12;
  truth[1].blurSigma = 2.0;
  truth[2].ellipse = ring;
  truth[2].condition = "clean";
  truth[2].visibleShare = 1.0;
  truth[2].contrast = 90;
  truth[2].blurSigma = 0;
  truth[3].negative = "crescent";
  std::vector<dockring::FrameOutcome> frames(4);
  for (int i = 0; i < 4; ++i) frames[i].truth = truth[i].ellipse;
  frames[0].detection = ring;                                    // found
  frames[1].detection = dockring::Ellipse{160, 100, 30, 20, 0};  // wrong: not found
  frames[2].detection = ring;
  frames[3].detection = ring;  // a false alarm
  const auto bins = dockring::binOutcomes(truth, frames);

  REQUIRE(find(bins, "condition", "bar"));
  CHECK(find(bins, "condition", "bar")->hits == 1);
  CHECK(find(bins, "condition", "low_contrast")->hits == 0);
  CHECK(find(bins, "visible", "50-75 %")->frames == 1);
  CHECK(find(bins, "visible", ">= 99.5 %")->frames == 2);
  CHECK(find(bins, "visible", ">= 99.5 %")->hits == 1);
  CHECK(find(bins, "contrast", "< 20 grey")->hits == 0);
  CHECK(find(bins, "blur", "1.5-2.5 px")->frames == 1);
  CHECK(find(bins, "radius", "25-60 px")->frames == 3);
  // Only the clean frame is both 75 % visible and 20 grey levels of contrast.
  CHECK(find(bins, "hard", "visible >= 75 %, contrast >= 20")->frames == 1);
  CHECK(find(bins, "negative", "crescent")->hits == 1);
  CHECK(dockring::formatBins(bins).find("| negative | crescent | 1 | 1 | 100.0 % |") !=
        std::string::npos);
}
