// The operator's panel beside the frame in the window (Dear ImGui): the track's state at a
// glance, the source, the ring, plots of the last seconds, and the controls. It draws plain
// values the caller fills in and writes the operator's requests into DisplayControls; it knows
// nothing of the pipeline.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "detector/detector.h"
#include "detector/ellipse_geometry.h"
#include "ui/window_input.h"

namespace dockring {

// The track at a glance. Locked: the ring was found in this frame. Coasting: missed, but the
// tracker still searches where it was. Lost: missed for longer than that. Searching: no ring
// since the run began.
enum class LockState { Searching, Locked, Coasting, Lost };

// "SEARCHING", "LOCKED", "COASTING" or "LOST".
const char* lockStateName(LockState state);

// The last seconds of the run, oldest first, one entry per shown frame.
struct PanelHistory {
  std::vector<float> found;  // 1 where the ring was found, else 0
  std::vector<float> centreX, centreY;
  std::vector<float> size;  // semi-major axis (px), or range (m) when `sizeIsRange`
  bool sizeIsRange = false;
  std::vector<float> latencyMs;
  double seconds = 0;  // the span the vectors cover
};

// A camera setting as the source reports it (capture's CameraControl, which ui does not see).
struct PanelCameraControl {
  std::string name;
  double minimum = 0, maximum = 0, step = 1, value = 0;
  bool onOff = false;
};

// What the panel shows for the frame on screen.
struct PanelView {
  LockState lock = LockState::Searching;
  int64_t framesSinceRing = -1;  // -1: no ring yet
  std::string search;            // "profile" (normals), "window" or "full"
  // The source.
  std::string source, format, clock;
  std::vector<std::string> sourceNotes;  // what the source decided opening ("640x480 YUYV ...")
  int width = 0, height = 0;
  double fpsIn = 0, fpsProcessed = 0;
  int64_t droppedSource = 0, droppedPipeline = 0;
  double latencyMedianMs = 0, latency95Ms = 0;
  int64_t frame = 0, sequence = 0;
  // The ring of this frame.
  bool hasRing = false;
  Ellipse ring;  // canonical: a >= b
  double score = 0, support = 0;
  StageTimes ms;
  // The pose, with a camera file.
  bool hasPose = false;
  double rangeM = 0, tiltDeg = 0, bearingXDeg = 0, bearingYDeg = 0;
  std::vector<PanelCameraControl> camera;  // empty: the source offers none
  std::string recording;                   // the file being recorded, empty when none
  std::string lastSaved;                   // what the last snapshot or config save wrote
  PanelHistory history;
};

// Where each named control was drawn, in window pixels, for scripts that click it.
struct WidgetRect {
  std::string name;
  float x = 0, y = 0, w = 0, h = 0;
};

// The panel's width in window pixels.
constexpr float kPanelWidth = 400;

// Draws the panel at the window's right edge (inside an ImGui frame) and records the operator's
// requests in `controls`; the rectangles of its controls go to `widgets` when not null.
void drawPanel(const PanelView& view, float windowWidth, float windowHeight,
               DisplayControls* controls, std::vector<WidgetRect>* widgets);

// The small "panel" button shown while the panel is hidden.
void drawShowPanelButton(float windowWidth, DisplayControls* controls,
                         std::vector<WidgetRect>* widgets);

}  // namespace dockring
