#include "plant/loop_timeliness.h"

#include <gtest/gtest.h>

namespace rovsim {
namespace {

constexpr double kDt = 0.005;  // [s] a 200 Hz state period

ThrustAnswer answer(std::uint64_t state_seq, double sim_time, double valid_until) {
  return ThrustAnswer{true, state_seq, sim_time, valid_until};
}

// The answer to the state that opened the step is on time; the previous state's answer is late.
TEST(LoopTimelinessTest, AnswerToTheOpeningStateIsOnTime) {
  LoopTimeliness timing;
  timing.published(0, 0.0);
  timing.published(1, kDt);
  EXPECT_TRUE(timing.on_time(kDt, answer(1, kDt, 2 * kDt)));
  EXPECT_EQ(timing.steps(), 0u) << "on_time() counts nothing";
  EXPECT_TRUE(timing.step(kDt, answer(1, kDt, 2 * kDt)));
  // Still state 1's answer when state 2 opens the next step: it arrived late.
  timing.published(2, 2 * kDt);
  EXPECT_FALSE(timing.step(2 * kDt, answer(1, kDt, 2 * kDt)));
  EXPECT_EQ(timing.steps(), 2u);
  EXPECT_EQ(timing.on_time(), 1u);
  EXPECT_DOUBLE_EQ(timing.fraction(), 0.5);  // 1 of 2
}

// A controller at state_hz / 4 answers state 0 valid until 4 dt: the steps from 0, dt, 2 dt and
// 3 dt are all on time with it, the step from 4 dt is not (it needs the answer to state 4).
TEST(LoopTimelinessTest, SlowerControllerIsOnTimeUntilValidUntil) {
  LoopTimeliness timing;
  const ThrustAnswer first = answer(0, 0.0, 4 * kDt);
  for (int k = 0; k < 4; ++k) {
    timing.published(k, k * kDt);
    EXPECT_TRUE(timing.step(k * kDt, first)) << k;
  }
  timing.published(4, 4 * kDt);
  EXPECT_FALSE(timing.step(4 * kDt, first));
  EXPECT_TRUE(timing.step(4 * kDt, answer(4, 4 * kDt, 8 * kDt)));
  EXPECT_EQ(timing.on_time(), 5u);
}

// No command, a seq the plant never published at that time, or a command from the future is late.
TEST(LoopTimelinessTest, UnmatchedCommandsAreLate) {
  LoopTimeliness timing;
  timing.published(3, 3 * kDt);
  EXPECT_FALSE(timing.step(3 * kDt, ThrustAnswer{}));
  EXPECT_FALSE(timing.answers_run_state(answer(3, 2 * kDt, 4 * kDt)));
  EXPECT_TRUE(timing.answers_run_state(answer(3, 3 * kDt, 4 * kDt)));
  EXPECT_FALSE(timing.step(3 * kDt, answer(3, 2 * kDt, 4 * kDt)));  // seq 3 was at 3 dt
  EXPECT_FALSE(timing.step(3 * kDt, answer(7, 3 * kDt, 4 * kDt)));  // seq 7 never published
  timing.published(4, 4 * kDt);
  EXPECT_FALSE(timing.step(3 * kDt, answer(4, 4 * kDt, 5 * kDt)));  // answers a later state
  EXPECT_EQ(timing.on_time(), 0u);
  EXPECT_EQ(timing.steps(), 4u);
}

// restart() (sim time starts, seqs from 0 again) forgets the handshake's states and the counts.
TEST(LoopTimelinessTest, RestartForgetsTheHandshake) {
  LoopTimeliness timing;
  timing.published(5, 0.0);
  EXPECT_TRUE(timing.step(0.0, answer(5, 0.0, kDt)));
  timing.restart();
  EXPECT_EQ(timing.steps(), 0u);
  EXPECT_DOUBLE_EQ(timing.fraction(), 1.0);  // nothing counted yet
  EXPECT_FALSE(timing.step(0.0, answer(5, 0.0, kDt)));
}

// A seq kRemembered states back shares a slot with a newer one: only the newer matches.
TEST(LoopTimelinessTest, OldSeqsAreForgotten) {
  LoopTimeliness timing;
  constexpr int n = LoopTimeliness::kRemembered;
  timing.published(0, 0.0);
  timing.published(n, n * kDt);
  EXPECT_FALSE(timing.step(0.0, answer(0, 0.0, kDt)));
  EXPECT_TRUE(timing.step(n * kDt, answer(n, n * kDt, (n + 1) * kDt)));
}

}  // namespace
}  // namespace rovsim
