// A V4L2 camera (/dev/videoN) through libv4l2: capability check, format negotiation to the
// nearest supported mode, MMAP streaming over a buffer ring, conversion of every pixel format
// libv4lconvert knows to BGR, controls, driver timestamps and sequence gaps.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "capture/frame_source.h"
#include "capture/v4l2_device.h"
#include "capture/v4l2_modes.h"

struct v4lconvert_data;

namespace dockring {

class V4l2Source : public FrameSource {
 public:
  // Opens `path` through `device` (null: the real libv4l2 device).
  static std::unique_ptr<V4l2Source> open(const std::string& path, const SourceOptions& options,
                                          std::unique_ptr<V4l2Device> device, std::string* error);
  ~V4l2Source() override;

  ReadStatus read(Frame* frame) override;
  bool live() const override { return true; }
  double fps() const override { return fps_; }
  CameraControls* cameraControls() override { return &controls_; }

  // The format being streamed.
  const V4l2Mode& mode() const { return mode_; }

 private:
  V4l2Source() = default;
  bool negotiate(const SourceOptions& options, std::string* error);
  bool applyControls(const SourceOptions& options, std::string* error);
  bool startStreaming(int buffers, std::string* error);
  bool convert(const uint8_t* data, size_t size, cv::Mat* out, std::string* error);
  // Sets what was asked through controls_ and publishes the device's controls anew.
  void applyControlRequests();

  struct Mapped {
    void* start = nullptr;
    size_t length = 0;
  };

  std::unique_ptr<V4l2Device> device_;
  int fd_ = -1;
  v4lconvert_data* convert_ = nullptr;
  std::vector<Mapped> buffers_;
  bool streaming_ = false;
  V4l2Mode mode_;
  uint32_t bytesPerLine_ = 0, sizeImage_ = 0;
  double fps_ = 0;
  double timeoutSeconds_ = 5;
  bool haveLastSequence_ = false;
  uint32_t lastSequence_ = 0;
  std::chrono::steady_clock::time_point lastFrameAt_;
  CameraControls controls_;
};

// One V4L2 device and its modes, for `dockring devices`.
struct V4l2DeviceInfo {
  std::string path, card, driver, bus;
  bool capture = false;  // a video capture device with streaming I/O
  std::vector<V4l2Mode> modes;
};

// Every /dev/video* node (through `device`), capture or not.
std::vector<V4l2DeviceInfo> listV4l2Devices(V4l2Device& device, const std::string& dir = "/dev");

}  // namespace dockring
