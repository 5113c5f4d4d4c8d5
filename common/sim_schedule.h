// Ticks at a fixed rate on the plant's sim time, for nodes in clock: lockstep.
//
// Tick n is due at t = n / rate. due(t) is true when a state at sim time t reaches or passes
// the next tick; the schedule then moves to the first tick after t, so a node whose rate is
// below the plant's state rate answers every k-th state and one above it answers every state.
#pragma once

#include <cmath>
#include <cstdint>

namespace rovsim {

class SimSchedule {
 public:
  explicit SimSchedule(double rate_hz) : rate_hz_(rate_hz) {}

  bool due(double t) {
    // A tolerance of a nanosecond absorbs the rounding of t = k · dt sums.
    constexpr double kEps = 1e-9;
    if (t + kEps < static_cast<double>(next_tick_) / rate_hz_) return false;
    next_tick_ = static_cast<std::int64_t>(std::floor((t + kEps) * rate_hz_)) + 1;
    return true;
  }
  // Sim time of the next tick [s]: what a sample published now is valid until.
  double next_time() const { return static_cast<double>(next_tick_) / rate_hz_; }

 private:
  double rate_hz_;
  std::int64_t next_tick_ = 0;
};

}  // namespace rovsim
