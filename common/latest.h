// The latest value of something written by a DDS thread and read by the node's loop.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>

namespace rovsim {

template <typename T>
class Latest {
 public:
  void set(const T& value) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      value_ = value;
      ++updates_;
    }
    cv_.notify_all();
  }

  // Copies the value out; false if nothing has arrived yet.
  bool get(T& out) const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (updates_ == 0) return false;
    out = value_;
    return true;
  }

  std::uint64_t updates() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return updates_;
  }

  // Waits until more than `seen` updates have arrived or the deadline passes.
  bool wait_beyond(std::uint64_t seen, std::chrono::steady_clock::time_point deadline) {
    std::unique_lock<std::mutex> lock(mutex_);
    return cv_.wait_until(lock, deadline, [&] { return updates_ > seen; });
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  T value_{};
  std::uint64_t updates_ = 0;
};

}  // namespace rovsim
