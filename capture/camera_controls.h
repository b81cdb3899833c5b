// The settings a live camera offers while it runs (exposure, gain, auto exposure, frame rate,
// or whatever a V4L2 driver lists), shared between the thread that reads frames and another
// that shows them and asks for changes (the window's panel). The reading thread applies the
// requests between frames, so the device is only ever touched from that thread.
#pragma once

#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace dockring {

// One setting, with its range and the value last read back from the device.
struct CameraControl {
  std::string name;  // V4L2: v4l2-ctl's key ("exposure_time_absolute"); Aravis: the feature
  double minimum = 0, maximum = 0, step = 1, value = 0;
  bool onOff = false;  // a switch (auto exposure): 0 or 1
};

class CameraControls {
 public:
  // What the device reported last.
  std::vector<CameraControl> list() const;
  // Asks for `name` = `value`; a later request for the same name replaces one not yet applied.
  void request(const std::string& name, double value);
  // Lines telling of requests the device refused ("Gain: out of range [0, 10]"), taken once.
  std::vector<std::string> takeProblems();

  // The reading thread: the requests to apply now, oldest first.
  std::vector<std::pair<std::string, double>> takeRequests();
  // The reading thread: the device's controls after applying them, and any refusal.
  void publish(std::vector<CameraControl> controls);
  void reportProblem(std::string problem);
  // True when requests wait (cheap: the reading thread asks before every frame).
  bool pending() const;

 private:
  mutable std::mutex mutex_;
  std::vector<CameraControl> controls_;
  std::vector<std::pair<std::string, double>> requests_;
  std::vector<std::string> problems_;
};

}  // namespace dockring
