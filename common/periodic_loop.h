// A loop at a fixed rate on absolute deadlines: no drift, no busy-waiting, no catch-up bursts.
// A tick that starts more than one period late counts as an overrun and the schedule restarts
// from now (the missed ticks are skipped, not run back to back).
//
// Alone (a node in a process of its own) the calling thread sleeps to each deadline and runs the
// ticks. In a container (rov_sim) the loop is a task of the container's SharedTimer
// (common/shared_timer.h): the timer's one thread runs every component's ticks, each loop's
// deadlines after its first on the timer's grid, and the calling thread only waits for the loop
// to end (issue 32: a fleet's vehicles had a thread and a wake-up per deadline each).
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <string>

#include "common/shared_timer.h"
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
  using Clock = std::chrono::steady_clock;
  using Tick = std::function<bool()>;

  // `timer`: the container's (see the top); nullptr: the calling thread runs the ticks.
  PeriodicLoop(double rate_hz, ShutdownSignal& shutdown, SharedTimer* timer = nullptr);
  ~PeriodicLoop();
  PeriodicLoop(const PeriodicLoop&) = delete;
  PeriodicLoop& operator=(const PeriodicLoop&) = delete;

  // Calls tick() at every deadline, the first at once, until a stop is requested or tick()
  // returns false; then returns. Once per loop.
  void run(Tick tick) { run(std::move(tick), {}, {}); }
  // The same, but each tick first waits for its input: until ready() holds or until the time
  // wait_end() gives at the tick's deadline, whichever comes first (a wait_end() already past:
  // no wait). input_arrived() tells the loop that ready() may hold now. On a shared timer the
  // wait holds no thread: the timer runs the other loops meanwhile.
  void run(Tick tick, std::function<bool()> ready, std::function<Clock::time_point()> wait_end);
  // Any thread: the input a tick may be waiting for has come.
  void input_arrived();

  const LoopStats& stats() const { return stats_; }
  double period_s() const { return std::chrono::duration<double>(period_).count(); }

 private:
  void run_alone();
  void run_on_timer();
  // On the timer's thread: the task (shared_timer.h); returns when it is due next.
  Clock::time_point fire();
  Clock::time_point fire_tick();
  // After a tick: the next deadline, counting an overrun.
  void schedule_next();
  void finish();

  Clock::duration period_;
  ShutdownSignal& shutdown_;
  SharedTimer* timer_;
  LoopStats stats_;
  Tick tick_;
  std::function<bool()> ready_;  // empty: no input to wait for
  std::function<Clock::time_point()> wait_end_;
  Clock::time_point deadline_;
  // On the timer: the next deadline is not on the grid yet (the first tick, after an overrun).
  bool off_grid_ = true;
  std::mutex input_mutex_;  // alone: the input wait; on the timer: task_ for input_arrived()
  std::condition_variable input_cv_;
  std::atomic<bool> awaiting_{false};  // on the timer: a tick waits for its input
  Clock::time_point await_end_;
  std::atomic<bool> finished_{false};
  std::exception_ptr error_;  // thrown by a tick on the timer; rethrown by run_on_timer()
  SharedTimer::TaskHandle task_;
  const std::string* log_name_ = nullptr;  // of the thread that called run()
};

}  // namespace rovsim
