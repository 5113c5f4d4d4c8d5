// One writer per loop topic. The first writer a reader hears becomes the topic's source; the
// samples of any other writer are dropped and counted, and each such writer is reported once.
// When the source has been silent for release_after_s (it died, or was restarted: a restarted
// process is a new writer), the next writer heard takes over, and that is reported too.
// accept_any turns the lock off (every writer steers; the way to let a second writer in).
//
// Times are seconds on any monotonic clock; writers are named by their 16-byte DDS GUID.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace rovsim {

class WriterLock {
 public:
  using WriterId = std::array<std::uint8_t, 16>;
  enum class Verdict {
    kAccepted,  // from the source
    kFirst,     // the first writer ever heard: now the source
    kTakeover,  // a writer heard after the source's silence: now the source
    kForeign,   // the first sample of another writer: dropped (report it)
    kDropped,   // a further sample of a writer already reported: dropped
  };

  WriterLock(double release_after_s, bool accept_any)
      : release_after_s_(release_after_s), accept_any_(accept_any) {}

  Verdict offer(const WriterId& writer, double now) {
    if (accept_any_) return Verdict::kAccepted;
    if (!has_source_) {
      take(writer, now);
      return Verdict::kFirst;
    }
    if (writer == source_) {
      last_ = now;
      return Verdict::kAccepted;
    }
    if (now - last_ > release_after_s_) {
      previous_ = source_;
      take(writer, now);
      return Verdict::kTakeover;
    }
    ++dropped_;
    if (std::find(foreign_.begin(), foreign_.end(), writer) != foreign_.end()) {
      return Verdict::kDropped;
    }
    foreign_.push_back(writer);  // once per foreign writer: no allocation on later samples
    return Verdict::kForeign;
  }

  bool accept_any() const { return accept_any_; }
  double release_after_s() const { return release_after_s_; }
  const WriterId& source() const { return source_; }
  const WriterId& previous_source() const { return previous_; }  // before the last takeover
  std::uint64_t dropped() const { return dropped_; }             // samples of other writers
  std::size_t foreign_writers() const { return foreign_.size(); }

 private:
  void take(const WriterId& writer, double now) {
    source_ = writer;
    has_source_ = true;
    last_ = now;
    foreign_.erase(std::remove(foreign_.begin(), foreign_.end(), writer), foreign_.end());
  }

  double release_after_s_;
  bool accept_any_;
  bool has_source_ = false;
  WriterId source_{};
  WriterId previous_{};
  double last_ = 0.0;
  std::uint64_t dropped_ = 0;
  std::vector<WriterId> foreign_;
};

}  // namespace rovsim
