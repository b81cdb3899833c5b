// The window's panel end to end: dockring run with --sink window under Xvfb, the panel read
// back from screenshots (the lamp's colour; the ring's values by OCR, tesseract) and driven by
// clicks and typing (xdotool) at the places the run's widget map gives.
#include <cmath>
#include <filesystem>
#include <map>
#include <regex>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "synth/synth_sequence.h"
#include "tests/child_process.h"
#include "tests/ffprobe.h"
#include "tests/file_text.h"
#include "tests/json_lines.h"
#include "tests/scratch_dir.h"
#include "tests/ui/x_display.h"

namespace dockring {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using test::commandOutput;
using test::lineCount;

namespace {

const fs::path kDir = dockring::test::scratchDir() / "dockring_window_panel_test";

using WidgetMap = std::map<std::string, cv::Rect>;

// The run's widget map: "NAME X Y W H" lines.
WidgetMap readWidgets(const fs::path& path) {
  WidgetMap map;
  std::ifstream in(path);
  std::string name;
  float x, y, w, h;
  while (in >> name >> x >> y >> w >> h)
    map[name] = cv::Rect(cvRound(x), cvRound(y), cvRound(w), cvRound(h));
  return map;
}

// The window's top-left corner on the screen.
cv::Point windowOrigin(const std::string& display) {
  const std::string geometry = commandOutput(
      "DISPLAY=" + display + " xdotool search --name '^dockring' getwindowgeometry 2>/dev/null");
  cv::Point p(-1, -1);
  const size_t at = geometry.find("Position: ");
  if (at != std::string::npos) std::sscanf(geometry.c_str() + at, "Position: %d,%d", &p.x, &p.y);
  return p;
}

void click(const std::string& display, cv::Point origin, const cv::Rect& widget) {
  const cv::Point c = origin + (widget.tl() + widget.br()) / 2;
  std::system(("DISPLAY=" + display + " xdotool mousemove --sync " + std::to_string(c.x) + " " +
               std::to_string(c.y) + " click 1 2>/dev/null")
                  .c_str());
  std::this_thread::sleep_for(500ms);
}

// Waits until the detections file stops growing for a while (a pause took effect).
int settledLines(const fs::path& detections) {
  int n = lineCount(detections);
  for (int i = 0; i < 20; ++i) {
    std::this_thread::sleep_for(300ms);
    const int now = lineCount(detections);
    if (now == n) return n;
    n = now;
  }
  return n;
}

// The numbers after "x", "y", "a", "b" and "angle" in the OCR'd text.
std::map<std::string, double> readRingValues(const std::string& text) {
  std::map<std::string, double> values;
  const std::regex number(R"((angle|[xyab])\s+(-?\d+\.\d))");
  for (std::sregex_iterator it(text.begin(), text.end(), number), end; it != end; ++it)
    values[(*it)[1]] = std::stod((*it)[2]);
  return values;
}

std::string ocr(const cv::Mat& screen, const cv::Rect& region) {
  cv::Mat crop, big;
  cv::resize(screen(region & cv::Rect(0, 0, screen.cols, screen.rows)), big, {}, 3, 3,
             cv::INTER_CUBIC);
  const fs::path path = kDir / "ring_values.png";
  cv::imwrite(path.string(), big);
  return commandOutput("tesseract " + path.string() + " - 2>/dev/null");
}

}  // namespace

TEST_CASE("the panel shows the frame's ring and state and its controls act", "[window][panel]") {
  test::TestDisplay display;
  fs::remove_all(kDir);
  // One approach frame with a large ring, shown over and over: full detection on every frame
  // (no tracking), so a threshold reaches each result.
  test::writeStillFrames(kDir / "frames", 600);
  const fs::path detections = kDir / "panel.jsonl", widgets = kDir / "widgets.txt";
  test::ChildProcess run({DOCKRING_BINARY, "run", "--quiet", "--no-track", "--source",
                          "images:" + (kDir / "frames").string(), "--realtime", "--fps", "15",
                          "--sink", "window", "--detections", detections.string(), "--snapshot-dir",
                          kDir.string(), "--record-dir", kDir.string()},
                         (kDir / "run.out").string(), (kDir / "run.err").string(),
                         {"DISPLAY=" + display.name(), "DOCKRING_WIDGET_MAP=" + widgets.string()});
  REQUIRE(run.started());
  REQUIRE(test::waitForLines(detections, 5));
  const WidgetMap map = readWidgets(widgets);
  for (const char* name : {"lamp", "pause", "record", "ring_values", "T_d", "save_config"})
    REQUIRE(map.count(name) == 1);
  const cv::Point origin = windowOrigin(display.name());
  REQUIRE(origin.x >= 0);

  // Pause: the file stops growing; the panel then shows the last line's frame.
  click(display.name(), origin, map.at("pause"));
  const int paused = settledLines(detections);
  std::this_thread::sleep_for(1s);
  CHECK(lineCount(detections) == paused);
  const test::Screenshot shot = test::screenshot(display.name(), kDir / "shot.png");
  REQUIRE(!shot.image.empty());
  // The lamp is green: LOCKED.
  const cv::Rect lamp = map.at("lamp") + origin;
  const cv::Vec3b lampColour = shot.image.at<cv::Vec3b>(lamp.y + 3, lamp.x + 3);
  CHECK(int(lampColour[1]) > 150);
  CHECK(int(lampColour[2]) < 80);
  CHECK(int(lampColour[0]) < 80);
  const nlohmann::json last = test::readJsonLines(detections).back();
  REQUIRE(last["ellipses"].size() == 1);
  const std::map<std::string, double> shown =
      readRingValues(ocr(shot.image, map.at("ring_values") + origin));
  for (const char* key : {"x", "y", "a", "b", "angle"}) {
    INFO(key);
    REQUIRE(shown.count(key) == 1);
    CHECK(std::abs(shown.at(key) - last["ellipses"][0][key].get<double>()) <= 0.051);
  }

  // Resume: it grows again.
  click(display.name(), origin, map.at("pause"));
  std::this_thread::sleep_for(1s);
  CHECK(lineCount(detections) > paused + 3);

  // Record for a second: an MP4 ffprobe decodes.
  click(display.name(), origin, map.at("record"));
  std::this_thread::sleep_for(1500ms);
  click(display.name(), origin, map.at("record"));
  fs::path recording;
  for (const auto& entry : fs::directory_iterator(kDir))
    if (entry.path().extension() == ".mp4") recording = entry.path();
  REQUIRE(!recording.empty());
  const std::string probed = test::probeFrames(recording);
  CHECK(probed.rfind("h264,", 0) == 0);
  CHECK(std::stoi(probed.substr(5)) >= 5);

  // T_d far below a pixel: no arc is an inlier, so no ring from the next frames on; the saved
  // config carries the value.
  click(display.name(), origin, map.at("T_d"));
  std::system(("DISPLAY=" + display.name() +
               " xdotool key --clearmodifiers ctrl+a type --delay 50 0.01 2>/dev/null")
                  .c_str());
  // Held for a few frames: ImGui 1.86 reads keys held at a frame's start, not presses between.
  std::system(("DISPLAY=" + display.name() +
               " sh -c 'xdotool keydown Return; sleep 0.3; xdotool keyup Return' 2>/dev/null")
                  .c_str());
  const int changedAt = lineCount(detections);
  std::this_thread::sleep_for(1500ms);
  const std::vector<nlohmann::json> lines = test::readJsonLines(detections);
  REQUIRE(lines.size() > size_t(changedAt) + 5);
  for (size_t i = changedAt + 2; i < lines.size(); ++i) CHECK(lines[i]["ellipses"].empty());
  CHECK(readWidgets(widgets).at("save_config") == map.at("save_config"));  // no ring: same place
  click(display.name(), origin, map.at("save_config"));
  INFO(test::readFile(kDir / "run.err"));
  REQUIRE(fs::exists(kDir / "dockring_config.json"));
  const nlohmann::json config =
      nlohmann::json::parse(test::readFile(kDir / "dockring_config.json"));
  CHECK(config["validation"]["inlier_distance"].get<double>() == Approx(0.01));

  // Hide the panel: the map then holds only the button that shows it again.
  click(display.name(), origin, map.at("hide_panel"));
  CHECK(readWidgets(widgets).count("show_panel") == 1);
  CHECK(readWidgets(widgets).count("lamp") == 0);
  test::sendKey(display.name(), "q");
  CHECK(run.wait(5s) == 0);
}

#ifdef DOCKRING_TEST_ARAVIS
TEST_CASE("moving the panel's exposure control sets the GigE camera's exposure",
          "[window][panel][aravis]") {
  test::TestDisplay display;
  fs::remove_all(kDir);
  fs::create_directories(kDir);
  const std::string serial = "PANEL" + std::to_string(getpid());
  test::ChildProcess camera({"arv-fake-gv-camera-0.8", "-i", "127.0.0.1", "-s", serial},
                            "/dev/null", "/dev/null");
  REQUIRE(camera.started());
  const std::string id = "Aravis-Fake-" + serial;
  // arv-tool reads the camera's register as a second client: the camera's own value.
  const auto exposure = [&] {
    const std::string out =
        commandOutput("arv-tool-0.8 -n " + id + " control ExposureTimeAbs 2>/dev/null");
    const size_t at = out.find("= ");
    return at == std::string::npos ? -1.0 : std::stod(out.substr(at + 2));
  };
  for (int i = 0; i < 50 && exposure() < 0; ++i) std::this_thread::sleep_for(100ms);
  REQUIRE(exposure() == Approx(10000));
  const fs::path widgets = kDir / "widgets.txt", detections = kDir / "gige.jsonl";
  test::ChildProcess run({DOCKRING_BINARY, "run", "--quiet", "--source", "aravis:" + id, "--sink",
                          "window", "--detections", detections.string()},
                         (kDir / "run.out").string(), (kDir / "run.err").string(),
                         {"DISPLAY=" + display.name(), "DOCKRING_WIDGET_MAP=" + widgets.string()});
  REQUIRE(run.started());
  REQUIRE(test::waitForLines(detections, 5));
  const WidgetMap map = readWidgets(widgets);
  REQUIRE(map.count("camera:ExposureTime") == 1);
  const cv::Point origin = windowOrigin(display.name());
  // Ctrl+click turns the slider into a field; the value typed is set as typed, Enter ends it.
  const cv::Rect slider = map.at("camera:ExposureTime") + origin;
  const cv::Point at = (slider.tl() + slider.br()) / 2;
  std::system(("DISPLAY=" + display.name() + " sh -c 'xdotool mousemove --sync " +
               std::to_string(at.x) + " " + std::to_string(at.y) +
               "; xdotool keydown ctrl; sleep 0.3; xdotool click 1; sleep 0.3; xdotool keyup ctrl;"
               " sleep 0.3; xdotool key --clearmodifiers ctrl+a; xdotool type --delay 80 2500;"
               " xdotool keydown Return; sleep 0.3; xdotool keyup Return' 2>/dev/null")
                  .c_str());
  double now = -1;
  for (int i = 0; i < 30 && (now = exposure()) != 2500; ++i) std::this_thread::sleep_for(100ms);
  INFO(test::readFile(kDir / "run.err"));
  CHECK(now == Approx(2500));
  test::sendKey(display.name(), "q");
  CHECK(run.wait(5s) == 0);
}
#endif

}  // namespace dockring
