#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "eval/plot_file.h"
#include "eval/sequence_metrics.h"

namespace dockring {

namespace {

const cv::Scalar kInk(40, 40, 40), kGrid(215, 215, 215), kBar(200, 140, 40), kLine(40, 40, 200);

void label(cv::Mat& img, const std::string& text, cv::Point at, double scale = 0.45) {
  cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, kInk, 1, cv::LINE_AA);
}

// Found rate per size bin (true minor axis 2b in pixels, doubling bins from 8 px).
void drawFoundBySize(const std::vector<FrameOutcome>& frames, cv::Mat& img, cv::Rect area) {
  const int bins = 8;
  std::vector<int> total(bins, 0), found(bins, 0);
  for (const auto& f : frames) {
    if (!f.truth) continue;
    const double size = 2 * std::min(f.truth->a, f.truth->b);
    const int bin = std::clamp(static_cast<int>(std::floor(std::log2(size / 8.0))), 0, bins - 1);
    ++total[bin];
    if (f.detection && ellipseIoU(*f.detection, *f.truth) >= 0.8) ++found[bin];
  }
  label(img, "found rate by true ring size (minor axis, px)", {area.x, area.y - 8}, 0.55);
  for (int k = 0; k <= 4; ++k) {
    const int y = area.y + area.height - k * area.height / 4;
    cv::line(img, {area.x, y}, {area.x + area.width, y}, kGrid);
    label(img, std::to_string(25 * k) + "%", {area.x - 45, y + 4});
  }
  const int w = area.width / bins;
  for (int b = 0; b < bins; ++b) {
    const int x = area.x + b * w;
    char name[32];
    std::snprintf(name, sizeof name, "%d-%d", 8 << b, 16 << b);
    label(img, name, {x + 4, area.y + area.height + 18}, 0.4);
    if (total[b] == 0) continue;
    const double rate = double(found[b]) / total[b];
    const int h = static_cast<int>(rate * area.height);
    cv::rectangle(img, {x + 6, area.y + area.height - h}, {x + w - 6, area.y + area.height}, kBar,
                  cv::FILLED);
    label(img, "n=" + std::to_string(total[b]), {x + 6, area.y + area.height - h - 6}, 0.38);
  }
}

// Centre error of each found frame along the sequence (missed frames marked below the axis).
void drawCentreErrors(const std::vector<FrameOutcome>& frames, cv::Mat& img, cv::Rect area) {
  std::vector<double> err(frames.size(), -1.0);
  double maxErr = 1.0;
  for (size_t i = 0; i < frames.size(); ++i) {
    const auto& f = frames[i];
    if (f.truth && f.detection && ellipseIoU(*f.detection, *f.truth) >= 0.8) {
      err[i] = ellipseErrors(*f.detection, *f.truth).centre;
      maxErr = std::max(maxErr, err[i]);
    }
  }
  maxErr = std::ceil(maxErr);
  label(img, "centre error per frame (px); red ticks: ring present but not found",
        {area.x, area.y - 8}, 0.55);
  for (int k = 0; k <= 4; ++k) {
    const int y = area.y + area.height - k * area.height / 4;
    cv::line(img, {area.x, y}, {area.x + area.width, y}, kGrid);
    char v[16];
    std::snprintf(v, sizeof v, "%.2f", maxErr * k / 4);
    label(img, v, {area.x - 45, y + 4});
  }
  const double dx = frames.size() > 1 ? double(area.width) / (frames.size() - 1) : 0.0;
  cv::Point prev(-1, -1);
  for (size_t i = 0; i < frames.size(); ++i) {
    const int x = area.x + static_cast<int>(i * dx);
    if (err[i] < 0) {
      if (frames[i].truth) {
        cv::line(img, {x, area.y + area.height + 4}, {x, area.y + area.height + 12},
                 cv::Scalar(0, 0, 220));
      }
      prev = {-1, -1};
      continue;
    }
    const cv::Point p(x, area.y + area.height - static_cast<int>(err[i] / maxErr * area.height));
    if (prev.x >= 0) cv::line(img, prev, p, kLine, 1, cv::LINE_AA);
    cv::circle(img, p, 2, kLine, cv::FILLED, cv::LINE_AA);
    prev = p;
  }
  label(img, "frame 0", {area.x, area.y + area.height + 28}, 0.4);
  label(img, "frame " + std::to_string(frames.empty() ? 0 : frames.size() - 1),
        {area.x + area.width - 70, area.y + area.height + 28}, 0.4);
}

}  // namespace

bool plotSequence(const std::vector<FrameOutcome>& frames, const std::string& path,
                  std::string* error) {
  cv::Mat img(760, 900, CV_8UC3, cv::Scalar(255, 255, 255));
  drawFoundBySize(frames, img, cv::Rect(70, 50, 800, 280));
  drawCentreErrors(frames, img, cv::Rect(70, 430, 800, 270));
  return writePlotImage(img, path, error);
}

}  // namespace dockring
