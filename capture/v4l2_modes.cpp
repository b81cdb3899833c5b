#include "capture/v4l2_modes.h"

#include <linux/videodev2.h>

#include <algorithm>
#include <cmath>

namespace dockring {

namespace {

void addRates(V4l2Device& device, int fd, V4l2Mode* mode) {
  v4l2_frmivalenum iv{};
  iv.pixel_format = mode->fourcc;
  iv.width = mode->width;
  iv.height = mode->height;
  for (iv.index = 0; xioctl(device, fd, VIDIOC_ENUM_FRAMEINTERVALS, &iv) == 0; ++iv.index) {
    if (iv.type == V4L2_FRMIVAL_TYPE_DISCRETE) {
      if (iv.discrete.numerator > 0)
        mode->fps.push_back(double(iv.discrete.denominator) / iv.discrete.numerator);
    } else {
      const v4l2_fract& fast = iv.stepwise.min;  // shortest interval
      const v4l2_fract& slow = iv.stepwise.max;
      if (fast.numerator > 0) mode->fps.push_back(double(fast.denominator) / fast.numerator);
      if (slow.numerator > 0) mode->fps.push_back(double(slow.denominator) / slow.numerator);
      break;
    }
  }
}

}  // namespace

std::string fourccText(uint32_t f) {
  std::string s;
  for (int i = 0; i < 4; ++i) {
    const char c = static_cast<char>((f >> (8 * i)) & 0xff);
    s += (c >= 32 && c < 127) ? c : '?';
  }
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

uint32_t fourccFromText(const std::string& text) {
  if (text.empty() || text.size() > 4) return 0;
  std::string t = text;
  t.resize(4, ' ');
  return v4l2_fourcc(t[0], t[1], t[2], t[3]);
}

std::vector<V4l2Mode> enumerateModes(V4l2Device& device, int fd) {
  std::vector<V4l2Mode> modes;
  v4l2_fmtdesc fmt{};
  fmt.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  for (fmt.index = 0; xioctl(device, fd, VIDIOC_ENUM_FMT, &fmt) == 0; ++fmt.index) {
    v4l2_frmsizeenum size{};
    size.pixel_format = fmt.pixelformat;
    for (size.index = 0; xioctl(device, fd, VIDIOC_ENUM_FRAMESIZES, &size) == 0; ++size.index) {
      if (size.type == V4L2_FRMSIZE_TYPE_DISCRETE) {
        modes.push_back({fmt.pixelformat, int(size.discrete.width), int(size.discrete.height), {}});
      } else {
        const auto& s = size.stepwise;
        modes.push_back({fmt.pixelformat, int(s.min_width), int(s.min_height), {}});
        if (s.min_width <= 640 && s.max_width >= 640 && s.min_height <= 480 &&
            s.max_height >= 480) {
          modes.push_back({fmt.pixelformat, 640, 480, {}});
        }
        modes.push_back({fmt.pixelformat, int(s.max_width), int(s.max_height), {}});
        break;
      }
    }
  }
  for (V4l2Mode& m : modes) addRates(device, fd, &m);
  return modes;
}

V4l2Mode chooseMode(const std::vector<V4l2Mode>& modes, uint32_t fourcc, int width, int height,
                    double fps) {
  static const uint32_t kPreferred[] = {V4L2_PIX_FMT_YUYV, V4L2_PIX_FMT_MJPEG, V4L2_PIX_FMT_GREY};
  auto formatRank = [&](uint32_t f) {
    if (fourcc != 0) return f == fourcc ? 0 : 100;
    for (int i = 0; i < 3; ++i) {
      if (f == kPreferred[i]) return i;
    }
    return 10;
  };
  const int wantW = width > 0 ? width : 640, wantH = height > 0 ? height : 480;
  V4l2Mode best;
  double bestCost = 1e18;
  for (const V4l2Mode& m : modes) {
    const double cost =
        formatRank(m.fourcc) * 1e9 + std::abs(m.width - wantW) + std::abs(m.height - wantH);
    if (cost < bestCost) {
      bestCost = cost;
      best = m;
    }
  }
  if (!best.fps.empty()) {
    const double want = fps > 0 ? fps : 30.0;
    const double rate = *std::min_element(
        best.fps.begin(), best.fps.end(),
        [&](double a, double b) { return std::abs(a - want) < std::abs(b - want); });
    best.fps = {rate};
  }
  return best;
}

}  // namespace dockring
