#include "capture/frame_id_gap.h"

#include <catch2/catch.hpp>

namespace dockring {

TEST_CASE("GigE block ids wrap from 65535 to 1 without a loss", "[frame_id]") {
  CHECK(frameIdGap(65534, 65535, true) == 0);
  CHECK(frameIdGap(65535, 1, true) == 0);
  CHECK(frameIdGap(65535, 3, true) == 2);
  CHECK(frameIdGap(65533, 2, true) == 3);  // 65534, 65535, 1 lost
  CHECK(frameIdGap(10, 12, true) == 1);
  CHECK(frameIdGap(10, 10, true) == 0);
}

TEST_CASE("plain counters count the numbers skipped", "[frame_id]") {
  CHECK(frameIdGap(0, 1, false) == 0);
  CHECK(frameIdGap(4, 7, false) == 2);
  CHECK(frameIdGap(70000, 70001, false) == 0);
  CHECK(frameIdGap(9, 3, false) == 0);  // a restarted stream is not a loss
}

}  // namespace dockring
