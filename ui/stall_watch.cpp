#include "ui/stall_watch.h"

#include <cstdio>

namespace dockring {

namespace {

std::string seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f s", s);
  return text;
}

}  // namespace

StallWatch::StallWatch(double noticeSeconds) : noticeSeconds_(noticeSeconds) {}

std::string StallWatch::frame(bool taken, Clock::time_point now) {
  const double elapsed = dropping_ ? std::chrono::duration<double>(now - since_).count() : 0.0;
  if (taken) {
    const bool wasTold = told_;
    const int64_t dropped = dropped_;
    dropping_ = told_ = false;
    dropped_ = 0;
    if (!wasTold) return "";
    return "the stream takes frames again after " + seconds(elapsed) + " (" +
           std::to_string(dropped) + " dropped)";
  }
  if (!dropping_) {
    dropping_ = true;
    since_ = now;
  }
  ++dropped_;
  if (told_ || elapsed < noticeSeconds_) return "";
  told_ = true;
  return "no frame taken for " + seconds(elapsed) +
         ": a client is not reading, its picture is frozen; frames are dropped until it reads";
}

}  // namespace dockring
