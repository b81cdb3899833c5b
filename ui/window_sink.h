// The operator's display: a GLFW window showing each annotated frame as an OpenGL texture,
// aspect kept on resize, paced to the source's rate (vsync is not reliable under Xvfb).
#pragma once

#include <chrono>
#include <memory>
#include <string>

#include "ui/frame_sink.h"
#include "ui/window_input.h"

struct GLFWwindow;

namespace dockring {

class WindowSink : public FrameSink {
 public:
  // Opens the window; null with `error` ("no display ...") when GLFW cannot.
  static std::unique_ptr<WindowSink> open(const std::string& title, double fps, std::string* error);
  ~WindowSink() override;

  // Shows the frame (waiting out the rest of the frame period first) and handles input.
  bool write(const cv::Mat& frame) override;
  bool close() override;
  std::string describe() const override { return "window"; }

  // Handles input for up to `seconds` and redraws the last frame: the paused loop.
  void waitEvents(double seconds);

  // Shows a frame at once, without pacing (a redraw while paused).
  void show(const cv::Mat& frame);

  DisplayControls& controls() { return controls_; }

 private:
  WindowSink() = default;
  void draw();
  static void onKey(GLFWwindow* window, int key, int scancode, int action, int mods);

  GLFWwindow* window_ = nullptr;
  unsigned texture_ = 0;
  cv::Size shownSize_;  // of the frame in the texture
  DisplayControls controls_;
  std::chrono::duration<double> period_{0};
  std::chrono::steady_clock::time_point lastShown_;
};

}  // namespace dockring
