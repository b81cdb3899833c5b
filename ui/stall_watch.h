// Notices when a stream stops taking frames. Over RTP-over-TCP a client that stops reading (or a
// server that stops sending to it) leaves the stream full: every frame after is dropped and the
// watcher's picture freezes, which the operator at the sending end would otherwise learn only
// from the run's summary.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace dockring {

class StallWatch {
 public:
  using Clock = std::chrono::steady_clock;

  // A stall is told once frames have been dropped, none taken, for `noticeSeconds`.
  explicit StallWatch(double noticeSeconds = 2.0);

  // One frame offered at `now`, taken by the stream or dropped because it was still full. A
  // notice to show, or "" when there is none: when a stall has lasted noticeSeconds, and when
  // the stream takes a frame again after a stall that was told.
  std::string frame(bool taken, Clock::time_point now);

 private:
  double noticeSeconds_;
  bool dropping_ = false;  // the last frame offered was dropped
  bool told_ = false;      // this stall's notice was given
  Clock::time_point since_;
  int64_t dropped_ = 0;  // in the stall so far
};

}  // namespace dockring
