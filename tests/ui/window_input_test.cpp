#include "ui/window_input.h"

#include <catch2/catch.hpp>

namespace dockring {

TEST_CASE("the keys do what the help says", "[window_input]") {
  DisplayControls c;
  applyKey('.', &c);
  CHECK_FALSE(c.stepOne);  // stepping only when paused
  applyKey(' ', &c);
  CHECK(c.paused);
  applyKey('.', &c);
  CHECK(c.stepOne);
  applyKey(' ', &c);
  CHECK_FALSE(c.paused);
  applyKey('O', &c);
  CHECK_FALSE(effectiveLayers(c).ellipse);
  CHECK_FALSE(effectiveLayers(c).hud);
  applyKey('O', &c);
  CHECK(effectiveLayers(c).ellipse);
  applyKey('A', &c);
  CHECK(effectiveLayers(c).allArcs);
  applyKey('H', &c);
  CHECK_FALSE(effectiveLayers(c).hud);
  applyKey('S', &c);
  applyKey('R', &c);
  CHECK(c.snapshot);
  CHECK(c.toggleRecord);
  CHECK_FALSE(c.quit);
  applyKey('Q', &c);
  CHECK(c.quit);
  DisplayControls d;
  applyKey(256, &d);  // Escape
  CHECK(d.quit);
  CHECK(d.panel);
  applyKey('P', &d);
  CHECK_FALSE(d.panel);
}

TEST_CASE("the panel's thresholds are the detector options they stand for", "[window_input]") {
  DetectorOptions o;
  DetectorThresholds t = thresholdsOf(o);
  CHECK(t.cannyLow == o.edges.cannyLow);
  CHECK(t.inlierDistance == o.validation.inlierDistance);
  t.cannyLow = 33;
  t.cannyHigh = 99;
  t.inlierDistance = 1.25;
  t.minSupport = 0.7;
  applyThresholds(t, &o);
  CHECK(o.edges.cannyLow == 33);
  CHECK(o.edges.cannyHigh == 99);
  CHECK(o.validation.inlierDistance == 1.25);
  CHECK(o.selection.minSupportRing == 0.7);
  CHECK(thresholdsOf(o).minSupport == 0.7);
}

}  // namespace dockring
