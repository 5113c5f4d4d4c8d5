// A client's outgoing frames, bounded: when it is full the oldest frame is dropped (and
// counted) to make room, so a slow or stalled client loses its oldest data and the writer (a
// DDS callback) never waits for it. Not thread-safe: the server guards it with the client's
// lock. Frames are recycled: pop() hands a frame's storage back on the next push().
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>

namespace rovsim::foxglove {

class FrameQueue {
 public:
  // `capacity` >= 1 frames.
  explicit FrameQueue(std::size_t capacity) : capacity_(capacity < 1 ? 1 : capacity) {}

  // A frame to fill in place; it is queued already (the oldest dropped if the queue was full).
  std::string& push() {
    if (frames_.size() == capacity_) {
      spare_.push_back(std::move(frames_.front()));
      frames_.pop_front();
      ++dropped_;
    }
    if (spare_.empty()) {
      frames_.emplace_back();
    } else {
      frames_.push_back(std::move(spare_.back()));
      spare_.pop_back();
    }
    ++pushed_;
    return frames_.back();
  }
  bool empty() const { return frames_.empty(); }
  std::size_t size() const { return frames_.size(); }
  std::size_t capacity() const { return capacity_; }
  // The oldest frame; call release_front() when it has been handed on.
  std::string& front() { return frames_.front(); }
  void release_front() {
    if (spare_.size() < kSpares) spare_.push_back(std::move(frames_.front()));
    frames_.pop_front();
  }

  std::uint64_t pushed() const { return pushed_; }
  std::uint64_t dropped() const { return dropped_; }  // overwritten before they were sent

 private:
  static constexpr std::size_t kSpares = 64;
  std::size_t capacity_;
  std::deque<std::string> frames_;
  std::deque<std::string> spare_;
  std::uint64_t pushed_ = 0;
  std::uint64_t dropped_ = 0;
};

}  // namespace rovsim::foxglove
