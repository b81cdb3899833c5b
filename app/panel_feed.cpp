#include "app/panel_feed.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace dockring {

PanelFeed::PanelFeed(std::string source, int coastFrames, double historySeconds)
    : source_(std::move(source)), coastFrames_(coastFrames), span_(historySeconds) {}

namespace {

LockState lockState(bool found, int64_t sinceRing, int coastFrames) {
  if (found) return LockState::Locked;
  if (sinceRing < 0) return LockState::Searching;
  return sinceRing <= coastFrames ? LockState::Coasting : LockState::Lost;
}

double percentile(std::vector<float> values, double share) {
  if (values.empty()) return 0;
  const size_t k = std::min(values.size() - 1, static_cast<size_t>(share * values.size()));
  std::nth_element(values.begin(), values.begin() + k, values.end());
  return values[k];
}

}  // namespace

void PanelFeed::add(const FrameResult& r) {
  const bool found = !r.detection.ellipses.empty();
  if (found) {
    sinceRing_ = 0;
  } else if (sinceRing_ >= 0) {
    ++sinceRing_;
  }
  PanelView& v = last_;
  v.lock = lockState(found, sinceRing_, coastFrames_);
  v.framesSinceRing = sinceRing_;
  v.search = trackSearchName(r.search);
  v.source = source_;
  v.format = r.frame.image.channels() == 1 ? "gray" : "BGR";
  v.clock = frameClockName(r.frame.clock);
  v.width = r.frame.image.cols;
  v.height = r.frame.image.rows;
  v.droppedSource = r.droppedSource;
  v.droppedPipeline = r.droppedPipeline;
  v.frame = r.index;
  v.sequence = r.frame.sequence;
  v.hasRing = found;
  v.ms = r.detection.ms;
  Sample s{r.done, found, 0, 0, 0, static_cast<float>(r.latencyMs)};
  if (found) {
    const DetectedEllipse& d = r.detection.ellipses[0];
    v.ring = canonicalEllipse(d.ellipse);
    v.score = d.quality;
    v.support = d.support;
    s.x = static_cast<float>(v.ring.x);
    s.y = static_cast<float>(v.ring.y);
    s.size = static_cast<float>(v.ring.a);
  }
  v.hasPose = !r.poses.empty() && r.poses[0];
  if (v.hasPose) {
    const CirclePose& p = r.poses[0]->solutions[0].pose;
    v.rangeM = p.position.norm();
    v.tiltDeg = tiltDegrees(p);
    v.bearingXDeg = std::atan2(p.position.x(), p.position.z()) * 180 / M_PI;
    v.bearingYDeg = std::atan2(p.position.y(), p.position.z()) * 180 / M_PI;
    s.size = static_cast<float>(v.rangeM);
    sizeIsRange_ = true;
  }
  // A frame without the ring repeats the last value: the plots show the gap in the found strip.
  if (!found && !samples_.empty()) {
    s.x = samples_.back().x;
    s.y = samples_.back().y;
    s.size = samples_.back().size;
  }
  samples_.push_back(s);
  while (!samples_.empty() && r.done - samples_.front().at > span_) samples_.pop_front();
}

void PanelFeed::setStats(const PipelineStats& stats) {
  stats_ = stats;
}

PanelView PanelFeed::view(const std::string& recording, const std::string& lastSaved) const {
  PanelView v = last_;
  v.fpsIn = stats_.fpsIn;
  v.fpsProcessed = stats_.fpsProcessed;
  v.recording = recording;
  v.lastSaved = lastSaved;
  PanelHistory& h = v.history;
  h.sizeIsRange = sizeIsRange_;
  for (const Sample& s : samples_) {
    h.found.push_back(s.found ? 1.f : 0.f);
    h.centreX.push_back(s.x);
    h.centreY.push_back(s.y);
    h.size.push_back(s.size);
    h.latencyMs.push_back(s.latencyMs);
  }
  if (samples_.size() > 1) {
    h.seconds = std::chrono::duration<double>(samples_.back().at - samples_.front().at).count();
  }
  v.latencyMedianMs = percentile(h.latencyMs, 0.5);
  v.latency95Ms = percentile(h.latencyMs, 0.95);
  return v;
}

}  // namespace dockring
