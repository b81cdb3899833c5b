// A stream that stops taking frames is told once it has been full for the notice time, and
// again when it takes frames; short runs of drops (a slow moment) are not told.
#include <catch2/catch.hpp>

#include "ui/stall_watch.h"

namespace {

using dockring::StallWatch;
using std::chrono::milliseconds;

}  // namespace

TEST_CASE("a stream full for the notice time is told once, and its end with the drops", "[ui]") {
  StallWatch watch(2.0);
  const StallWatch::Clock::time_point t0{};
  CHECK(watch.frame(true, t0).empty());
  // Dropped every 100 ms from 0.1 s: nothing said before 2 s of drops.
  std::string told;
  int toldAt = -1;
  for (int k = 1; k <= 40; ++k) {
    const std::string notice = watch.frame(false, t0 + milliseconds(100 * k));
    if (notice.empty()) continue;
    CHECK(told.empty());  // once
    told = notice;
    toldAt = k;
  }
  CHECK(toldAt == 21);  // the drop at 2.1 s, 2.0 s after the first
  CHECK(told.find("no frame taken for 2.0 s") != std::string::npos);
  const std::string again = watch.frame(true, t0 + milliseconds(4200));
  CHECK(again == "the stream takes frames again after 4.1 s (40 dropped)");
  CHECK(watch.frame(true, t0 + milliseconds(4300)).empty());
}

TEST_CASE("drops that end before the notice time are not told", "[ui]") {
  StallWatch watch(2.0);
  const StallWatch::Clock::time_point t0{};
  for (int round = 0; round < 3; ++round) {
    const auto start = t0 + milliseconds(3000 * round);
    for (int k = 0; k < 19; ++k) CHECK(watch.frame(false, start + milliseconds(100 * k)).empty());
    CHECK(watch.frame(true, start + milliseconds(1900)).empty());
  }
}
