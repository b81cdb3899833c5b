// What the operator's keys do to the display, apart from any window or GL code.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "detector/detector.h"
#include "ui/overlay.h"

namespace dockring {

// The detector thresholds an operator turns while watching: Canny's two, the paper's T_d and the
// ring's minimum perimeter support.
struct DetectorThresholds {
  double cannyLow = 0, cannyHigh = 0;
  double inlierDistance = 0;  // T_d, pixels
  double minSupport = 0;      // ring mode's minimum perimeter support, 0..1
};

DetectorThresholds thresholdsOf(const DetectorOptions& options);
void applyThresholds(const DetectorThresholds& thresholds, DetectorOptions* options);

struct DisplayControls {
  bool paused = false;
  bool stepOne = false;  // show one more frame, then pause again
  bool quit = false;
  bool snapshot = false;      // save the shown frame as PNG (consumed by the caller)
  bool toggleRecord = false;  // start or stop an MP4 recording (consumed by the caller)
  bool overlay = true;        // every overlay layer at once
  OverlayLayers layers;
  bool panel = true;  // the panel beside the frame in the window
  // The thresholds the panel shows; `thresholdsChanged` is set when the operator entered a new
  // value, `saveConfig` when they asked for the config file (both consumed by the caller).
  DetectorThresholds thresholds;
  bool thresholdsChanged = false;
  bool saveConfig = false;
  // Camera settings the operator moved (name, value), consumed by the caller; and the values
  // being dragged or typed, shown instead of the camera's until the control is let go.
  std::vector<std::pair<std::string, double>> cameraRequests;
  std::map<std::string, double> cameraEdits;
};

// Keys (GLFW key codes, which are ASCII for these): space pause/resume, '.' step when paused,
// o overlay, a all arcs, h HUD, p panel, s snapshot, r record, q or Escape quit.
void applyKey(int key, DisplayControls* controls);

// The layers to draw now: none when the overlay is off.
OverlayLayers effectiveLayers(const DisplayControls& controls);

}  // namespace dockring
