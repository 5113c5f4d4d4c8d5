// Commands handed from a DDS thread to the thread that runs a node's loop, which polls once per
// step. An empty queue costs that step one atomic load and no lock, so a node can poll it on the
// lockstep path; the lock is taken only when something was pushed (rarely: live commands).
#pragma once

#include <atomic>
#include <mutex>
#include <vector>

namespace rovsim {

template <typename T>
class CommandQueue {
 public:
  void push(const T& value) {
    std::lock_guard<std::mutex> lock(mutex_);
    items_.push_back(value);
    pending_.store(true, std::memory_order_release);
  }

  // Moves every queued item, oldest first, into `out` (which is cleared first). Returns false,
  // without locking, when nothing is queued.
  bool take_all(std::vector<T>& out) {
    out.clear();
    if (!pending_.load(std::memory_order_acquire)) return false;
    std::lock_guard<std::mutex> lock(mutex_);
    out.swap(items_);
    pending_.store(false, std::memory_order_relaxed);
    return !out.empty();
  }

  // The newest item only, dropping older ones (for states where only the latest counts).
  bool take_latest(T& out) {
    if (!pending_.load(std::memory_order_acquire)) return false;
    std::lock_guard<std::mutex> lock(mutex_);
    if (items_.empty()) return false;
    out = items_.back();
    items_.clear();
    pending_.store(false, std::memory_order_relaxed);
    return true;
  }

 private:
  std::mutex mutex_;
  std::vector<T> items_;
  std::atomic<bool> pending_{false};
};

}  // namespace rovsim
