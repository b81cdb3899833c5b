#include "ui/window_sink.h"

#include <GLFW/glfw3.h>

#include <cstdlib>
#include <thread>

namespace dockring {

namespace {

std::string glfwProblem() {
  const char* description = nullptr;
  glfwGetError(&description);
  return description ? description : "unknown GLFW error";
}

}  // namespace

std::unique_ptr<WindowSink> WindowSink::open(const std::string& title, double fps,
                                             std::string* error) {
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((display == nullptr || *display == '\0') && (wayland == nullptr || *wayland == '\0')) {
    *error = "no display (DISPLAY is not set); use --sink mp4:PATH or png:DIR for headless runs";
    return nullptr;
  }
  if (!glfwInit()) {
    *error = "cannot open a window on display " + std::string(display ? display : "") + " (" +
             glfwProblem() + ")";
    return nullptr;
  }
  auto sink = std::unique_ptr<WindowSink>(new WindowSink);
  // Legacy OpenGL 2.1 is all a textured quad needs, and every driver (llvmpipe too) has it.
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 2);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 1);
  sink->window_ = glfwCreateWindow(960, 540, title.c_str(), nullptr, nullptr);
  if (sink->window_ == nullptr) {
    *error = "cannot create a window (" + glfwProblem() + ")";
    glfwTerminate();
    return nullptr;
  }
  glfwMakeContextCurrent(sink->window_);
  glfwSwapInterval(0);
  glfwSetWindowUserPointer(sink->window_, sink.get());
  glfwSetKeyCallback(sink->window_, &WindowSink::onKey);
  glGenTextures(1, &sink->texture_);
  glBindTexture(GL_TEXTURE_2D, sink->texture_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  sink->period_ = std::chrono::duration<double>(fps > 0 ? 1.0 / fps : 0.0);
  sink->lastShown_ = std::chrono::steady_clock::now();
  return sink;
}

WindowSink::~WindowSink() {
  close();
}

void WindowSink::onKey(GLFWwindow* window, int key, int, int action, int) {
  if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
  auto* self = static_cast<WindowSink*>(glfwGetWindowUserPointer(window));
  applyKey(key, &self->controls_);
}

void WindowSink::draw() {
  int fbWidth = 0, fbHeight = 0;
  glfwGetFramebufferSize(window_, &fbWidth, &fbHeight);
  glViewport(0, 0, fbWidth, fbHeight);
  glClearColor(0.f, 0.f, 0.f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT);
  if (shownSize_.area() > 0 && fbWidth > 0 && fbHeight > 0) {
    // Letterbox: the largest rectangle of the frame's aspect that fits.
    const double scale =
        std::min(double(fbWidth) / shownSize_.width, double(fbHeight) / shownSize_.height);
    const double w = shownSize_.width * scale / fbWidth, h = shownSize_.height * scale / fbHeight;
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 1), glVertex2d(-w, -h);
    glTexCoord2f(1, 1), glVertex2d(w, -h);
    glTexCoord2f(1, 0), glVertex2d(w, h);
    glTexCoord2f(0, 0), glVertex2d(-w, h);
    glEnd();
    glDisable(GL_TEXTURE_2D);
  }
  glfwSwapBuffers(window_);
}

bool WindowSink::write(const cv::Mat& frame) {
  if (window_ == nullptr) {
    error_ = "the window is closed";
    return false;
  }
  std::this_thread::sleep_until(lastShown_ +
                                std::chrono::duration_cast<std::chrono::nanoseconds>(period_));
  lastShown_ = std::chrono::steady_clock::now();
  show(frame);
  glfwPollEvents();
  if (glfwWindowShouldClose(window_)) controls_.quit = true;
  return true;
}

void WindowSink::show(const cv::Mat& frame) {
  if (window_ == nullptr) return;
  // The texture keeps the pixels for redraws; only the size is needed here.
  const cv::Mat pixels = frame.isContinuous() ? frame : frame.clone();
  shownSize_ = pixels.size();
  glBindTexture(GL_TEXTURE_2D, texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, pixels.cols, pixels.rows, 0, GL_BGR, GL_UNSIGNED_BYTE,
               pixels.data);
  draw();
}

void WindowSink::waitEvents(double seconds) {
  if (window_ == nullptr) return;
  glfwWaitEventsTimeout(seconds);
  if (glfwWindowShouldClose(window_)) controls_.quit = true;
  draw();
}

bool WindowSink::close() {
  if (window_ == nullptr) return true;
  glDeleteTextures(1, &texture_);
  glfwDestroyWindow(window_);
  window_ = nullptr;
  glfwTerminate();
  return true;
}

}  // namespace dockring
