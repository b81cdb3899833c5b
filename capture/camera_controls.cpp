#include "capture/camera_controls.h"

#include <algorithm>

namespace dockring {

std::vector<CameraControl> CameraControls::list() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return controls_;
}

void CameraControls::request(const std::string& name, double value) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto same = std::find_if(requests_.begin(), requests_.end(),
                                 [&](const auto& r) { return r.first == name; });
  if (same != requests_.end()) {
    same->second = value;
  } else {
    requests_.emplace_back(name, value);
  }
}

std::vector<std::string> CameraControls::takeProblems() {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::exchange(problems_, {});
}

std::vector<std::pair<std::string, double>> CameraControls::takeRequests() {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::exchange(requests_, {});
}

void CameraControls::publish(std::vector<CameraControl> controls) {
  std::lock_guard<std::mutex> lock(mutex_);
  controls_ = std::move(controls);
}

void CameraControls::reportProblem(std::string problem) {
  std::lock_guard<std::mutex> lock(mutex_);
  problems_.push_back(std::move(problem));
}

bool CameraControls::pending() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return !requests_.empty();
}

}  // namespace dockring
