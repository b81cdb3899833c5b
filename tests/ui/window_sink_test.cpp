// The window sink end to end: dockring run with --sink window on an X display (Xvfb started
// here when none is set), checked by screenshot (ImageMagick import) and driven by keys
// (xdotool). The panel's own test is window_panel_test.cpp.
#include "ui/window_sink.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include <catch2/catch.hpp>
#include <opencv2/imgcodecs.hpp>

#include "synth/synth_sequence.h"
#include "tests/child_process.h"
#include "tests/scratch_dir.h"
#include "tests/ui/x_display.h"

namespace dockring {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

using test::lineCount;
using test::Screenshot;
using test::TestDisplay;

namespace {

const fs::path kDir = dockring::test::scratchDir() / "dockring_window_test";

bool isGreen(const cv::Vec3b& p) {
  return p[1] > 180 && p[0] < 110 && p[2] < 110;
}

// Shares of points sampled on `e` (frame coordinates, letterboxed into the window) with green
// within 2 px, and of green pixels of the screen that lie away from the ellipse's box.
std::pair<double, int> greenAlong(const Screenshot& s, const Ellipse& e, cv::Size frame) {
  const double scale =
      std::min(double(s.window.width) / frame.width, double(s.window.height) / frame.height);
  const cv::Point2d origin(s.window.x + (s.window.width - frame.width * scale) / 2,
                           s.window.y + (s.window.height - frame.height * scale) / 2);
  int hits = 0;
  const int samples = 90;
  for (int k = 0; k < samples; ++k) {
    const double t = 2 * M_PI * k / samples;
    const double x =
        e.x + e.a * std::cos(t) * std::cos(e.angleRad) - e.b * std::sin(t) * std::sin(e.angleRad);
    const double y =
        e.y + e.a * std::cos(t) * std::sin(e.angleRad) + e.b * std::sin(t) * std::cos(e.angleRad);
    const cv::Point c(cvRound(origin.x + x * scale), cvRound(origin.y + y * scale));
    bool found = false;
    for (int dy = -2; dy <= 2 && !found; ++dy) {
      for (int dx = -2; dx <= 2 && !found; ++dx) {
        const cv::Point p = c + cv::Point(dx, dy);
        found = p.inside(cv::Rect(0, 0, s.image.cols, s.image.rows)) &&
                isGreen(s.image.at<cv::Vec3b>(p));
      }
    }
    hits += found;
  }
  // Quarter IV's arc is drawn in green too, 2-3 frame pixels outside the fit.
  const double r = std::max(e.a, e.b) * (scale + 0.05) + 8;
  const cv::Point2d centre(origin.x + e.x * scale, origin.y + e.y * scale);
  int elsewhere = 0;
  for (int y = 0; y < s.image.rows; ++y) {
    for (int x = 0; x < s.image.cols; ++x) {
      if (std::hypot(x - centre.x, y - centre.y) > r && isGreen(s.image.at<cv::Vec3b>(y, x)))
        ++elsewhere;
    }
  }
  return {double(hits) / samples, elsewhere};
}

}  // namespace

TEST_CASE("the window shows the frame with its ellipse, and the keys act", "[window]") {
  TestDisplay display;
  fs::remove_all(kDir);
  // One approach frame with a large ring, shown over and over.
  const Ellipse truth = test::writeStillFrames(kDir / "frames", 400);
  const fs::path detections = kDir / "window.jsonl";
  test::ChildProcess run({DOCKRING_BINARY, "run", "--quiet", "--no-hud", "--source",
                          "images:" + (kDir / "frames").string(), "--realtime", "--fps", "15",
                          "--sink", "window", "--no-panel", "--detections", detections.string()},
                         (kDir / "run.out").string(), (kDir / "run.err").string(),
                         {"DISPLAY=" + display.name()});
  REQUIRE(run.started());
  REQUIRE(test::waitForLines(detections, 5));

  const Screenshot shown = test::screenshot(display.name(), kDir / "shot.png");
  REQUIRE(!shown.image.empty());
  REQUIRE(shown.window.area() > 0);
  const auto [along, elsewhere] = greenAlong(shown, truth, {640, 480});
  CHECK(along > 0.9);
  CHECK(elsewhere == 0);

  test::sendKey(display.name(), "space");  // pause: no more frames processed
  const int paused = lineCount(detections);
  std::this_thread::sleep_for(1s);
  CHECK(lineCount(detections) == paused);
  test::sendKey(display.name(), "period");  // step: exactly one
  CHECK(lineCount(detections) == paused + 1);
  test::sendKey(display.name(), "o");  // overlay off, redrawn while paused
  CHECK(greenAlong(test::screenshot(display.name(), kDir / "shot.png"), truth, {640, 480}).first <
        0.1);
  test::sendKey(display.name(), "o");
  CHECK(greenAlong(test::screenshot(display.name(), kDir / "shot.png"), truth, {640, 480}).first >
        0.9);
  test::sendKey(display.name(), "space");  // resume
  std::this_thread::sleep_for(500ms);
  CHECK(lineCount(detections) > paused + 2);
  test::sendKey(display.name(), "q");
  CHECK(run.wait(5s) == 0);
}

TEST_CASE("without a display the window sink says so", "[window]") {
  const char* saved = std::getenv("DISPLAY");
  const std::string keep = saved ? saved : "";
  unsetenv("DISPLAY");
  std::string error;
  CHECK_FALSE(WindowSink::open(WindowOptions(), &error));
  CHECK(error.find("no display (DISPLAY is not set)") == 0);
  if (!keep.empty()) setenv("DISPLAY", keep.c_str(), 1);
}

}  // namespace dockring
