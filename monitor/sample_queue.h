// Hands samples from the DDS callbacks to a thread of their own, in arrival order (issue 19).
//
// A recorder's work per sample (CSV text, metrics, MCAP) used to run inside the callback, and in
// a container that callback runs inside the loop's own write(): the plant waited for the record
// before its next step. Here the callback only copies the sample into a queue; one worker thread
// takes them in the order they came and hands each to `handle`. One queue for every topic keeps
// the order across topics too, so what the recorder computes is what it computed in the callback.
//
// The worker wakes every `wake_every_s` [s, wall] or when kWakeAt samples wait, whichever is
// first: no system call per sample on the loop's thread. wake_every_s = 0: no worker; push()
// handles the sample itself, on the caller's thread (the recorder in real time, where nothing
// waits on its thread and a thread per recorder would only add wake-ups to a fleet).
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <variant>

namespace rovsim {

template <typename... Samples>
class SampleQueue {
 public:
  using Item = std::variant<Samples...>;
  using Handler = std::function<void(const Item&)>;

  static constexpr std::size_t kWakeAt = 64;

  SampleQueue(Handler handle, double wake_every_s)
      : handle_(std::move(handle)),
        wake_every_(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
            std::chrono::duration<double>(wake_every_s))),
        inline_(wake_every_s <= 0.0) {
    if (!inline_) worker_ = std::thread([this] { work(); });
  }
  ~SampleQueue() { stop(); }
  SampleQueue(const SampleQueue&) = delete;
  SampleQueue& operator=(const SampleQueue&) = delete;

  // Any thread. After stop(), samples are dropped.
  template <typename Sample>
  void push(const Sample& sample) {
    std::unique_lock<std::mutex> lock(mutex_);
    if (stopping_) return;
    if (inline_) {
      // Not under mutex_: the handler may write to DDS, whose delivery in this process can come
      // back here (a sample that answers it). Concurrent callers are the handler's to order.
      lock.unlock();
      handle_(Item(std::in_place_type<Sample>, sample));
      return;
    }
    items_.emplace_back(std::in_place_type<Sample>, sample);
    if (items_.size() == kWakeAt) {
      lock.unlock();
      wake_.notify_one();
    }
  }

  // Blocks until every sample pushed before the call has been handled.
  void flush() {
    std::unique_lock<std::mutex> lock(mutex_);
    if (inline_) return;
    const std::uint64_t target = pushed_total_locked();
    ++flushing_;
    wake_.notify_one();
    handled_cv_.wait(lock, [&] { return handled_ >= target || stopped_; });
    --flushing_;
  }

  // Handles what is queued, then ends the worker. Idempotent.
  void stop() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (stopping_) return;
      stopping_ = true;
    }
    wake_.notify_one();
    if (worker_.joinable()) worker_.join();
  }

 private:
  std::uint64_t pushed_total_locked() const { return taken_ + items_.size(); }

  void work() {
    std::deque<Item> batch;
    std::unique_lock<std::mutex> lock(mutex_);
    while (true) {
      wake_.wait_for(lock, wake_every_,
                     [&] { return stopping_ || flushing_ > 0 || items_.size() >= kWakeAt; });
      batch.swap(items_);
      taken_ += batch.size();
      const bool last = stopping_;
      lock.unlock();
      for (const Item& item : batch) handle_(item);
      lock.lock();
      handled_ += batch.size();
      batch.clear();
      handled_cv_.notify_all();
      if (last && items_.empty()) break;
    }
    stopped_ = true;
    handled_cv_.notify_all();
  }

  Handler handle_;
  std::chrono::steady_clock::duration wake_every_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable handled_cv_;
  std::deque<Item> items_;
  std::uint64_t taken_ = 0;    // samples the worker has taken from items_
  std::uint64_t handled_ = 0;  // of those, handled
  int flushing_ = 0;           // callers waiting in flush()
  bool stopping_ = false;
  bool stopped_ = false;
  bool inline_;
  std::thread worker_;  // started once the members above exist
};

}  // namespace rovsim
