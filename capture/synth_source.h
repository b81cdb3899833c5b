// The simulated docking approach of `dockring synth`, streamed live at a frame rate: the camera
// stand-in for headless runs and tests.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "capture/frame_source.h"
#include "synth/synth_sequence.h"

namespace dockring {

class SynthSource : public FrameSource {
 public:
  // `spec` is what follows "synth:": empty, or comma-separated seed=S, frames=N, negatives=K,
  // loop (start over at the end), replay=R (render R frames spread over the approach once, at
  // open, and stream those in turn: rendering a 5 MP frame takes far longer than a camera's frame
  // period, so this is how a fast camera is stood in for). Size and rate come from `options`
  // (default 640x480, 30 fps).
  static std::unique_ptr<SynthSource> open(const std::string& spec, const SourceOptions& options,
                                           std::string* error);

  ReadStatus read(Frame* frame) override;
  bool live() const override { return true; }
  double fps() const override { return fps_; }
  int64_t frameCount() const override { return loop_ ? -1 : sequence_->size(); }

  // The true ring of the frame with this sequence number (none on a negative frame).
  std::optional<Ellipse> truth(int64_t sequence) const;

 private:
  std::unique_ptr<SynthSequence> sequence_;
  std::vector<SynthFrame> replay_;  // with replay=R, the R frames streamed in turn; else empty
  double fps_ = 30;
  bool loop_ = false;
  int64_t next_ = 0;
  std::chrono::steady_clock::time_point started_;
};

}  // namespace dockring
