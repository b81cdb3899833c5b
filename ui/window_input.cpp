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

OverlayLayers effectiveLayers(const DisplayControls& c) {
  if (c.overlay) return c.layers;
  OverlayLayers off;
  off.ellipse = off.chosenArcs = off.allArcs = off.hud = false;
  return off;
}

}  // namespace dockring
