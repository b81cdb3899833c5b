#include "ui/window_input.h"

namespace dockring {

namespace {
constexpr int kEscape = 256;  // GLFW_KEY_ESCAPE
}

void applyKey(int key, DisplayControls* c) {
  switch (key) {
    case ' ':
      c->paused = !c->paused;
      break;
    case '.':
      if (c->paused) c->stepOne = true;
      break;
    case 'O':
      c->overlay = !c->overlay;
      break;
    case 'A':
      c->layers.allArcs = !c->layers.allArcs;
      break;
    case 'H':
      c->layers.hud = !c->layers.hud;
      break;
    case 'P':
      c->panel = !c->panel;
      break;
    case 'S':
      c->snapshot = true;
      break;
    case 'R':
      c->toggleRecord = true;
      break;
    case 'Q':
    case kEscape:
      c->quit = true;
      break;
    default:
      break;
  }
}

DetectorThresholds thresholdsOf(const DetectorOptions& o) {
  return {o.edges.cannyLow, o.edges.cannyHigh, o.validation.inlierDistance,
          o.selection.minSupportRing};
}

void applyThresholds(const DetectorThresholds& t, DetectorOptions* o) {
  o->edges.cannyLow = t.cannyLow;
  o->edges.cannyHigh = t.cannyHigh;
  o->validation.inlierDistance = t.inlierDistance;
  o->selection.minSupportRing = t.minSupport;
}

OverlayLayers effectiveLayers(const DisplayControls& c) {
  if (c.overlay) return c.layers;
  OverlayLayers off;
  off.ellipse = off.chosenArcs = off.allArcs = off.hud = false;
  return off;
}

}  // namespace dockring
