// GigE Vision and USB3 Vision cameras through Aravis 0.8 (compiled only when Aravis is found).
#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "capture/frame_source.h"

typedef struct _ArvCamera ArvCamera;
typedef struct _ArvStream ArvStream;

namespace dockring {

// Aravis' own counters for the stream.
struct AravisStreamStats {
  uint64_t completed = 0;  // buffers filled whole
  uint64_t failures = 0;   // buffers lost or incomplete
  uint64_t underruns = 0;  // frames that found no free buffer
};

class AravisSource : public FrameSource {
 public:
  // Opens the camera `id` (as `dockring devices` or arv-tool list it; "Fake_1" is Aravis'
  // in-process fake camera), applies the options and readies the stream (a GigE stream's
  // socket sized for four frames). Acquisition starts at the first read, so the buffers do not
  // fill with frames taken while the rest of the run is still being set up.
  static std::unique_ptr<AravisSource> open(const std::string& id, const SourceOptions& options,
                                            std::string* error);
  ~AravisSource() override;

  ReadStatus read(Frame* frame) override;
  bool live() const override { return true; }
  double fps() const override { return fps_; }
  CameraControls* cameraControls() override { return &controls_; }

  AravisStreamStats streamStats() const;
  std::string statistics() const override;

  // The Aravis camera, for tests that drive Aravis' fake camera.
  ArvCamera* camera() const { return camera_; }

 private:
  AravisSource() = default;
  bool configure(const SourceOptions& options, std::string* error);
  bool startStream(int buffers, std::string* error);
  bool startAcquisition(std::string* error);

  ArvCamera* camera_ = nullptr;
  ArvStream* stream_ = nullptr;
  std::atomic<bool> controlLost_{false};
  double fps_ = 0;
  size_t payloadBytes_ = 0;  // size of each stream buffer
  double timeoutSeconds_ = 5;
  bool gigE_ = false;
  bool acquiring_ = false;
  bool haveLastId_ = false;
  uint64_t lastId_ = 0;
  uint64_t lastTimestampNs_ = 0;
  std::chrono::steady_clock::time_point lastFrameAt_;
  CameraControls controls_;
};

// One camera Aravis sees.
struct AravisDeviceInfo {
  std::string id, vendor, model, serial, protocol, address;
};

// The cameras Aravis finds now (GigE on every interface, USB3 Vision, and the fake camera when
// `includeFake`).
std::vector<AravisDeviceInfo> listAravisDevices(bool includeFake);

// Converts an Aravis buffer's pixels (Mono8/Mono16, Bayer 8, RGB8/BGR8) into 8-bit gray or
// BGR; empty with `error` set for a format it does not handle.
cv::Mat aravisPixelsToMat(const void* data, size_t size, int width, int height,
                          uint32_t pixelFormat, std::string* error);

}  // namespace dockring
