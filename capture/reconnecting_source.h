// A live source that survives its camera going away: when a read fails, the camera is opened
// again once a second until it answers or the give-up time has passed (`run --reconnect`).
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <string>

#include "capture/frame_source.h"

namespace dockring {

class ReconnectingSource : public FrameSource {
 public:
  // Opens the camera again; null with `error` set when it is not there (yet).
  using Opener = std::function<std::unique_ptr<FrameSource>(std::string* error)>;
  // Told of each loss ("camera lost (...); reconnecting for up to 30 s") and each reconnection.
  using EventSink = std::function<void(const std::string& event)>;

  // `first` is the source already open; `retryPeriod` spaces the attempts.
  ReconnectingSource(std::unique_ptr<FrameSource> first, Opener reopen, double giveUpSeconds,
                     EventSink onEvent,
                     std::chrono::milliseconds retryPeriod = std::chrono::milliseconds(1000));

  // While reconnecting, returns Frame with an empty image ("nothing yet") every ~100 ms, so a
  // stop request is noticed; Error once the give-up time has passed without a camera.
  ReadStatus read(Frame* frame) override;
  bool live() const override { return true; }
  double fps() const override { return fps_; }
  std::string statistics() const override;
  // The camera's controls, kept across reconnections (requests wait for the camera's return).
  CameraControls* cameraControls() override { return &controls_; }

  int reconnections() const { return reconnections_; }

 private:
  ReadStatus waitForCamera(Frame* frame);
  // Hands requests to the camera and its refusals back; true when there were requests.
  bool relayControls();

  std::unique_ptr<FrameSource> source_;
  Opener reopen_;
  double giveUpSeconds_;
  EventSink onEvent_;
  std::chrono::milliseconds retryPeriod_;
  double fps_ = 0;
  std::string lostReason_, lastStatistics_;
  std::chrono::steady_clock::time_point lostAt_, lastTry_;
  int reconnections_ = 0;
  CameraControls controls_;
  bool freshCamera_ = true;  // its controls not published yet
};

}  // namespace dockring
