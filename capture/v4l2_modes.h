// The capture modes of a V4L2 device (format, size, rates) and the choice among them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "capture/v4l2_device.h"

namespace dockring {

// One mode a device offers.
struct V4l2Mode {
  uint32_t fourcc = 0;
  int width = 0, height = 0;
  std::vector<double> fps;  // discrete rates offered for this size (empty: unknown)
};

// The capture modes of an open device, as VIDIOC_ENUM_FMT / _FRAMESIZES / _FRAMEINTERVALS
// report them (stepwise sizes are listed at their minimum, maximum and 640x480 when inside).
std::vector<V4l2Mode> enumerateModes(V4l2Device& device, int fd);

// The four-character code as text ("YUYV"); and back, 0 for text that is not four characters.
std::string fourccText(uint32_t fourcc);
uint32_t fourccFromText(const std::string& text);

// The offered mode nearest to the request (0 = no preference) and the rate nearest to `fps`.
// Formats are preferred in the order given, else YUYV, MJPG, GREY, then any.
V4l2Mode chooseMode(const std::vector<V4l2Mode>& modes, uint32_t fourcc, int width, int height,
                    double fps);

}  // namespace dockring
