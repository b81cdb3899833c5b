#include "capture/v4l2_controls.h"

#include <linux/videodev2.h>

#include <cctype>
#include <cerrno>
#include <cstring>

namespace dockring {

namespace {

// The usual names of the controls the command line sets, whatever the driver calls them.
uint32_t wellKnownControl(const std::string& key) {
  if (key == "gain") return V4L2_CID_GAIN;
  if (key == "auto_exposure" || key == "exposure_auto") return V4L2_CID_EXPOSURE_AUTO;
  if (key == "exposure_time_absolute" || key == "exposure_absolute")
    return V4L2_CID_EXPOSURE_ABSOLUTE;
  return 0;
}

// Walks the controls with V4L2_CTRL_FLAG_NEXT_CTRL; `visit` returns true to stop.
template <typename Visit>
void forEachControl(V4l2Device& device, int fd, Visit visit) {
  v4l2_queryctrl q{};
  q.id = V4L2_CTRL_FLAG_NEXT_CTRL;
  while (xioctl(device, fd, VIDIOC_QUERYCTRL, &q) == 0) {
    if (!(q.flags & V4L2_CTRL_FLAG_DISABLED) && q.type != V4L2_CTRL_TYPE_CTRL_CLASS && visit(q))
      return;
    q.id |= V4L2_CTRL_FLAG_NEXT_CTRL;
  }
}

bool parseValue(const std::string& text, long* out) {
  if (text == "true" || text == "on") return *out = 1, true;
  if (text == "false" || text == "off") return *out = 0, true;
  try {
    size_t used = 0;
    *out = std::stol(text, &used);
    return used == text.size();
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

std::string v4l2ControlKey(const std::string& driverName) {
  std::string key;
  for (unsigned char c : driverName) {
    if (std::isalnum(c)) {
      key += static_cast<char>(std::tolower(c));
    } else if (!key.empty() && key.back() != '_') {
      key += '_';
    }
  }
  while (!key.empty() && key.back() == '_') key.pop_back();
  return key;
}

std::vector<std::string> listV4l2Controls(V4l2Device& device, int fd) {
  std::vector<std::string> keys;
  forEachControl(device, fd, [&](const v4l2_queryctrl& q) {
    keys.push_back(v4l2ControlKey(reinterpret_cast<const char*>(q.name)));
    return false;
  });
  return keys;
}

std::vector<CameraControl> readV4l2Controls(V4l2Device& device, int fd) {
  std::vector<CameraControl> controls;
  forEachControl(device, fd, [&](const v4l2_queryctrl& q) {
    const bool onOff = q.type == V4L2_CTRL_TYPE_BOOLEAN;
    if (!onOff && q.type != V4L2_CTRL_TYPE_INTEGER && q.type != V4L2_CTRL_TYPE_MENU) return false;
    if (q.flags & V4L2_CTRL_FLAG_READ_ONLY) return false;
    v4l2_control c{};
    c.id = q.id;
    if (xioctl(device, fd, VIDIOC_G_CTRL, &c) < 0) return false;
    CameraControl control;
    control.name = v4l2ControlKey(reinterpret_cast<const char*>(q.name));
    control.minimum = q.minimum;
    control.maximum = q.maximum;
    control.step = q.step > 0 ? q.step : 1;
    control.value = c.value;
    control.onOff = onOff;
    controls.push_back(control);
    return false;
  });
  return controls;
}

std::string setV4l2Control(V4l2Device& device, int fd, const std::string& name,
                           const std::string& value) {
  long v = 0;
  if (!parseValue(value, &v)) return "the value is not an integer or true/false";
  const std::string key = v4l2ControlKey(name);
  v4l2_queryctrl found{};
  bool have = false;
  if (const uint32_t id = wellKnownControl(key)) {
    found.id = id;
    have = xioctl(device, fd, VIDIOC_QUERYCTRL, &found) == 0 &&
           !(found.flags & V4L2_CTRL_FLAG_DISABLED);
  }
  if (!have) {
    forEachControl(device, fd, [&](const v4l2_queryctrl& q) {
      if (v4l2ControlKey(reinterpret_cast<const char*>(q.name)) != key) return false;
      found = q;
      return have = true;
    });
  }
  if (!have) {
    std::string known;
    for (const std::string& k : listV4l2Controls(device, fd))
      known += (known.empty() ? "" : ", ") + k;
    return "no such control (the device has: " + (known.empty() ? "none" : known) + ")";
  }
  if (found.flags & V4L2_CTRL_FLAG_READ_ONLY) return "the control is read-only";
  if (v < found.minimum || v > found.maximum) {
    return "out of range [" + std::to_string(found.minimum) + ", " + std::to_string(found.maximum) +
           "]";
  }
  v4l2_control c{};
  c.id = found.id;
  c.value = static_cast<int32_t>(v);
  if (xioctl(device, fd, VIDIOC_S_CTRL, &c) < 0) {
    return std::string("the driver refused it (") + std::strerror(errno) + ")";
  }
  return "";
}

}  // namespace dockring
