// plotBins: the yardstick's bins as horizontal bars, found rate (ring frames) or false-alarm
// rate (ring-free frames), one row a bin, grouped.
#include <cstdio>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "eval/condition_bins.h"
#include "eval/plot_file.h"

namespace dockring {

namespace {

const cv::Scalar kInk(40, 40, 40), kGrid(215, 215, 215), kFound(200, 140, 40), kFalse(40, 40, 210);

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale = 0.42) {
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, kInk, 1, cv::LINE_AA);
}

}  // namespace

bool plotBins(const std::vector<BinCount>& bins, const std::string& path, std::string* error) {
  constexpr int kRow = 20, kTop = 50, kLeft = 330, kWidth = 520;
  int groups = 0;
  for (size_t i = 0; i < bins.size(); ++i) groups += i == 0 || bins[i].group != bins[i - 1].group;
  cv::Mat img(kTop + kRow * static_cast<int>(bins.size()) + 12 * groups + 40, kLeft + kWidth + 40,
              CV_8UC3, cv::Scalar(255, 255, 255));
  text(img, "found rate per bin (blue); ring-free frames: false-alarm rate (red)", {20, 24}, 0.5);
  const int bottom = img.rows - 30;
  for (int k = 0; k <= 4; ++k) {
    const int x = kLeft + k * kWidth / 4;
    cv::line(img, {x, kTop - 8}, {x, bottom}, kGrid);
    text(img, std::to_string(25 * k) + "%", {x - 12, bottom + 18});
  }
  int y = kTop;
  for (size_t i = 0; i < bins.size(); ++i) {
    const BinCount& b = bins[i];
    if (i > 0 && b.group != bins[i - 1].group) y += 12;
    char name[96];
    std::snprintf(name, sizeof name, "%s: %s (%d)", b.group.c_str(), b.label.c_str(), b.frames);
    text(img, name, {20, y + 14});
    const int w = static_cast<int>(b.rate() * kWidth);
    cv::rectangle(img, {kLeft, y + 3}, {kLeft + w, y + kRow - 3},
                  b.group == "negative" ? kFalse : kFound, cv::FILLED);
    y += kRow;
  }
  return writePlotImage(img, path, error);
}

bool writePlotImage(const cv::Mat& image, const std::string& path, std::string* error) {
  bool ok = false;
  try {
    ok = cv::imwrite(path, image);
  } catch (const cv::Exception& e) {
    *error = path + ": " + e.msg;
    return false;
  }
  if (!ok) *error = path + ": cannot write the plot";
  return ok;
}

}  // namespace dockring
