#include "ui/window_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace dockring {

const char* lockStateName(LockState state) {
  switch (state) {
    case LockState::Locked:
      return "LOCKED";
    case LockState::Coasting:
      return "COASTING";
    case LockState::Lost:
      return "LOST";
    case LockState::Searching:
      break;
  }
  return "SEARCHING";
}

namespace {

// Lamp colours: green locked, amber coasting, red lost, blue searching.
ImVec4 lampColour(LockState state) {
  switch (state) {
    case LockState::Locked:
      return {0.10f, 0.75f, 0.20f, 1.f};
    case LockState::Coasting:
      return {0.95f, 0.65f, 0.05f, 1.f};
    case LockState::Lost:
      return {0.85f, 0.12f, 0.10f, 1.f};
    case LockState::Searching:
      break;
  }
  return {0.15f, 0.35f, 0.85f, 1.f};
}

const char* searchLabel(const std::string& search) {
  if (search == "profile") return "along the normals";
  if (search == "window") return "in the window";
  return "full frame";
}

void note(const char* name, std::vector<WidgetRect>* widgets) {
  if (widgets == nullptr) return;
  const ImVec2 min = ImGui::GetItemRectMin(), max = ImGui::GetItemRectMax();
  widgets->push_back({name, min.x, min.y, max.x - min.x, max.y - min.y});
}

void drawLamp(const PanelView& v, std::vector<WidgetRect>* widgets) {
  const ImVec4 colour = lampColour(v.lock);
  ImGui::PushStyleColor(ImGuiCol_Button, colour);
  ImGui::PushStyleColor(ImGuiCol_ButtonHovered, colour);
  ImGui::PushStyleColor(ImGuiCol_ButtonActive, colour);
  ImGui::SetWindowFontScale(2.0f);
  ImGui::Button(lockStateName(v.lock), ImVec2(-1, 0));
  ImGui::SetWindowFontScale(1.0f);
  ImGui::PopStyleColor(3);
  note("lamp", widgets);
  if (v.framesSinceRing < 0) {
    ImGui::Text("no ring yet");
  } else {
    ImGui::Text("last ring %lld frames ago, %s", static_cast<long long>(v.framesSinceRing),
                searchLabel(v.search));
  }
}

void drawSource(const PanelView& v) {
  if (!ImGui::CollapsingHeader("Source", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::TextWrapped("%s", v.source.c_str());
  for (const std::string& line : v.sourceNotes) ImGui::TextWrapped("%s", line.c_str());
  ImGui::Text("%dx%d %s  clock %s", v.width, v.height, v.format.c_str(), v.clock.c_str());
  ImGui::Text("fps in %.1f  processed %.1f", v.fpsIn, v.fpsProcessed);
  ImGui::Text("dropped %lld source / %lld pipeline", static_cast<long long>(v.droppedSource),
              static_cast<long long>(v.droppedPipeline));
  ImGui::Text("latency median %.1f ms  p95 %.1f ms", v.latencyMedianMs, v.latency95Ms);
}

void drawRing(const PanelView& v, std::vector<WidgetRect>* widgets) {
  if (!ImGui::CollapsingHeader("Ring", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::Text("frame %lld  seq %lld", static_cast<long long>(v.frame),
              static_cast<long long>(v.sequence));
  if (v.hasRing) {
    // One value per line, numbers as the detections lines round them: scripts read them back.
    ImGui::BeginGroup();
    ImGui::Text("x %.1f  y %.1f", v.ring.x, v.ring.y);
    ImGui::Text("a %.1f  b %.1f", v.ring.a, v.ring.b);
    ImGui::Text("angle %.1f", v.ring.angleRad * 180 / M_PI);
    ImGui::EndGroup();
    note("ring_values", widgets);
    ImGui::Text("score %.2f  support %.2f", v.score, v.support);
  } else {
    // As many lines as with a ring: the controls below stay where they were.
    ImGui::TextUnformatted("no ring in this frame");
    for (int line = 0; line < 3; ++line) ImGui::TextUnformatted("");
  }
  if (v.hasPose) {
    ImGui::Text("range %.3f m  tilt %.1f deg", v.rangeM, v.tiltDeg);
    ImGui::Text("bearing %.2f, %.2f deg", v.bearingXDeg, v.bearingYDeg);
  }
  const StageTimes& ms = v.ms;
  ImGui::Text("ms edges %.2f arcs %.2f group %.2f", ms.edges, ms.arcs, ms.grouping);
  ImGui::Text("   fit %.2f valid %.2f refine %.2f = %.2f", ms.fit, ms.validate, ms.refine,
              ms.total);
}

void plot(const char* label, const std::vector<float>& values, const char* overlay) {
  if (values.empty()) return;
  ImGui::PlotLines(label, values.data(), static_cast<int>(values.size()), 0, overlay, FLT_MAX,
                   FLT_MAX, ImVec2(kPanelWidth - 100, 34));
}

// One column per frame, oldest left: green where the ring was found, red where not.
void foundStrip(const std::vector<float>& found) {
  const ImVec2 size(kPanelWidth - 100, 14);
  const ImVec2 at = ImGui::GetCursorScreenPos();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const float column = size.x / static_cast<float>(found.size());
  for (size_t i = 0; i < found.size(); ++i) {
    const float x0 = at.x + column * static_cast<float>(i);
    draw->AddRectFilled(ImVec2(x0, at.y), ImVec2(x0 + std::max(column, 1.f), at.y + size.y),
                        found[i] > 0 ? IM_COL32(30, 190, 50, 255) : IM_COL32(215, 30, 25, 255));
  }
  ImGui::Dummy(size);
  ImGui::SameLine();
  ImGui::TextUnformatted("found");
}

void drawPlots(const PanelView& v) {
  char title[64];
  std::snprintf(title, sizeof title, "Last %.0f s", v.history.seconds);
  if (!ImGui::CollapsingHeader(title, ImGuiTreeNodeFlags_DefaultOpen)) return;
  const PanelHistory& h = v.history;
  if (!h.found.empty()) foundStrip(h.found);
  plot("x", h.centreX, nullptr);
  plot("y", h.centreY, nullptr);
  plot(h.sizeIsRange ? "range" : "size", h.size, nullptr);
  plot("latency", h.latencyMs, nullptr);
}

void drawPlayback(const PanelView& v, DisplayControls* c, std::vector<WidgetRect>* widgets) {
  if (ImGui::Button(c->paused ? "Resume" : "Pause", ImVec2(90, 0))) c->paused = !c->paused;
  note("pause", widgets);
  ImGui::SameLine();
  if (ImGui::Button("Step", ImVec2(60, 0)) && c->paused) c->stepOne = true;
  note("step", widgets);
  ImGui::SameLine();
  if (ImGui::Button("Snapshot")) c->snapshot = true;
  note("snapshot", widgets);
  ImGui::SameLine();
  if (ImGui::Button(v.recording.empty() ? "Record" : "Stop rec")) c->toggleRecord = true;
  note("record", widgets);
  if (!v.recording.empty()) ImGui::TextWrapped("recording %s", v.recording.c_str());
  if (!v.lastSaved.empty()) ImGui::TextWrapped("saved %s", v.lastSaved.c_str());
  ImGui::Checkbox("overlay", &c->overlay);
  ImGui::SameLine();
  ImGui::Checkbox("ellipse", &c->layers.ellipse);
  ImGui::SameLine();
  ImGui::Checkbox("HUD", &c->layers.hud);
  ImGui::Checkbox("arcs by quadrant", &c->layers.chosenArcs);
  ImGui::SameLine();
  ImGui::Checkbox("all arcs", &c->layers.allArcs);
}

// The caller checks a committed value against the options' bounds.
void threshold(const char* label, double* value, double step, const char* format,
               DisplayControls* c, std::vector<WidgetRect>* widgets) {
  ImGui::SetNextItemWidth(170);
  // Enter, a step button, or leaving the field after typing commits; keystrokes alone do not
  // (half-typed values would reach the detector).
  const bool entered = ImGui::InputDouble(label, value, step, step * 10, format,
                                          ImGuiInputTextFlags_EnterReturnsTrue);
  if (entered || ImGui::IsItemDeactivatedAfterEdit()) c->thresholdsChanged = true;
  note(label, widgets);
}

void drawDetector(DisplayControls* c, std::vector<WidgetRect>* widgets) {
  if (!ImGui::CollapsingHeader("Detector", ImGuiTreeNodeFlags_DefaultOpen)) return;
  DetectorThresholds& t = c->thresholds;
  threshold("canny_low", &t.cannyLow, 5, "%.1f", c, widgets);
  threshold("canny_high", &t.cannyHigh, 5, "%.1f", c, widgets);
  threshold("T_d", &t.inlierDistance, 0.25, "%.2f", c, widgets);
  threshold("min_support", &t.minSupport, 0.05, "%.2f", c, widgets);
  if (ImGui::Button("Save config")) c->saveConfig = true;
  note("save_config", widgets);
}

// A switch as a checkbox, the rest as sliders over the camera's range; a change is asked for at
// once (dragging turns the camera live), the camera's own value shown again once let go.
void cameraControl(const PanelCameraControl& cc, DisplayControls* c,
                   std::vector<WidgetRect>* widgets) {
  const auto edit = c->cameraEdits.find(cc.name);
  double value = edit != c->cameraEdits.end() ? edit->second : cc.value;
  bool changed = false;
  if (cc.onOff) {
    bool on = value != 0;
    changed = ImGui::Checkbox(cc.name.c_str(), &on);
    value = on ? 1 : 0;
  } else {
    ImGui::SetNextItemWidth(200);
    const bool whole = cc.step >= 1;
    // Exposure spans decades (10 us to 10 s): a linear slider could not set the short ones.
    const bool decades = cc.minimum > 0 && cc.maximum / cc.minimum > 100;
    changed = ImGui::SliderScalar(
        cc.name.c_str(), ImGuiDataType_Double, &value, &cc.minimum, &cc.maximum,
        whole ? "%.0f" : "%.1f",
        ImGuiSliderFlags_AlwaysClamp | (decades ? ImGuiSliderFlags_Logarithmic : 0));
    if (whole) value = std::round(value);
  }
  note(("camera:" + cc.name).c_str(), widgets);
  if (changed) {
    c->cameraEdits[cc.name] = value;
    c->cameraRequests.emplace_back(cc.name, value);
  } else if (!ImGui::IsItemActive()) {
    c->cameraEdits.erase(cc.name);
  }
}

void drawCamera(const PanelView& v, DisplayControls* c, std::vector<WidgetRect>* widgets) {
  if (v.camera.empty()) return;
  if (!ImGui::CollapsingHeader("Camera", ImGuiTreeNodeFlags_DefaultOpen)) return;
  for (const PanelCameraControl& cc : v.camera) cameraControl(cc, c, widgets);
  ImGui::TextDisabled("ctrl+click a slider to type a value");
}

void drawKeys() {
  if (!ImGui::CollapsingHeader("Keys")) return;
  ImGui::TextUnformatted(
      "space pause/resume   . step (paused)\n"
      "o overlay   a all arcs   h HUD\n"
      "p panel   s snapshot   r record\n"
      "q or Esc quit");
}

}  // namespace

void drawPanel(const PanelView& view, float windowWidth, float windowHeight,
               DisplayControls* controls, std::vector<WidgetRect>* widgets) {
  ImGui::SetNextWindowPos(ImVec2(windowWidth - kPanelWidth, 0));
  ImGui::SetNextWindowSize(ImVec2(kPanelWidth, windowHeight));
  ImGui::Begin("dockring panel", nullptr,
               ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
                   ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings);
  if (ImGui::Button("Hide panel (p)")) controls->panel = false;
  note("hide_panel", widgets);
  drawLamp(view, widgets);
  drawPlayback(view, controls, widgets);
  drawRing(view, widgets);
  drawDetector(controls, widgets);
  drawCamera(view, controls, widgets);
  drawPlots(view);
  drawSource(view);
  drawKeys();
  ImGui::End();
}

void drawShowPanelButton(float windowWidth, DisplayControls* controls,
                         std::vector<WidgetRect>* widgets) {
  ImGui::SetNextWindowPos(ImVec2(windowWidth - 90, 4));
  ImGui::Begin("dockring show panel", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBackground);
  if (ImGui::Button("Panel")) controls->panel = true;
  note("show_panel", widgets);
  ImGui::End();
}

}  // namespace dockring
