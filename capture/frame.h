// One captured frame and where it came from: what every FrameSource hands the pipeline.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

#include <opencv2/core.hpp>

namespace dockring {

// The clock a source timestamp is on.
enum class FrameClock {
  None,       // the source gives no time: only the host receive time is known
  Monotonic,  // the driver's CLOCK_MONOTONIC (V4L2)
  Camera,     // the camera's own tick counter (GigE/USB3 Vision), not related to the host
  Container,  // the presentation time in a video file
  Simulated,  // frame index / nominal rate of a synthetic or still-image source
};

// The clock's name as written in the detections file.
const char* frameClockName(FrameClock clock);

struct Frame {
  cv::Mat image;         // 8-bit gray or BGR, owned by the frame
  int64_t sequence = 0;  // the source's own frame number (driver sequence, camera frame id)
  double timestamp = 0;  // seconds on `clock`
  FrameClock clock = FrameClock::None;
  std::chrono::steady_clock::time_point received;  // host time it left the source
  int64_t droppedBefore = 0;  // frames the source lost just before this one (sequence gaps)
  std::string name;           // the image's path for still images, else empty
};

}  // namespace dockring
