// The hand-over between the capture thread and the detector worker: one slot. For a live
// source the newest frame wins (an unread frame is overwritten and counted); for files and
// folders put() waits for the slot, so nothing is dropped.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <utility>

namespace dockring {

template <typename T>
class Mailbox {
 public:
  explicit Mailbox(bool newestWins) : newestWins_(newestWins) {}

  // Puts `value` in the slot. Newest-wins: replaces an unread value (counted) at once.
  // Lossless: waits until the slot is free. Returns false when the mailbox is closed.
  bool put(T value) {
    std::unique_lock<std::mutex> lock(mutex_);
    if (!newestWins_) freed_.wait(lock, [&] { return !slot_ || closed_; });
    if (closed_) return false;
    if (slot_) ++overwritten_;
    slot_ = std::move(value);
    filled_.notify_one();
    return true;
  }

  // Takes the value, waiting for one; empty once the mailbox is closed and drained.
  std::optional<T> take() {
    std::unique_lock<std::mutex> lock(mutex_);
    filled_.wait(lock, [&] { return slot_ || closed_; });
    std::optional<T> value = std::move(slot_);
    slot_.reset();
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
  mutable std::mutex mutex_;
  std::condition_variable filled_, freed_;
  std::optional<T> slot_;
  bool closed_ = false;
  int64_t overwritten_ = 0;
};

}  // namespace dockring
