// Ticks at a fixed rate on the plant's sim time, for the nodes that answer states as they arrive.
//
// Tick n is due at t = n / rate. due(t) is true when a state at sim time t reaches or passes
// the next tick; the schedule then moves to the first tick after t, so a node whose rate is
// below the plant's state rate answers every k-th state and one above it answers every state.
// A state earlier than the last one answered (the plant restarted: sim time began again)
// starts the schedule again from tick 0.
//
// StateRateCheck learns the plant's state rate from the states themselves (rovsim/state
// carries no rate): the sim-time spacing of consecutive running states, (t_b − t_a) / (seq_b −
// seq_a), taken once two successive spacings agree, so that a repeated state (same sim time,
// new seq: a lockstep resend) or a lost one never passes for the rate. It then says whether
// rate_hz divides it: state_hz / rate_hz a whole number N >= 1, the node answering every N-th
// state.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>

namespace rovsim {

class SimSchedule {
 public:
  explicit SimSchedule(double rate_hz) : rate_hz_(rate_hz) {}

  bool due(double t) {
    if (answered_ && t + kEps < last_due_) next_tick_ = 0;  // sim time began again
    if (t + kEps < static_cast<double>(next_tick_) / rate_hz_) return false;
    next_tick_ = static_cast<std::int64_t>(std::floor((t + kEps) * rate_hz_)) + 1;
    answered_ = true;
    last_due_ = t;
    return true;
  }
  // Sim time of the next tick [s]: what a sample published now is valid until.
  double next_time() const { return static_cast<double>(next_tick_) / rate_hz_; }

 private:
  // A tolerance of a nanosecond absorbs the rounding of t = k · dt sums.
  static constexpr double kEps = 1e-9;
  double rate_hz_;
  std::int64_t next_tick_ = 0;
  bool answered_ = false;
  double last_due_ = 0.0;  // [s] sim time of the last state due
};

class StateRateCheck {
 public:
  enum class Verdict { kUnknown, kDivides, kRefused };

  explicit StateRateCheck(double rate_hz) : rate_hz_(rate_hz) {}

  // A state at sim time t with sequence number seq; only running states count. Returns the
  // verdict so far (it never changes once known).
  Verdict observe(std::uint64_t seq, double t, bool running) {
    if (verdict_ != Verdict::kUnknown || !running) return verdict_;
    if (last_ && seq > last_->seq && t > last_->t + kEps) {
      const double spacing = (t - last_->t) / static_cast<double>(seq - last_->seq);
      if (spacing_ && std::abs(spacing - *spacing_) <= kRelTolerance * spacing) {
        state_hz_ = 1.0 / spacing;
        const double ratio = state_hz_ / rate_hz_;
        const double whole = std::round(ratio);
        verdict_ = whole >= 1.0 && std::abs(ratio - whole) <= kRelTolerance * ratio
                       ? Verdict::kDivides
                       : Verdict::kRefused;
      }
      spacing_ = spacing;
    } else {
      spacing_.reset();  // a repeat, a restart or a step back: start over
    }
    last_ = Sample{seq, t};
    return verdict_;
  }

  Verdict verdict() const { return verdict_; }
  // [Hz] the state rate learned (0 while unknown).
  double state_hz() const { return state_hz_; }

 private:
  static constexpr double kEps = 1e-9;           // [s] same sim time
  static constexpr double kRelTolerance = 1e-6;  // sim times are sums of steps
  struct Sample {
    std::uint64_t seq;
    double t;  // [s]
  };
  double rate_hz_;
  std::optional<Sample> last_;
  std::optional<double> spacing_;  // [s] the previous spacing
  double state_hz_ = 0.0;
  Verdict verdict_ = Verdict::kUnknown;
};

}  // namespace rovsim
