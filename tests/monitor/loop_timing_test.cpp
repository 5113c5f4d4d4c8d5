#include "monitor/loop_timing.h"

#include <gtest/gtest.h>

namespace rovsim {
namespace {

constexpr std::int64_t kMs = 1000000;  // [ns]
constexpr double kTol = 1e-12;         // [ms] exact sums of whole nanoseconds
// p50 and p99 come from LatencyHistogram: within 0.25 % of the exact value (0.3 % with the
// rounding of the bin's edges); max is exact.
double percentile_tol(double value) {
  return 0.003 * value;
}

// Latency is thrust publish time minus its state's publish time, matched by seq.
TEST(LoopTimingTest, LatencyMatchesAnswerToItsState) {
  LoopTiming timing;
  timing.add_state(0, 100 * kMs, true);
  timing.add_state(1, 105 * kMs, true);
  timing.add_answer(1, 105 * kMs + 400000);  // 0.4 ms after state 1
  timing.add_answer(0, 102 * kMs);           // 2 ms after state 0 (arrived after state 1)
  const LoopTimingSummary s = timing.summary();
  EXPECT_EQ(s.matched, 2u);
  // Sorted {0.4, 2}: p50 rank ⌈0.5 · 2⌉ = 1 → 0.4; p99 rank ⌈1.98⌉ = 2 → 2; max 2.
  EXPECT_NEAR(*s.latency_p50_ms, 0.4, percentile_tol(0.4));
  EXPECT_NEAR(*s.latency_p99_ms, 2.0, percentile_tol(2.0));
  EXPECT_NEAR(*s.latency_max_ms, 2.0, kTol);
}

// Nearest rank over 1..200 ms: p50 is the 100th value (100 ms), p99 the 198th (198 ms).
TEST(LoopTimingTest, PercentilesAreNearestRank) {
  LoopTiming timing;
  // States answered 1, 2, …, 200 ms later, added in a shuffled order of latencies.
  for (int k = 0; k < 200; ++k) {
    const int latency_ms = 1 + (k * 37) % 200;  // 37 is coprime with 200: a permutation
    timing.add_state(k, 0, false);
    timing.add_answer(k, latency_ms * kMs);
  }
  const LoopTimingSummary s = timing.summary();
  EXPECT_EQ(s.matched, 200u);
  EXPECT_NEAR(*s.latency_p50_ms, 100.0, percentile_tol(100.0));  // ⌈0.50 · 200⌉ = 100
  EXPECT_NEAR(*s.latency_p99_ms, 198.0, percentile_tol(198.0));  // ⌈0.99 · 200⌉ = 198
  EXPECT_NEAR(*s.latency_max_ms, 200.0, kTol);
}

// An answer that arrives before its state is matched when the state comes.
TEST(LoopTimingTest, AnswerBeforeItsStateWaits) {
  LoopTiming timing;
  timing.add_answer(7, 10 * kMs + 250000);
  EXPECT_EQ(timing.summary().matched, 0u);
  EXPECT_FALSE(timing.summary().latency_p50_ms.has_value());
  timing.add_state(7, 10 * kMs, true);
  const LoopTimingSummary s = timing.summary();
  EXPECT_EQ(s.matched, 1u);
  EXPECT_NEAR(*s.latency_max_ms, 0.25, kTol);
}

// A state answered twice (a repeat) counts both answers; an answer to no state counts none.
TEST(LoopTimingTest, RepeatsCountAndStraysDoNot) {
  LoopTiming timing;
  timing.add_state(3, 0, true);
  timing.add_answer(3, 1 * kMs);
  timing.add_answer(3, 3 * kMs);
  timing.add_answer(99, 5 * kMs);  // no state 99
  const LoopTimingSummary s = timing.summary();
  EXPECT_EQ(s.matched, 2u);
  // Sorted {1, 3}: p50 rank 1 → 1 ms, max 3 ms.
  EXPECT_NEAR(*s.latency_p50_ms, 1.0, percentile_tol(1.0));
  EXPECT_NEAR(*s.latency_max_ms, 3.0, kTol);
}

// The on-time fraction is the share of states reporting thrust_on_time: 3 of 4 = 0.75.
TEST(LoopTimingTest, OnTimeFraction) {
  LoopTiming timing;
  EXPECT_FALSE(timing.summary().on_time_fraction.has_value()) << "no step yet";
  timing.add_state(0, 0, true);
  timing.add_state(1, 0, false);
  timing.add_state(2, 0, true);
  timing.add_state(3, 0, true);
  const LoopTimingSummary s = timing.summary();
  EXPECT_EQ(s.states, 4u);
  EXPECT_EQ(s.on_time_steps, 3u);
  EXPECT_DOUBLE_EQ(*s.on_time_fraction, 0.75);
}

// States more than kMatchWindow seqs behind the newest are forgotten: a very late answer to one
// is not matched, an answer inside the window is.
TEST(LoopTimingTest, OldStatesAreForgotten) {
  LoopTiming timing;
  const std::uint64_t n = LoopTiming::kMatchWindow;
  for (std::uint64_t k = 0; k <= n; ++k) timing.add_state(k, 0, true);
  timing.add_answer(0, kMs);  // state 0 is n behind the newest (n): outside the window
  timing.add_answer(1, kMs);  // state 1 is n − 1 behind: inside
  EXPECT_EQ(timing.summary().matched, 1u);
}

}  // namespace
}  // namespace rovsim
