#include "capture/aravis_controls.h"

#include <arv.h>

namespace dockring {

namespace {

// A control from a bounds and a value getter, when both answer without error.
template <typename Bounds, typename Value>
void addBounded(ArvCamera* camera, const char* name, Bounds bounds, Value value,
                std::vector<CameraControl>* out) {
  GError* error = nullptr;
  CameraControl c;
  c.name = name;
  bounds(camera, &c.minimum, &c.maximum, &error);
  if (error == nullptr) c.value = value(camera, &error);
  if (error != nullptr) {
    g_clear_error(&error);
    return;
  }
  c.step = 0;  // continuous
  out->push_back(c);
}

std::string outOfBounds(const std::vector<CameraControl>& controls, const std::string& name,
                        double value) {
  for (const CameraControl& c : controls) {
    if (c.name != name) continue;
    if (value < c.minimum || value > c.maximum) {
      return "out of range [" + std::to_string(c.minimum) + ", " + std::to_string(c.maximum) + "]";
    }
    return "";
  }
  return "the camera has no such control";
}

}  // namespace

std::vector<CameraControl> readAravisControls(ArvCamera* camera) {
  std::vector<CameraControl> controls;
  addBounded(camera, "ExposureTime", arv_camera_get_exposure_time_bounds,
             arv_camera_get_exposure_time, &controls);
  addBounded(camera, "Gain", arv_camera_get_gain_bounds, arv_camera_get_gain, &controls);
  GError* error = nullptr;
  if (arv_camera_is_exposure_auto_available(camera, &error) && error == nullptr) {
    const ArvAuto mode = arv_camera_get_exposure_time_auto(camera, &error);
    if (error == nullptr) {
      CameraControl c;
      c.name = "ExposureAuto";
      c.maximum = 1;
      c.value = mode == ARV_AUTO_OFF ? 0 : 1;
      c.onOff = true;
      controls.push_back(c);
    }
  }
  g_clear_error(&error);
  addBounded(camera, "AcquisitionFrameRate", arv_camera_get_frame_rate_bounds,
             arv_camera_get_frame_rate, &controls);
  return controls;
}

std::string setAravisControl(ArvCamera* camera, const std::vector<CameraControl>& controls,
                             const std::string& name, double value) {
  if (const std::string problem = outOfBounds(controls, name, value); !problem.empty()) {
    return problem;
  }
  GError* error = nullptr;
  if (name == "ExposureTime") {
    arv_camera_set_exposure_time(camera, value, &error);
  } else if (name == "Gain") {
    arv_camera_set_gain(camera, value, &error);
  } else if (name == "ExposureAuto") {
    arv_camera_set_exposure_time_auto(camera, value != 0 ? ARV_AUTO_CONTINUOUS : ARV_AUTO_OFF,
                                      &error);
  } else if (name == "AcquisitionFrameRate") {
    arv_camera_set_frame_rate(camera, value, &error);
  }
  if (error == nullptr) return "";
  const std::string why = std::string("the camera refused it (") + error->message + ")";
  g_clear_error(&error);
  return why;
}

}  // namespace dockring
