#include "capture/synth_source.h"

#include <algorithm>
#include <sstream>
#include <thread>

namespace dockring {

namespace {

// Parses "key=value" into an int in [lo, hi]; false when it is not one.
bool parseIntField(const std::string& value, long lo, long hi, long* out) {
  try {
    size_t used = 0;
    const long v = std::stol(value, &used);
    if (used != value.size() || v < lo || v > hi) return false;
    *out = v;
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

// The approach's frame shown as the k-th of `count` replayed frames: spread evenly over the
// approach's `size`, so that a short cycle still goes from far to near.
int spreadIndex(int k, int count, int size) {
  return static_cast<int>(static_cast<int64_t>(k) * size / count);
}

}  // namespace

std::unique_ptr<SynthSource> SynthSource::open(const std::string& spec,
                                               const SourceOptions& options, std::string* error) {
  ApproachOptions approach;
  approach.width = options.width > 0 ? options.width : 640;
  approach.height = options.height > 0 ? options.height : 480;
  bool loop = false;
  long replay = 0;
  std::stringstream fields(spec);
  std::string field;
  while (std::getline(fields, field, ',')) {
    if (field.empty()) continue;
    if (field == "loop") {
      loop = true;
      continue;
    }
    const size_t eq = field.find('=');
    const std::string key = field.substr(0, eq);
    const std::string value = eq == std::string::npos ? "" : field.substr(eq + 1);
    long v = 0;
    if (key == "seed" && parseIntField(value, 0, 0xffffffffL, &v)) {
      approach.seed = static_cast<uint32_t>(v);
    } else if (key == "frames" && parseIntField(value, 1, 1000000, &v)) {
      approach.frames = static_cast<int>(v);
    } else if (key == "negatives" && parseIntField(value, 0, 1000000, &v)) {
      approach.negatives = static_cast<int>(v);
    } else if (key == "replay" && parseIntField(value, 1, 1000, &v)) {
      replay = v;
    } else {
      *error = "bad field '" + field +
               "' (expected seed=S, frames=N, negatives=K, replay=R (1-1000) or loop)";
      return nullptr;
    }
  }
  if (approach.negatives > approach.frames) {
    *error = "negatives exceed frames";
    return nullptr;
  }
  auto source = std::unique_ptr<SynthSource>(new SynthSource);
  source->sequence_ = std::make_unique<SynthSequence>(approach);
  source->fps_ = options.fps > 0 ? options.fps : 30.0;
  source->loop_ = loop;
  const int count = static_cast<int>(std::min<long>(replay, approach.frames));
  for (int k = 0; k < count; ++k) {
    source->replay_.push_back(source->sequence_->frame(spreadIndex(k, count, approach.frames)));
  }
  source->notes_.push_back("simulated approach " + std::to_string(approach.width) + "x" +
                           std::to_string(approach.height) + ", " +
                           std::to_string(approach.frames) + " frames, seed " +
                           std::to_string(approach.seed) +
                           (replay > 0 ? ", replaying " + std::to_string(count) + " of them" : "") +
                           (loop ? ", looping" : ""));
  return source;
}

std::optional<Ellipse> SynthSource::truth(int64_t sequence) const {
  if (!replay_.empty()) return replay_[static_cast<size_t>(sequence % replay_.size())].truth;
  return sequence_->frame(static_cast<int>(sequence % sequence_->size())).truth;
}

ReadStatus SynthSource::read(Frame* frame) {
  if (!loop_ && next_ >= sequence_->size()) return ReadStatus::End;
  if (next_ == 0) started_ = std::chrono::steady_clock::now();
  // A camera exposes on its own clock: frame i is due at i / fps, however long rendering takes.
  const auto due = started_ + std::chrono::duration_cast<std::chrono::nanoseconds>(
                                  std::chrono::duration<double>(next_ / fps_));
  std::this_thread::sleep_until(due);
  if (replay_.empty()) {
    frame->image = sequence_->frame(static_cast<int>(next_ % sequence_->size())).image;
  } else {
    // A copy, as a camera's driver hands over a fresh buffer: the stored frame stays untouched
    // whatever the sinks draw on theirs.
    frame->image = replay_[static_cast<size_t>(next_ % replay_.size())].image.clone();
  }
  frame->sequence = next_;
  frame->timestamp = next_ / fps_;
  frame->clock = FrameClock::Simulated;
  frame->received = std::chrono::steady_clock::now();
  frame->droppedBefore = 0;
  ++next_;
  return ReadStatus::Frame;
}

}  // namespace dockring
