#include "capture/reconnecting_source.h"

#include <cstdio>
#include <thread>
#include <utility>

namespace dockring {

namespace {

using Clock = std::chrono::steady_clock;

std::string seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f s", s);
  return text;
}

}  // namespace

ReconnectingSource::ReconnectingSource(std::unique_ptr<FrameSource> first, Opener reopen,
                                       double giveUpSeconds, EventSink onEvent,
                                       std::chrono::milliseconds retryPeriod)
    : source_(std::move(first)),
      reopen_(std::move(reopen)),
      giveUpSeconds_(giveUpSeconds),
      onEvent_(std::move(onEvent)),
      retryPeriod_(retryPeriod),
      fps_(source_ ? source_->fps() : 0) {
  if (source_) notes_ = source_->notes();
}

bool ReconnectingSource::relayControls() {
  CameraControls* inner = source_->cameraControls();
  if (inner == nullptr) return false;
  const std::vector<std::pair<std::string, double>> requests = controls_.takeRequests();
  for (const auto& [name, value] : requests) inner->request(name, value);
  for (std::string& problem : inner->takeProblems()) controls_.reportProblem(std::move(problem));
  return !requests.empty();
}

ReadStatus ReconnectingSource::read(Frame* frame) {
  if (!source_) return waitForCamera(frame);
  // The camera's values change only when it applies requests, or when it is a new camera.
  const bool republish = relayControls() || freshCamera_;
  const ReadStatus status = source_->read(frame);
  if (CameraControls* inner = source_->cameraControls(); inner && republish) {
    controls_.publish(inner->list());
    freshCamera_ = false;
  }
  if (status != ReadStatus::Error) return status;
  lostReason_ = source_->error();
  lastStatistics_ = source_->statistics();
  source_.reset();  // the old camera's buffers and threads go before the new one opens
  lostAt_ = Clock::now();
  lastTry_ = lostAt_;
  onEvent_(lostReason_ + "; reconnecting for up to " + seconds(giveUpSeconds_));
  return waitForCamera(frame);
}

ReadStatus ReconnectingSource::waitForCamera(Frame* frame) {
  frame->image.release();
  const Clock::time_point now = Clock::now();
  const double away = std::chrono::duration<double>(now - lostAt_).count();
  if (away > giveUpSeconds_) {
    return fail(lostReason_ + "; not back within " + seconds(giveUpSeconds_));
  }
  if (now - lastTry_ < retryPeriod_) {
    std::this_thread::sleep_for(
        std::min<Clock::duration>(std::chrono::milliseconds(100), retryPeriod_ - (now - lastTry_)));
    return ReadStatus::Frame;
  }
  lastTry_ = now;
  std::string error;
  source_ = reopen_(&error);
  if (!source_) return ReadStatus::Frame;
  ++reconnections_;
  freshCamera_ = true;
  onEvent_("reconnected after " +
           seconds(std::chrono::duration<double>(Clock::now() - lostAt_).count()));
  return ReadStatus::Frame;  // the next read takes the new camera's first frame
}

std::string ReconnectingSource::statistics() const {
  const std::string inner = source_ ? source_->statistics() : lastStatistics_;
  const std::string count = "reconnections " + std::to_string(reconnections_);
  return inner.empty() ? count : inner + ", " + count;
}

}  // namespace dockring
