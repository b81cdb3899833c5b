#include <catch2/catch.hpp>

#include "detector/arcs.h"

TEST_CASE("gradient quadrants follow eq. 1") {
  CHECK(dockring::gradientQuadrant(1, 1) == 0);
}
