// Lets a data-sharing reader take its samples in batches instead of being woken for each one.
//
// Fast DDS wakes a data-sharing reader's thread for every sample written while that thread
// waits; on a small virtual machine a wake-up costs tens of microseconds of CPU. A reader that
// pauses when it is woken lets the samples written meanwhile gather in the writer's pool (which
// holds the writer's history, kWriterHistoryDepth samples) and then takes them one after
// another without waiting: one wake-up per batch. For recorders only (the monitor): a loop
// reader must answer at once.
//
// A callback that starts less than kIdleGapS after the previous one returned is part of a batch
// and does not pause. The pause ends on a grid of batch_s on the steady clock, so that the
// readers of one process wake together. Times are seconds on the steady clock (no clock in here).
#pragma once

#include <atomic>
#include <cmath>
#include <limits>

namespace rovsim {

class ReaderPacing {
 public:
  // [s] a shorter gap between two callbacks means the thread never waited in between.
  static constexpr double kIdleGapS = 100e-6;

  // batch_s [s]: 0 = no pause (every sample as it comes).
  void set_batch(double batch_s) { batch_s_ = batch_s; }
  double batch_s() const { return batch_s_; }

  // A callback starts at `now`: how long it pauses first [s], 0 for none.
  double pause_at(double now) const {
    const double batch = batch_s_;
    if (!(batch > 0.0) || now - last_return_ < kIdleGapS) return 0.0;
    return batch - std::fmod(now, batch);
  }
  // The callback returned at `now`.
  void returned(double now) { last_return_ = now; }

 private:
  std::atomic<double> batch_s_{0.0};  // set by the owner, read by the reader's thread
  double last_return_ = -std::numeric_limits<double>::infinity();
};

}  // namespace rovsim
