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
// [s] of sim time (= wall time, real time): the plant and the allocator take the health up
// from rovsim/disturbance_active as it arrives, a few ms after the generator applies it. The
// take-up delay is the feature asserted here, with a margin for a loaded machine.
constexpr double kTakeUpS = 1.0;

// Sim time of the last row in which column `f` is non-zero (-1: none).
double last_nonzero(const CsvTable& table, const std::string& f) {
  double last = -1.0;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    if (table.number(r, f) != 0.0) last = std::max(last, table.number(r, "sim_time"));
  }
  return last;
}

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

  // The plant delivers nothing from thruster 1 (state.f1 is delivered thrust) from soon after
  // the fault to the end of the record …
  const CsvTable state = loop.csv("state");
  const double plant_last = last_nonzero(state, "f1");
  EXPECT_GT(plant_last, 10.0);  // it delivered before the fault
  EXPECT_LE(plant_last - failed_at, kTakeUpS);
  EXPECT_GT(state.number(state.rows() - 1, "sim_time"), plant_last + 10.0);
  // … and the allocator no longer commands it, while it did before the fault.
  const CsvTable thrust = loop.csv("thrust_cmd");
  const double allocator_last = last_nonzero(thrust, "f1");
  EXPECT_LE(allocator_last - failed_at, kTakeUpS);
  double before = 0.0, peak = 0.0;
  for (std::size_t r = 0; r < thrust.rows(); ++r) {
    const double t = thrust.number(r, "sim_time");
    if (t < failed_at) before = std::max(before, std::abs(thrust.number(r, "f1")));
    for (int i = 1; i <= 8; ++i) {
      peak = std::max(peak, std::abs(thrust.number(r, "f" + std::to_string(i))));
    }
  }
  EXPECT_GT(before, 100.0);
  EXPECT_LE(peak, 5000.0);
  EXPECT_LE(peak_delivered_thrust(state), 5000.0);  // what the plant applied, not the command
  EXPECT_NE(loop.log("allocator").find("allocating over the rest"), std::string::npos);

  // Scored on the plant's pose against the spiral computed on its own (not the controller's e).
  const TrackingRecord tracking = spiral_tracking_record(state);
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
