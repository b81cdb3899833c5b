// An X display for window tests ($DISPLAY, else a private Xvfb), screenshots of it (ImageMagick
// import) and input to the dockring window (xdotool).
#pragma once

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <thread>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "synth/synth_sequence.h"
#include "tests/child_process.h"

namespace dockring::test {

inline std::string commandOutput(const std::string& cmd) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  std::string out;
  char buffer[256];
  while (pipe && fgets(buffer, sizeof buffer, pipe.get())) out += buffer;
  return out;
}

inline int lineCount(const std::filesystem::path& p) {
  std::ifstream in(p);
  int n = 0;
  std::string line;
  while (std::getline(in, line)) ++n;
  return n;
}

class TestDisplay {
 public:
  TestDisplay() {
    using namespace std::chrono_literals;
    if (const char* d = std::getenv("DISPLAY"); d != nullptr && *d != '\0') {
      name_ = d;
      return;
    }
    const int number = 90 + getpid() % 100;
    name_ = ":" + std::to_string(number);
    xvfb_ = std::make_unique<ChildProcess>(
        std::vector<std::string>{"Xvfb", name_, "-screen", "0", "1280x800x24", "-nolisten", "tcp"},
        "/dev/null", "/dev/null");
    const std::string socket = "/tmp/.X11-unix/X" + std::to_string(number);
    for (int i = 0; i < 100 && !std::filesystem::exists(socket); ++i)
      std::this_thread::sleep_for(50ms);
    std::this_thread::sleep_for(200ms);
  }
  const std::string& name() const { return name_; }

 private:
  std::string name_;
  std::unique_ptr<ChildProcess> xvfb_;
};

// The screen and where the dockring window lies on it.
struct Screenshot {
  cv::Mat image;
  cv::Rect window;
};

inline Screenshot screenshot(const std::string& display, const std::filesystem::path& path) {
  Screenshot s;
  const std::string geometry = commandOutput(
      "DISPLAY=" + display + " xdotool search --name '^dockring' getwindowgeometry 2>/dev/null");
  // xdotool prints "  Position: X,Y (screen: 0)" and "  Geometry: WxH".
  const size_t position = geometry.find("Position: "), size = geometry.find("Geometry: ");
  if (position != std::string::npos)
    std::sscanf(geometry.c_str() + position, "Position: %d,%d", &s.window.x, &s.window.y);
  if (size != std::string::npos)
    std::sscanf(geometry.c_str() + size, "Geometry: %dx%d", &s.window.width, &s.window.height);
  std::system(
      ("import -display " + display + " -window root " + path.string() + " 2>/dev/null").c_str());
  s.image = cv::imread(path.string());
  return s;
}

// `count` copies of frame 200 of the default 640x480 approach (a large ring) as NNNN.png in
// `dir`, for a window that shows one ring over and over; the ring's truth.
inline Ellipse writeStillFrames(const std::filesystem::path& dir, int count) {
  ApproachOptions o;
  o.width = 640;
  o.height = 480;
  const SynthFrame f = SynthSequence(o).frame(200);
  std::filesystem::create_directories(dir);
  for (int i = 0; i < count; ++i) cv::imwrite((dir / cv::format("%04d.png", i)).string(), f.image);
  return f.truth.value();
}

// Waits up to 10 s for `path` to hold `lines` lines; true when it does.
inline bool waitForLines(const std::filesystem::path& path, int lines) {
  using namespace std::chrono_literals;
  for (int i = 0; i < 100 && lineCount(path) < lines; ++i) std::this_thread::sleep_for(100ms);
  return lineCount(path) >= lines;
}

// Sends key `name` (xdotool's names) to the dockring window and lets it act.
inline void sendKey(const std::string& display, const std::string& name) {
  using namespace std::chrono_literals;
  std::system(
      ("DISPLAY=" + display + " xdotool search --name '^dockring' key " + name + " 2>/dev/null")
          .c_str());
  std::this_thread::sleep_for(400ms);
}

}  // namespace dockring::test
