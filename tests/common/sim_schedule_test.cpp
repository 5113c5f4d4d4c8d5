#include "common/sim_schedule.h"

#include <gtest/gtest.h>

namespace rovsim {
namespace {

using Verdict = StateRateCheck::Verdict;
constexpr double kDt = 0.005;  // [s] a 200 Hz state period

// At the state rate every state is due, each valid until the next one's sim time.
TEST(SimScheduleTest, EveryStateAtTheStateRate) {
  SimSchedule schedule(200.0);
  for (int k = 0; k < 5; ++k) {
    EXPECT_TRUE(schedule.due(k * kDt)) << k;
    EXPECT_NEAR(schedule.next_time(), (k + 1) * kDt, 1e-12);
    EXPECT_FALSE(schedule.due(k * kDt)) << "a repeat is not due again";
  }
}

// At 50 Hz on 200 Hz states every 4th state is due (t = 0, 0.02, 0.04 …).
TEST(SimScheduleTest, EveryFourthStateAtAQuarterOfTheRate) {
  SimSchedule schedule(50.0);
  int due = 0;
  for (int k = 0; k < 12; ++k) {
    if (schedule.due(k * kDt)) {
      EXPECT_EQ(k % 4, 0) << k;
      ++due;
    }
  }
  EXPECT_EQ(due, 3);
}

// Sim time going back (the plant restarted) starts the schedule again.
TEST(SimScheduleTest, RestartsWhenSimTimeGoesBack) {
  SimSchedule schedule(200.0);
  EXPECT_TRUE(schedule.due(1.0));
  EXPECT_TRUE(schedule.due(0.0));
  EXPECT_NEAR(schedule.next_time(), kDt, 1e-12);
}

// 200 Hz states: 200, 100 and 40 Hz divide it (N = 1, 2, 5); 150 and 400 Hz do not. The rate
// is known at the third running state (two spacings that agree).
TEST(StateRateCheckTest, DivisorsAreAcceptedOthersRefused) {
  for (const auto& [rate, expected] : {std::pair{200.0, Verdict::kDivides},
                                       {100.0, Verdict::kDivides},
                                       {40.0, Verdict::kDivides},
                                       {150.0, Verdict::kRefused},
                                       {400.0, Verdict::kRefused}}) {
    StateRateCheck check(rate);
    double t = 0.0;
    EXPECT_EQ(check.observe(0, t, true), Verdict::kUnknown);
    for (int k = 0; k < 5; ++k) t += 0.001;  // 1 kHz RK4 steps, as the plant sums them
    EXPECT_EQ(check.observe(1, t, true), Verdict::kUnknown);
    for (int k = 0; k < 5; ++k) t += 0.001;
    EXPECT_EQ(check.observe(2, t, true), expected) << rate;
    EXPECT_NEAR(check.state_hz(), 200.0, 1e-6);
  }
}

// States on hold (running = false) and repeats (same sim time, new seq) are not spacings.
TEST(StateRateCheckTest, HoldAndRepeatsAreIgnored) {
  StateRateCheck check(200.0);
  for (std::uint64_t seq = 0; seq < 10; ++seq) check.observe(seq, 0.0, false);
  EXPECT_EQ(check.observe(0, 0.0, true), Verdict::kUnknown);
  EXPECT_EQ(check.observe(1, kDt, true), Verdict::kUnknown);
  EXPECT_EQ(check.observe(2, kDt, true), Verdict::kUnknown);  // a lockstep resend of 0.005
  EXPECT_EQ(check.observe(3, 2 * kDt, true), Verdict::kUnknown);
  EXPECT_EQ(check.observe(4, 3 * kDt, true), Verdict::kDivides);
}

// A lost state (seq jumps by 2 over 2 periods) still gives the true period.
TEST(StateRateCheckTest, LostStateKeepsThePeriod) {
  StateRateCheck check(200.0);
  check.observe(0, 0.0, true);
  check.observe(2, 2 * kDt, true);
  EXPECT_EQ(check.observe(3, 3 * kDt, true), Verdict::kDivides);
  EXPECT_NEAR(check.state_hz(), 200.0, 1e-6);
}

}  // namespace
}  // namespace rovsim
