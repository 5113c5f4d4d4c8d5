// How fast the control loop answers, from the samples the monitor records (issue 10).
//
//   loop latency of state k: thrust_cmd.source_time_ns − state.source_time_ns, the thrust
//     command matched to its state by thrust_cmd.state_seq == state.seq (both wall-clock
//     publish times, CLOCK_REALTIME: one machine's clock on a single host)
//   p50, p99: nearest rank over the matched pairs, sorted ascending x_1 … x_n: p-th percentile
//     = x_k with k = ⌈p · n / 100⌉, to within 0.25 % (monitor/latency_histogram.h, fixed
//     memory however long the run); max = x_n, exact. Empty when nothing matched.
//   on-time fraction: states reporting thrust_on_time / states added. Each running state closes
//     one plant step and says whether that step applied the thrust answering the state that
//     opened it (VehicleState.thrust_on_time, plant/loop_timeliness.h).
//
// Seqs are only unique within a run (they restart at 0 when sim time starts): add only the
// samples of the run. A state may be answered more than once (a repeat); each answer counts.
// Answers are matched against the last kMatchWindow states (older ones are forgotten, so a run
// of any length needs bounded memory); an answer that arrives before its state waits for it,
// within the same window.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "monitor/latency_histogram.h"

namespace rovsim {

struct LoopTimingSummary {
  std::optional<double> latency_p50_ms;    // [ms] empty: no state matched to its answer
  std::optional<double> latency_p99_ms;    // [ms]
  std::optional<double> latency_max_ms;    // [ms]
  std::uint64_t matched = 0;               // answers matched to their state
  std::uint64_t states = 0;                // states added (plant steps closed)
  std::uint64_t on_time_steps = 0;         // of which thrust_on_time
  std::optional<double> on_time_fraction;  // on_time_steps / states; empty with no state
};

class LoopTiming {
 public:
  static constexpr std::size_t kMatchWindow = 1024;

  // A state of the run: its seq, its publish time [ns] and its thrust_on_time flag.
  void add_state(std::uint64_t seq, std::int64_t published_ns, bool on_time);
  // A thrust command of the run: the state it answers and its publish time [ns].
  void add_answer(std::uint64_t state_seq, std::int64_t published_ns);

  LoopTimingSummary summary() const;

 private:
  struct State {
    std::uint64_t seq = 0;
    std::int64_t published_ns = 0;
    bool kept = false;
  };
  struct Answer {
    std::uint64_t state_seq;
    std::int64_t published_ns;
  };
  // The oldest seq kept: the window ends at the newest state's seq.
  std::uint64_t oldest_kept() const {
    return newest_ >= kMatchWindow ? newest_ - kMatchWindow + 1 : 0;
  }
  void prune();

  // The states of the window, at seq % kMatchWindow (a ring: one slot per seq of the window,
  // no allocation per sample; a map's node per state cost a fleet's monitors 5 % of their CPU).
  std::vector<State> states_ = std::vector<State>(kMatchWindow);
  bool any_state_ = false;
  std::uint64_t newest_ = 0;  // the largest seq added
  // Answers waiting for their state, by state_seq (equal ones in arrival order): usually none
  // or one (in a container the answer comes inside the state's own delivery, before the
  // monitor's state reader is called).
  std::vector<Answer> waiting_answers_;
  LatencyHistogram latencies_ms_;
  std::uint64_t states_added_ = 0;
  std::uint64_t on_time_ = 0;
};

}  // namespace rovsim
