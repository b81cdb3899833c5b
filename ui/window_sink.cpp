#include "ui/window_sink.h"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

namespace dockring {

namespace {

std::string glfwProblem() {
  const char* description = nullptr;
  glfwGetError(&description);
  return description ? description : "unknown GLFW error";
}

// A font a screenshot can be read from; ImGui's own 13 px bitmap font where it is missing.
constexpr const char* kFont = "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf";

void initImGui(GLFWwindow* window) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // nothing written beside the user's files
  if (std::filesystem::exists(kFont)) io.Fonts->AddFontFromFileTTF(kFont, 15.0f);
  ImGui::StyleColorsDark();
  // Installs ImGui's callbacks, chaining to the key callback set before.
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 130");
}

}  // namespace

std::string WindowOptions::Check() const {
  if (width < 320 || height < 240) return "window: at least 320x240";
  if (fps < 0) return "window: fps must not be negative";
  return "";
}

std::unique_ptr<WindowSink> WindowSink::open(const WindowOptions& options, std::string* error) {
  if (const std::string problem = options.Check(); !problem.empty()) {
    *error = problem;
    return nullptr;
  }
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
  sink->options_ = options;
  // OpenGL 3.0 is what ImGui's renderer needs; every current driver (llvmpipe too) has it.
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
  sink->window_ =
      glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
  if (sink->window_ == nullptr) {
    *error = "cannot create a window (" + glfwProblem() + ")";
    glfwTerminate();
    return nullptr;
  }
  glfwMakeContextCurrent(sink->window_);
  glfwSwapInterval(0);
  glfwSetWindowUserPointer(sink->window_, sink.get());
  glfwSetKeyCallback(sink->window_, &WindowSink::onKey);
  initImGui(sink->window_);
  glGenTextures(1, &sink->texture_);
  glBindTexture(GL_TEXTURE_2D, sink->texture_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  sink->controls_.panel = options.panel;
  sink->period_ = std::chrono::duration<double>(options.fps > 0 ? 1.0 / options.fps : 0.0);
  sink->lastShown_ = std::chrono::steady_clock::now();
  return sink;
}

WindowSink::~WindowSink() {
  close();
}

void WindowSink::onKey(GLFWwindow* window, int key, int, int action, int) {
  if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
  // Keys typed into a panel field are the field's.
  if (ImGui::GetCurrentContext() != nullptr && ImGui::GetIO().WantTextInput) return;
  auto* self = static_cast<WindowSink*>(glfwGetWindowUserPointer(window));
  applyKey(key, &self->controls_);
}

void WindowSink::draw() {
  const auto started = std::chrono::steady_clock::now();
  int width = 0, height = 0, fbWidth = 0, fbHeight = 0;
  glfwGetWindowSize(window_, &width, &height);
  glfwGetFramebufferSize(window_, &fbWidth, &fbHeight);
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  const float viewWidth = controls_.panel ? std::max(0.f, width - kPanelWidth) : float(width);
  if (shownSize_.area() > 0 && viewWidth > 0 && height > 0) {
    // Letterbox: the largest rectangle of the frame's aspect that fits beside the panel.
    const float scale = std::min(viewWidth / shownSize_.width, float(height) / shownSize_.height);
    const float w = shownSize_.width * scale, h = shownSize_.height * scale;
    const ImVec2 origin((viewWidth - w) / 2, (height - h) / 2);
    ImGui::GetBackgroundDrawList()->AddImage(
        reinterpret_cast<ImTextureID>(static_cast<intptr_t>(texture_)), origin,
        ImVec2(origin.x + w, origin.y + h));
  }
  widgets_.clear();
  if (controls_.panel) {
    drawPanel(view_, float(width), float(height), &controls_, &widgets_);
  } else {
    drawShowPanelButton(float(width), &controls_, &widgets_);
  }
  ImGui::Render();
  glViewport(0, 0, fbWidth, fbHeight);
  glClearColor(0.f, 0.f, 0.f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  glfwSwapBuffers(window_);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  if (drawMs_.size() < kDrawTimesKept) {
    drawMs_.push_back(ms);
  } else {
    drawMs_[framesDrawn_ % kDrawTimesKept] = ms;
  }
  ++framesDrawn_;
  if (!options_.widgetMapPath.empty()) writeWidgetMap();
}

void WindowSink::writeWidgetMap() {
  auto same = [](const WidgetRect& a, const WidgetRect& b) {
    return a.name == b.name && a.x == b.x && a.y == b.y && a.w == b.w && a.h == b.h;
  };
  if (widgets_.size() == writtenWidgets_.size() &&
      std::equal(widgets_.begin(), widgets_.end(), writtenWidgets_.begin(), same)) {
    return;
  }
  // Written aside and renamed: a script never reads half a map.
  const std::string part = options_.widgetMapPath + ".part";
  {
    std::ofstream out(part, std::ios::trunc);
    for (const WidgetRect& r : widgets_)
      out << r.name << ' ' << r.x << ' ' << r.y << ' ' << r.w << ' ' << r.h << '\n';
  }
  std::error_code ec;
  std::filesystem::rename(part, options_.widgetMapPath, ec);
  writtenWidgets_ = widgets_;
}

bool WindowSink::write(const cv::Mat& frame) {
  if (window_ == nullptr) {
    error_ = "the window is closed";
    return false;
  }
  std::this_thread::sleep_until(lastShown_ +
                                std::chrono::duration_cast<std::chrono::nanoseconds>(period_));
  lastShown_ = std::chrono::steady_clock::now();
  glfwPollEvents();
  show(frame);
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

double WindowSink::medianDrawMs() const {
  if (drawMs_.empty()) return 0;
  std::vector<double> sorted = drawMs_;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  return sorted[sorted.size() / 2];
}

bool WindowSink::close() {
  if (window_ == nullptr) return true;
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glDeleteTextures(1, &texture_);
  glfwDestroyWindow(window_);
  window_ = nullptr;
  glfwTerminate();
  return true;
}

}  // namespace dockring
