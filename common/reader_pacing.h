// Lets a data-sharing reader take its samples in batches instead of being woken for each one.
//
// Fast DDS wakes a data-sharing reader's thread for every sample written while that thread
// waits; on a small virtual machine a wake-up costs tens of microseconds of CPU. A reader that
// pauses when a fresh sample woke it lets the samples written meanwhile gather in the writer's
// pool (which holds the writer's history, kWriterHistoryDepth samples) and then takes them one
// after another, without waiting: one wake-up per batch. For recorders only (the monitor): a
// loop reader must answer at once.
//
// Fresh: written less than kFreshS before the callback, so the thread was waiting for it. An
// older sample is part of a batch already gathered (or of one the thread fell behind on), and
// is taken at once. The pause ends on a grid of batch_s on the clock, so that the readers of
// one process wake together. What a pause holds: that reader's thread and the reader's own
// lock, which Fast DDS also takes to add a newly discovered writer or to delete the reader,
// so both wait up to one batch. Times are seconds on the clock of the samples' source
// timestamps (the system clock; no clock in here).
#pragma once

#include <atomic>
#include <cmath>

namespace rovsim {

class ReaderPacing {
 public:
  // [s] a sample younger than this when its callback starts woke the thread.
  static constexpr double kFreshS = 0.5e-3;

  // batch_s [s]: 0 = no pause (every sample as it comes).
  void set_batch(double batch_s) { batch_s_ = batch_s; }
  bool batching() const { return batch_s_ > 0.0; }

  // A callback starts at `now` for a sample written at `written`: how long it pauses first
  // [s], 0 for none.
  double pause_for(double now, double written) const {
    const double batch = batch_s_;
    if (!(batch > 0.0) || now - written >= kFreshS) return 0.0;
    return batch - std::fmod(now, batch);
  }

 private:
  std::atomic<double> batch_s_{0.0};  // set by the owner, read by the reader's thread
};

}  // namespace rovsim
