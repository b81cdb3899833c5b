// The hand-over between the capture thread and the detector worker: a few slots, taken oldest
// first. For a live source the newest frame wins (when every slot is full the oldest unread
// frame is dropped and counted); for files and folders put() waits for a slot, so nothing is
// dropped.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <utility>

namespace dockring {

template <typename T>
class Mailbox {
 public:
  // `slots` >= 1: one keeps latency lowest; more absorb a worker's occasional slow frame.
  explicit Mailbox(bool newestWins, size_t slots = 1)
      : newestWins_(newestWins), slots_(slots < 1 ? 1 : slots) {}

  // Puts `value` in a slot. Newest-wins: when all are full, drops the oldest (counted) at once.
  // Lossless: waits until a slot is free. Returns false when the mailbox is closed.
  bool put(T value) {
    std::unique_lock<std::mutex> lock(mutex_);
    if (!newestWins_) freed_.wait(lock, [&] { return items_.size() < slots_ || closed_; });
    if (closed_) return false;
    if (items_.size() >= slots_) {
      items_.pop_front();
      ++overwritten_;
    }
    items_.push_back(std::move(value));
    filled_.notify_one();
    return true;
  }

  // Takes the oldest value, waiting for one; empty once the mailbox is closed and drained.
  std::optional<T> take() {
    std::unique_lock<std::mutex> lock(mutex_);
    filled_.wait(lock, [&] { return !items_.empty() || closed_; });
    if (items_.empty()) return std::nullopt;
    std::optional<T> value = std::move(items_.front());
    items_.pop_front();
    freed_.notify_one();
    return value;
  }

  // No more puts; take() returns what is left, then nothing.
  void close() {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
    filled_.notify_all();
    freed_.notify_all();
  }

  // Values replaced before they were taken.
  int64_t overwritten() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return overwritten_;
  }

 private:
  const bool newestWins_;
  const size_t slots_;
  mutable std::mutex mutex_;
  std::condition_variable filled_, freed_;
  std::deque<T> items_;
  bool closed_ = false;
  int64_t overwritten_ = 0;
};

}  // namespace dockring
