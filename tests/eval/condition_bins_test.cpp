#include <catch2/catch.hpp>

#include <filesystem>

#include <opencv2/imgcodecs.hpp>

#include "eval/condition_bins.h"
#include "tests/scratch_dir.h"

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

TEST_CASE("bins sort by their numbers and plot as bars, false alarms in red") {
  std::vector<dockring::TruthRecord> truth(3);
  std::vector<dockring::FrameOutcome> frames(3);
  const double contrasts[2] = {90, 12};
  for (int i = 0; i < 2; ++i) {
    truth[i].ellipse = dockring::Ellipse{100, 100, 30, 20, 0.2};
    truth[i].contrast = contrasts[i];
    frames[i].truth = truth[i].ellipse;
    frames[i].detection = truth[i].ellipse;
  }
  truth[2].negative = "crescent";
  frames[2].detection = dockring::Ellipse{50, 50, 10, 10, 0};
  const auto bins = dockring::binOutcomes(truth, frames);
  std::vector<std::string> contrast;
  for (const auto& b : bins) {
    if (b.group == "contrast") contrast.push_back(b.label);
  }
  CHECK(contrast == std::vector<std::string>{"< 20 grey", ">= 80 grey"});

  const auto path = dockring::test::scratchDir() / "dockring_bins_plot_test.png";
  std::string error;
  REQUIRE(dockring::plotBins(bins, path.string(), &error));
  const cv::Mat img = cv::imread(path.string());
  std::filesystem::remove(path);
  REQUIRE(!img.empty());
  int red = 0;
  for (int y = 0; y < img.rows; ++y) {
    for (int x = 0; x < img.cols; ++x) {
      const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
      red += p[2] > 180 && p[0] < 80 && p[1] < 80;
    }
  }
  CHECK(red > 100);  // the crescent's 100 % false-alarm bar
  CHECK_FALSE(dockring::plotBins(bins, "/no/such/dir/plot.png", &error));
  CHECK(error.find("/no/such/dir/plot.png") != std::string::npos);
}
