// Tests of monitor/record_continuity.h: a late start, a reset, a rewind and an outage are each
// reported; a whole record reports none.
#include "monitor/record_continuity.h"

#include <gtest/gtest.h>

namespace rovsim {
namespace {

constexpr int kState = 0, kThrust = 1;

// 200 Hz of state and thrust from t = 0.005 s for 10 s, on time: nothing to report.
TEST(RecordContinuityTest, AWholeRecordReportsNothing) {
  RecordContinuity c(2, kState, 0.25, 0.1, 0.5);
  for (int k = 1; k <= 2000; ++k) {
    c.add(kState, k * 0.005, 100.0 + k * 0.005, false);
    c.add(kThrust, k * 0.005, 100.0 + k * 0.005 + 0.0005, false);
  }
  const RecordContinuitySummary& s = c.summary();
  EXPECT_DOUBLE_EQ(s.starts_at_s, 0.005);
  EXPECT_FALSE(s.starts_late);
  EXPECT_TRUE(s.resets.empty());
  EXPECT_TRUE(s.rewinds.empty());
  EXPECT_TRUE(s.outages.empty());
}

// The plant killed at t = 12.3 s and restarted 7 s later from its checkpoint at 12.28 s: one
// outage of 7 s of wall time on state, a rewind of 0.02 s, no reset.
TEST(RecordContinuityTest, ARestartedPlantIsAnOutageAndARewind) {
  RecordContinuity c(2, kState, 0.25, 0.1, 0.5);
  double wall = 0.0;
  for (int k = 1; k <= 2460; ++k) c.add(kState, k * 0.005, wall = k * 0.005, false);  // to 12.3
  wall += 7.0;
  for (int k = 2456; k <= 2600; ++k) c.add(kState, k * 0.005, wall += 0.005, false);
  const RecordContinuitySummary& s = c.summary();
  ASSERT_EQ(s.outages.size(), 1u);
  EXPECT_NEAR(s.outages[0].gap_s, 7.005, 1e-9);
  EXPECT_NEAR(s.outages[0].from_sim_s, 12.3, 1e-9);
  EXPECT_NEAR(s.outages[0].to_sim_s, 12.28, 1e-9);
  ASSERT_EQ(s.rewinds.size(), 1u);
  EXPECT_TRUE(s.resets.empty());
}

// A plant restarted as a new run (t back to 0) is a reset; a monitor that joined at 13.9 s
// starts late.
TEST(RecordContinuityTest, ResetAndLateStartAreReported) {
  RecordContinuity c(2, kState, 0.25, 0.1, 0.5);
  for (int k = 2780; k <= 3000; ++k) c.add(kState, k * 0.005, k * 0.005, false);  // from 13.9 s
  for (int k = 1; k <= 100; ++k) c.add(kState, k * 0.005, 15.0 + k * 0.005, false);
  const RecordContinuitySummary& s = c.summary();
  EXPECT_TRUE(s.starts_late);
  EXPECT_NEAR(s.starts_at_s, 13.9, 1e-9);
  ASSERT_EQ(s.resets.size(), 1u);
  EXPECT_NEAR(s.resets[0].from_sim_s, 15.0, 1e-9);
  EXPECT_NEAR(s.resets[0].to_sim_s, 0.005, 1e-9);
  EXPECT_TRUE(s.rewinds.empty());  // the new run's own times go forward again
}

// In lockstep the wall clock means nothing (a frozen recorder holds the plant): a 2 s wall
// pause is no outage, a missing stretch of sim time is.
TEST(RecordContinuityTest, LockstepMeasuresGapsInSimTime) {
  RecordContinuity c(2, kState, 0.25, 0.1, 0.5);
  for (int k = 1; k <= 100; ++k) c.add(kThrust, k * 0.005, k == 50 ? 10.0 : 0.001 * k, true);
  EXPECT_TRUE(c.summary().outages.empty());
  c.add(kThrust, 2.0, 11.0, true);  // 1.5 s of sim time missing
  ASSERT_EQ(c.summary().outages.size(), 1u);
  EXPECT_EQ(c.summary().outages[0].topic, kThrust);
}

}  // namespace
}  // namespace rovsim
