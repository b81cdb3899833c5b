// V4L2 controls by name: "gain", "auto_exposure", or any control's name as the driver lists it,
// lower-cased with non-alphanumerics as '_' ("White Balance Temperature" ->
// white_balance_temperature), the names v4l2-ctl uses.
#pragma once

#include <string>
#include <vector>

#include "capture/camera_controls.h"
#include "capture/v4l2_device.h"

namespace dockring {

// The driver's control name in that spelling.
std::string v4l2ControlKey(const std::string& driverName);

// Sets control `name` to `value` (an integer, or true/false). Returns "" or the reason it
// could not be set (unknown control, value out of range, refused by the driver).
std::string setV4l2Control(V4l2Device& device, int fd, const std::string& name,
                           const std::string& value);

// The keys of every control the device offers.
std::vector<std::string> listV4l2Controls(V4l2Device& device, int fd);

// Every integer, boolean and menu control the device offers (the others cannot be turned),
// with its range and current value.
std::vector<CameraControl> readV4l2Controls(V4l2Device& device, int fd);

}  // namespace dockring
