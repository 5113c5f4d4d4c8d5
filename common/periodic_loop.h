// A loop at a fixed rate on absolute deadlines: no drift, no busy-waiting, no catch-up bursts.
// A tick that starts more than one period late counts as an overrun and the schedule restarts
// from now (the missed ticks are skipped, not run back to back).
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

#include "common/shutdown.h"

namespace rovsim {

struct LoopStats {
  std::uint64_t ticks = 0;
  std::uint64_t overruns = 0;
  double elapsed_s = 0.0;
  double process_cpu_s = 0.0;  // CPU time of the whole process (all threads) while it ran
  double achieved_rate_hz() const { return elapsed_s > 0.0 ? ticks / elapsed_s : 0.0; }
  // "200.0 Hz achieved (6001 ticks in 30.0 s), 0 overruns, cpu 0.42 s (1.4 % of a core)"
  std::string describe() const;
};

// User + system CPU time of this process so far [s].
double process_cpu_seconds();

class PeriodicLoop {
 public:
  PeriodicLoop(double rate_hz, ShutdownSignal& shutdown);

  // Calls tick() at every deadline until a stop is requested or tick() returns false.
  template <typename Tick>
  void run(Tick&& tick) {
    using Clock = std::chrono::steady_clock;
    const Clock::time_point start = Clock::now();
    const double cpu_start = process_cpu_seconds();
    Clock::time_point deadline = start;
    while (!shutdown_.requested()) {
      if (!tick()) break;
      ++stats_.ticks;
      deadline += period_;
      const Clock::time_point now = Clock::now();
      if (now > deadline + period_) {
        ++stats_.overruns;
        deadline = now;
      }
      if (shutdown_.wait_until(deadline)) break;
    }
    stats_.elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
    stats_.process_cpu_s = process_cpu_seconds() - cpu_start;
  }

  const LoopStats& stats() const { return stats_; }
  double period_s() const { return std::chrono::duration<double>(period_).count(); }

 private:
  std::chrono::steady_clock::duration period_;
  ShutdownSignal& shutdown_;
  LoopStats stats_;
};

}  // namespace rovsim
