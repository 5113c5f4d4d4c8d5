#include "common/periodic_loop.h"

#include <sys/resource.h>

#include <cstdio>
#include <optional>
#include <stdexcept>

#include "common/log.h"

namespace rovsim {

std::string LoopStats::describe() const {
  char text[200];
  std::snprintf(text, sizeof(text),
                "%.1f Hz achieved (%llu ticks in %.1f s), %llu overruns, cpu %.2f s (%.1f %% of a "
                "core)",
                achieved_rate_hz(), static_cast<unsigned long long>(ticks), elapsed_s,
                static_cast<unsigned long long>(overruns), process_cpu_s,
                elapsed_s > 0.0 ? 100.0 * process_cpu_s / elapsed_s : 0.0);
  return text;
}

double process_cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
         1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

PeriodicLoop::PeriodicLoop(double rate_hz, ShutdownSignal& shutdown, SharedTimer* timer)
    : shutdown_(shutdown), timer_(timer) {
  if (!(rate_hz > 0.0)) throw std::invalid_argument("PeriodicLoop: rate must be > 0");
  period_ =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / rate_hz));
}

PeriodicLoop::~PeriodicLoop() = default;

void PeriodicLoop::run(Tick tick, std::function<bool()> ready,
                       std::function<Clock::time_point()> wait_end) {
  tick_ = std::move(tick);
  ready_ = std::move(ready);
  wait_end_ = std::move(wait_end);
  const Clock::time_point start = Clock::now();
  const double cpu_start = process_cpu_seconds();
  deadline_ = start;
  if (timer_ != nullptr) {
    run_on_timer();
  } else {
    run_alone();
  }
  stats_.elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
  stats_.process_cpu_s = process_cpu_seconds() - cpu_start;
}

void PeriodicLoop::input_arrived() {
  if (timer_ == nullptr) {
    { std::lock_guard<std::mutex> lock(input_mutex_); }
    input_cv_.notify_all();
    return;
  }
  // awaiting_ is set before the tick looks at its input, and the input is in before this looks
  // at awaiting_: either the tick sees the input or this sees the tick waiting.
  if (!awaiting_) return;
  std::lock_guard<std::mutex> lock(input_mutex_);
  if (task_ != nullptr) timer_->wake(task_);
}

void PeriodicLoop::run_alone() {
  while (!shutdown_.requested()) {
    if (ready_) {
      std::unique_lock<std::mutex> lock(input_mutex_);
      input_cv_.wait_until(lock, wait_end_(), ready_);
    }
    if (!tick_()) break;
    ++stats_.ticks;
    deadline_ += period_;
    const Clock::time_point now = Clock::now();
    if (now > deadline_ + period_) {
      ++stats_.overruns;
      deadline_ = now;
    }
    if (shutdown_.wait_until(deadline_)) break;
  }
}

void PeriodicLoop::run_on_timer() {
  log_name_ = current_log_name();
  finished_ = false;
  off_grid_ = true;
  {
    std::lock_guard<std::mutex> lock(input_mutex_);
    task_ = timer_->add([this] { return fire(); }, deadline_);
  }
  shutdown_.wait_for_stop_or([this] { return finished_.load(); });
  timer_->remove(task_);
  // Thrown in a tick on the timer's thread: thrown here, on the component's, as on a thread of
  // its own (the container stops cleanly on it instead of the process terminating).
  if (error_) std::rethrow_exception(error_);
}

PeriodicLoop::Clock::time_point PeriodicLoop::fire() {
  try {
    return fire_tick();
  } catch (...) {
    error_ = std::current_exception();
    finish();
    return Clock::time_point::max();
  }
}

PeriodicLoop::Clock::time_point PeriodicLoop::fire_tick() {
  // The ticks log as the component whose loop this is, as on its own thread.
  std::optional<LogNameScope> as_component;
  if (log_name_ != nullptr) as_component.emplace(*log_name_);
  if (shutdown_.requested()) {
    finish();
    return Clock::time_point::max();
  }
  if (!awaiting_) {
    if (Clock::now() < deadline_) return deadline_;  // woken early
    if (ready_) {
      await_end_ = wait_end_();
      awaiting_ = true;
    }
  }
  if (awaiting_) {
    if (!ready_() && Clock::now() < await_end_) return await_end_;
    awaiting_ = false;
  }
  if (!tick_()) {
    finish();
    return Clock::time_point::max();
  }
  ++stats_.ticks;
  schedule_next();
  return deadline_;
}

void PeriodicLoop::schedule_next() {
  deadline_ = off_grid_ ? timer_->grid_after(deadline_, period_) : deadline_ + period_;
  off_grid_ = false;
  const Clock::time_point now = Clock::now();
  if (now > deadline_ + period_) {
    ++stats_.overruns;
    deadline_ = now;  // the next tick at once, the ones after it on the grid again
    off_grid_ = true;
  }
}

void PeriodicLoop::finish() {
  finished_ = true;
  shutdown_.wake();
}

}  // namespace rovsim
