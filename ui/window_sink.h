// The operator's display: a GLFW window showing each annotated frame as an OpenGL texture,
// aspect kept on resize, with the panel (ui/window_panel.h) beside it, paced to the source's
// rate (vsync is not reliable under Xvfb).
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "ui/frame_sink.h"
#include "ui/window_input.h"
#include "ui/window_panel.h"

struct GLFWwindow;

namespace dockring {

struct WindowOptions {
  std::string title = "dockring";
  int width = 1280, height = 720;  // the window's first size
  double fps = 0;                  // pace shown frames to this rate; 0: show at once
  bool panel = true;               // show the panel at the start
  // When not empty, each control's rectangle is written here ("NAME X Y W H" lines, window
  // pixels) whenever the layout changes: for scripts that click them.
  std::string widgetMapPath;

  std::string Check() const;
};

class WindowSink : public FrameSink {
 public:
  // Opens the window; null with `error` ("no display ...") when GLFW cannot.
  static std::unique_ptr<WindowSink> open(const WindowOptions& options, std::string* error);
  ~WindowSink() override;

  // Shows the frame (waiting out the rest of the frame period first) and handles input.
  bool write(const cv::Mat& frame) override;
  bool close() override;
  std::string describe() const override { return "window"; }

  // What the panel shows from the next draw on.
  void setPanel(const PanelView& view) { view_ = view; }

  // Handles input for up to `seconds` and redraws the last frame: the paused loop.
  void waitEvents(double seconds);

  // Shows a frame at once, without pacing (a redraw while paused).
  void show(const cv::Mat& frame);

  DisplayControls& controls() { return controls_; }

  // Frames drawn, and the median time one took (texture upload, panel, swap) over the last
  // kDrawTimesKept of them, milliseconds.
  int64_t framesDrawn() const { return framesDrawn_; }
  double medianDrawMs() const;
  static constexpr size_t kDrawTimesKept = 9000;  // 5 minutes at 30 fps: a day's run stays small

 private:
  WindowSink() = default;
  void draw();
  void writeWidgetMap();
  static void onKey(GLFWwindow* window, int key, int scancode, int action, int mods);

  GLFWwindow* window_ = nullptr;
  unsigned texture_ = 0;
  cv::Size shownSize_;  // of the frame in the texture
  DisplayControls controls_;
  PanelView view_;
  WindowOptions options_;
  std::vector<WidgetRect> widgets_, writtenWidgets_;
  std::vector<double> drawMs_;  // a ring of the last kDrawTimesKept
  int64_t framesDrawn_ = 0;
  std::chrono::duration<double> period_{0};
  std::chrono::steady_clock::time_point lastShown_;
};

}  // namespace dockring
