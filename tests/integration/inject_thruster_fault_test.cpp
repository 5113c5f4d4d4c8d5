// One horizontal thruster failed with rov_inject while the five real processes run (real time):
// the plant delivers nothing from it, the allocator stops asking it for thrust (re-allocating
// over the other seven), and tracking stays inside 2 %.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "tests/integration/inject_test_support.h"

namespace rovsim::testing {
namespace {

constexpr double kBandPct = 2.0;  // DESIGN.md §6
// [s] sim time of the fault: after the stretch (t ≈ 11–15.5 s of the paper run) where the spiral
// asks for more sway than three horizontal thrusters at 45° give (7.07 kN): a fault inside it
// saturates them and the error peaks near 2.7 % (tests/disturbance/live_closed_loop_test.cpp,
// FailureDuringTheCrabWindowSaturates). From 16 s the layout allows the spiral on seven.
constexpr double kFailAt = 16.0;
// [s] the plant and the allocator take the health from rovsim/disturbance_active within a
// few ms of wall time; a generous margin for a loaded machine.
constexpr double kTakeUpS = 0.2;

TEST(InjectThrusterFaultTest, TrackingStaysInsideTwoPercentOnSevenThrusters) {
  LoopOptions options;
  options.domain = 123;
  options.duration_s = 30.0;
  LiveLoop loop("inject_thruster_fault", options);
  ASSERT_TRUE(loop.wait_for_sim_time(kFailAt, 60.0)) << loop.log("plant");
  std::string output;
  const ExitStatus inject = loop.inject({"thruster", "1", "fail"}, output);
  ASSERT_TRUE(inject.exited && inject.code == 0) << output;
  EXPECT_NE(output.find("thrusters: 1 failed"), std::string::npos) << output;
  const double failed_at = applied_time(output);
  ASSERT_GT(failed_at, kFailAt - 0.1) << output;
  const ExitStatus monitor = loop.finish(90.0);
  ASSERT_TRUE(monitor.exited && monitor.code == 0) << loop.log("monitor");

  // The plant delivers nothing from thruster 1 (state.f1 is delivered thrust) …
  const CsvTable state = loop.csv("state");
  int checked = 0;
  for (std::size_t r = 0; r < state.rows(); ++r) {
    if (state.number(r, "sim_time") < failed_at + kTakeUpS) continue;
    EXPECT_EQ(state.number(r, "f1"), 0.0) << "t = " << state.number(r, "sim_time");
    ++checked;
  }
  EXPECT_GT(checked, 1000);
  // … and the allocator no longer commands it, while it did before the fault.
  const CsvTable thrust = loop.csv("thrust_cmd");
  double before = 0.0, after = 0.0, peak = 0.0;
  for (std::size_t r = 0; r < thrust.rows(); ++r) {
    const double t = thrust.number(r, "sim_time");
    const double f1 = std::abs(thrust.number(r, "f1"));
    if (t < failed_at) before = std::max(before, f1);
    if (t >= failed_at + kTakeUpS) after = std::max(after, f1);
    for (int i = 1; i <= 8; ++i) {
      peak = std::max(peak, std::abs(thrust.number(r, "f" + std::to_string(i))));
    }
  }
  EXPECT_GT(before, 100.0);
  EXPECT_EQ(after, 0.0);
  EXPECT_LE(peak, 5000.0);
  EXPECT_NE(loop.log("allocator").find("allocating over the rest"), std::string::npos);

  const TrackingRecord tracking = tracking_record(loop.csv("controller_status"));
  ASSERT_GE(tracking.end(), 29.0);
  const double worst = tracking.max_pct(failed_at, tracking.end());
  std::printf(
      "thruster 1 failed at t = %.3f s: max rel err %.3f %% before (10 s on), %.3f %% "
      "in the 3 s after, %.3f %% to the end (t = %.3f s)\n",
      failed_at, tracking.max_pct(10.0, failed_at), tracking.max_pct(failed_at, failed_at + 3.0),
      worst, tracking.end());
  EXPECT_LE(worst, kBandPct);
}

}  // namespace
}  // namespace rovsim::testing
