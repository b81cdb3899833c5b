// What the operator's keys do to the display, apart from any window or GL code.
#pragma once

#include "ui/overlay.h"

namespace dockring {

struct DisplayControls {
  bool paused = false;
  bool stepOne = false;  // show one more frame, then pause again
  bool quit = false;
  bool snapshot = false;      // save the shown frame as PNG (consumed by the caller)
  bool toggleRecord = false;  // start or stop an MP4 recording (consumed by the caller)
  bool overlay = true;        // every overlay layer at once
  OverlayLayers layers;
};

// Keys (GLFW key codes, which are ASCII for these): space pause/resume, '.' step when paused,
// o overlay, a all arcs, h HUD, s snapshot, r record, q or Escape quit.
void applyKey(int key, DisplayControls* controls);

// The layers to draw now: none when the overlay is off.
OverlayLayers effectiveLayers(const DisplayControls& controls);

}  // namespace dockring
