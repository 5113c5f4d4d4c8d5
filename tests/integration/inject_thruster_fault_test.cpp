// One horizontal thruster failed while the five real processes run, asserted from the monitor's
// record:
// - physics (lockstep, the failure scheduled at an exact sim time in rov_sim): the plant
//   delivers nothing from it, the allocator stops asking it for thrust (re-allocating over the
//   other seven), and tracking stays inside 2 %. Real time is not the point of this claim;
//   lockstep makes it deterministic and takes 1 s instead of 30.
// - the live path (real time, rov_inject): the plant and the allocator take the failure up
//   within kTakeUpS of the sim time rov_inject reports. (Every command's confirmation in both
//   clocks: InjectLiveCommandsTest.)
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "tests/integration/inject_test_support.h"

namespace rovsim::testing {
namespace {

constexpr double kBandPct = 2.0;        // DESIGN.md §6
constexpr double kMaxThrustN = 5000.0;  // per thruster, config/paper/vehicle.yaml
// [s] sim time of the fault: after the stretch (t ≈ 11–15.5 s of the paper run) where the spiral
// asks for more sway than three horizontal thrusters at 45° give (7.07 kN): a fault inside it
// saturates them and the error peaks near 2.7 % (tests/disturbance/live_closed_loop_test.cpp,
// FailureDuringTheCrabWindowSaturates). From 16 s the layout allows the spiral on seven.
constexpr double kFailAt = 16.0;
constexpr double kStepS = 0.005;         // [s] one plant period (200 Hz)
constexpr double kTimeTolerance = 1e-9;  // [s] lockstep sim times are k · 5 ms, printed exactly
// [s] of sim time (= wall time, real time): the plant and the allocator take the health up
// from rovsim/disturbance_active as it arrives, a few ms after the generator applies it. The
// take-up delay is the feature asserted in real time, with a margin for a loaded machine.
constexpr double kTakeUpS = 1.0;

// Sim time of the last row in which column `f` is non-zero (-1: none).
double last_nonzero(const CsvTable& table, const std::string& f) {
  double last = -1.0;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    if (table.number(r, f) != 0.0) last = std::max(last, table.number(r, "sim_time"));
  }
  return last;
}

// Largest |f1| commanded before `t`, and largest |f_i| commanded over the whole record.
struct Commanded {
  double f1_before = 0.0;
  double peak = 0.0;
};
Commanded commanded(const CsvTable& thrust, double t) {
  Commanded c;
  for (std::size_t r = 0; r < thrust.rows(); ++r) {
    if (thrust.number(r, "sim_time") < t) {
      c.f1_before = std::max(c.f1_before, std::abs(thrust.number(r, "f1")));
    }
    for (int i = 1; i <= thrust_columns(thrust); ++i) {
      c.peak = std::max(c.peak, std::abs(thrust.number(r, "f" + std::to_string(i))));
    }
  }
  return c;
}

TEST(InjectThrusterFaultTest, TrackingStaysInsideTwoPercentOnSevenThrusters) {
  constexpr double kDuration = 30.0;
  const std::string scenario = scheduled_scenario("inject_thruster_fault_scenario",
                                                  "[{at_s: 16, command: \"thruster 1 fail\"}]");
  const std::string out = fresh_dir("inject_thruster_fault");
  const ExitStatus sim = run_lockstep_sim(scenario, 123, out, kDuration);
  const std::string log = read_file(out + "/rov_sim.log");
  ASSERT_TRUE(sim.exited && sim.code == 0) << log;
  EXPECT_NE(log.find("t = 16.000 s: scheduled event 1/1 (at_s 16) 'thruster 1 fail' applied"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("allocating over the rest"), std::string::npos) << log;

  // The plant delivers nothing from thruster 1 (state.f1 is delivered thrust) from the first
  // step after the fault (the state at 16.005 s closes [16, 16.005)) to the end of the record …
  const CsvTable state = CsvTable::read(out + "/csv/state.csv");
  ASSERT_GT(state.rows(), 1000u);
  EXPECT_NEAR(last_nonzero(state, "f1"), kFailAt, kTimeTolerance);
  EXPECT_GE(state.number(state.rows() - 1, "sim_time"), kDuration - kTimeTolerance);
  // … and the allocator no longer commands it from one sample after the fault on (measured: its
  // answer to the state at 16 s is the last with f1; the health and that state's wrench reach
  // it in either order), while it did before.
  const CsvTable thrust = CsvTable::read(out + "/csv/thrust_cmd.csv");
  EXPECT_LT(last_nonzero(thrust, "f1"), kFailAt + kStepS + kTimeTolerance);
  const Commanded c = commanded(thrust, kFailAt);
  EXPECT_GT(c.f1_before, 100.0);
  EXPECT_LE(c.peak, kMaxThrustN);
  EXPECT_LE(peak_delivered_thrust(state), kMaxThrustN);  // what the plant applied

  // Scored on the plant's pose against the spiral computed on its own (not the controller's e).
  const TrackingRecord tracking = spiral_tracking_record(state);
  ASSERT_GE(tracking.end(), 29.0);
  const double worst = tracking.max_pct(kFailAt, tracking.end());
  std::printf(
      "thruster 1 failed at t = %.3f s: max rel err %.3f %% before (10 s on), %.3f %% "
      "in the 3 s after, %.3f %% to the end (t = %.3f s); thrust 1 last commanded at %.3f s\n",
      kFailAt, tracking.max_pct(10.0, kFailAt), tracking.max_pct(kFailAt, kFailAt + 3.0), worst,
      tracking.end(), last_nonzero(thrust, "f1"));
  EXPECT_LE(worst, kBandPct);
}

// rov_inject's thruster failure into the running real-time loop: confirmed with its sim time;
// within kTakeUpS of it the plant delivers nothing from the thruster and the allocator no
// longer commands it, to the end of the record (which runs on 2 s past the take-up).
TEST(InjectThrusterFaultTest, LiveFailureIsTakenUpByThePlantAndTheAllocator) {
  LoopOptions options;
  options.domain = 96;
  options.duration_s = 120.0;  // longer than needed: stopped once the failure is taken up
  LiveLoop loop("inject_thruster_fault_live", options);
  ASSERT_TRUE(loop.wait_for_sim_time(1.0, 60.0)) << loop.log("plant");
  std::string output;
  const ExitStatus inject = loop.inject({"thruster", "1", "fail"}, output);
  ASSERT_TRUE(inject.exited && inject.code == 0) << output;
  EXPECT_NE(output.find("thrusters: 1 failed"), std::string::npos) << output;
  const double failed_at = applied_time(output);
  ASSERT_GT(failed_at, 1.0 - 0.1) << output;
  ASSERT_TRUE(loop.wait_for_sim_time(failed_at + kTakeUpS + 2.0, 60.0)) << loop.log("plant");
  loop.finish(0.0);

  const CsvTable state = loop.csv("state");
  const double plant_last = last_nonzero(state, "f1");
  EXPECT_GT(plant_last, 0.0);  // it delivered before the fault
  EXPECT_LE(plant_last - failed_at, kTakeUpS);
  EXPECT_GT(state.number(state.rows() - 1, "sim_time"), plant_last + 2.0);
  const CsvTable thrust = loop.csv("thrust_cmd");
  EXPECT_LE(last_nonzero(thrust, "f1") - failed_at, kTakeUpS);
  const Commanded c = commanded(thrust, failed_at);
  EXPECT_GT(c.f1_before, 100.0);
  EXPECT_LE(c.peak, kMaxThrustN);
  EXPECT_LE(peak_delivered_thrust(state), kMaxThrustN);
  EXPECT_NE(loop.log("allocator").find("allocating over the rest"), std::string::npos)
      << loop.log("allocator");
}

}  // namespace
}  // namespace rovsim::testing
