// The window sink end to end: dockring run with --sink window on an X display (Xvfb started
// here when none is set), checked by screenshot (ImageMagick import) and driven by keys
// (xdotool).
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

namespace dockring {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace {

const fs::path kDir = dockring::test::scratchDir() / "dockring_window_test";

std::string capture(const std::string& cmd) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  std::string out;
  char buffer[256];
  while (pipe && fgets(buffer, sizeof buffer, pipe.get())) out += buffer;
  return out;
}

int lineCount(const fs::path& p) {
  std::ifstream in(p);
  int n = 0;
  std::string line;
  while (std::getline(in, line)) ++n;
  return n;
}

// An X display for the test: $DISPLAY, else a private Xvfb.
class TestDisplay {
 public:
  TestDisplay() {
    if (const char* d = std::getenv("DISPLAY"); d != nullptr && *d != '\0') {
      name_ = d;
      return;
    }
    const int number = 90 + getpid() % 100;
    name_ = ":" + std::to_string(number);
    xvfb_ = std::make_unique<test::ChildProcess>(
        std::vector<std::string>{"Xvfb", name_, "-screen", "0", "1280x800x24", "-nolisten", "tcp"},
        "/dev/null", "/dev/null");
    const std::string socket = "/tmp/.X11-unix/X" + std::to_string(number);
    for (int i = 0; i < 100 && !fs::exists(socket); ++i) std::this_thread::sleep_for(50ms);
    std::this_thread::sleep_for(200ms);
  }
  const std::string& name() const { return name_; }

 private:
  std::string name_;
  std::unique_ptr<test::ChildProcess> xvfb_;
};

// The screen and where the dockring window lies on it.
struct Screenshot {
  cv::Mat image;
  cv::Rect window;
};

Screenshot screenshot(const std::string& display) {
  Screenshot s;
  const std::string geometry = capture(
      "DISPLAY=" + display + " xdotool search --name '^dockring' getwindowgeometry 2>/dev/null");
  // xdotool prints "  Position: X,Y (screen: 0)" and "  Geometry: WxH".
  const size_t position = geometry.find("Position: "), size = geometry.find("Geometry: ");
  if (position != std::string::npos)
    std::sscanf(geometry.c_str() + position, "Position: %d,%d", &s.window.x, &s.window.y);
  if (size != std::string::npos)
    std::sscanf(geometry.c_str() + size, "Geometry: %dx%d", &s.window.width, &s.window.height);
  const std::string path = (kDir / "shot.png").string();
  std::system(("import -display " + display + " -window root " + path + " 2>/dev/null").c_str());
  s.image = cv::imread(path);
  return s;
}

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
  const double r = std::max(e.a, e.b) * scale + 6;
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

void key(const std::string& display, const std::string& name) {
  std::system(
      ("DISPLAY=" + display + " xdotool search --name '^dockring' key " + name + " 2>/dev/null")
          .c_str());
  std::this_thread::sleep_for(400ms);
}

}  // namespace

TEST_CASE("the window shows the frame with its ellipse, and the keys act", "[window]") {
  TestDisplay display;
  fs::remove_all(kDir);
  fs::create_directories(kDir / "frames");
  // One approach frame with a large ring, shown over and over.
  ApproachOptions o;
  o.width = 640;
  o.height = 480;
  const SynthFrame f = SynthSequence(o).frame(200);
  REQUIRE(f.truth);
  for (int i = 0; i < 400; ++i)
    cv::imwrite((kDir / "frames" / cv::format("%04d.png", i)).string(), f.image);
  const fs::path detections = kDir / "window.jsonl";
  test::ChildProcess run({DOCKRING_BINARY, "run", "--quiet", "--no-hud", "--source",
                          "images:" + (kDir / "frames").string(), "--realtime", "--fps", "15",
                          "--sink", "window", "--detections", detections.string()},
                         (kDir / "run.out").string(), (kDir / "run.err").string(),
                         {"DISPLAY=" + display.name()});
  REQUIRE(run.started());
  for (int i = 0; i < 100 && lineCount(detections) < 5; ++i) std::this_thread::sleep_for(100ms);
  REQUIRE(lineCount(detections) >= 5);

  const Screenshot shown = screenshot(display.name());
  REQUIRE(!shown.image.empty());
  REQUIRE(shown.window.area() > 0);
  const auto [along, elsewhere] = greenAlong(shown, *f.truth, {640, 480});
  CHECK(along > 0.9);
  CHECK(elsewhere == 0);

  key(display.name(), "space");  // pause: no more frames processed
  const int paused = lineCount(detections);
  std::this_thread::sleep_for(1s);
  CHECK(lineCount(detections) == paused);
  key(display.name(), "period");  // step: exactly one
  CHECK(lineCount(detections) == paused + 1);
  key(display.name(), "o");  // overlay off, redrawn while paused
  CHECK(greenAlong(screenshot(display.name()), *f.truth, {640, 480}).first < 0.1);
  key(display.name(), "o");
  CHECK(greenAlong(screenshot(display.name()), *f.truth, {640, 480}).first > 0.9);
  key(display.name(), "space");  // resume
  std::this_thread::sleep_for(500ms);
  CHECK(lineCount(detections) > paused + 2);
  key(display.name(), "q");
  CHECK(run.wait(5s) == 0);
}

TEST_CASE("without a display the window sink says so", "[window]") {
  const char* saved = std::getenv("DISPLAY");
  const std::string keep = saved ? saved : "";
  unsetenv("DISPLAY");
  std::string error;
  CHECK_FALSE(WindowSink::open("dockring", 30, &error));
  CHECK(error.find("no display (DISPLAY is not set)") == 0);
  if (!keep.empty()) setenv("DISPLAY", keep.c_str(), 1);
}

}  // namespace dockring
