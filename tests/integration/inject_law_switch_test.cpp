// An ASM → SMC switch while the five real processes run, in lockstep (the switch scheduled at
// an exact sim time in rov_sim; the same steering path as a live rov_inject `law smc`, whose
// confirmation in both clocks InjectLiveCommandsTest checks): no step in thrust at the switch
// (bumpless transfer), asserted from the monitor's record. Real time is not the point of this
// claim: in lockstep every 5 ms sample is recorded, and the run takes 1 s instead of 16.
//
// The bound. The traditional SMC's K sgn(s) flips with s; on this vehicle one flip moves a
// horizontal thruster by up to 2 f_max = 10 kN in one 5 ms sample (measured below, and in
// tests/disturbance/live_closed_loop_test.cpp). An abrupt switch therefore steps by that much at
// once. The bumpless transfer blends the two laws' commands with w = 10τ³ − 15τ⁴ + 6τ⁵ over
// steering.law_transfer_s = 2 s: in the first 100 ms after the switch the SMC part weighs at
// most w(0.05) = 1.2e−3, i.e. ≤ 12 N of a 10 kN flip, on top of the ASM's own sample-to-sample
// change (≈ 16 N in the in-process loop). So no thruster may move by more than kBoundN = 100 N
// (2 % of f_max) between consecutive samples in that window: 6× the ASM's own steps, 1 % of the
// abrupt switch. After 100 ms SMC's chattering fades in as the transfer proceeds (that is the
// law being switched to, not the transfer).
#include <cstdio>

#include <gtest/gtest.h>

#include "tests/integration/inject_test_support.h"

namespace rovsim::testing {
namespace {

constexpr double kBoundN = 100.0;        // see above
constexpr double kWindowS = 0.1;         // [s] after the switch
constexpr double kTransferS = 2.0;       // steering.law_transfer_s, config/paper/controller.yaml
constexpr double kSwitchAt = 10.0;       // [s] sim time
constexpr double kStepS = 0.005;         // [s] one control period
constexpr double kDuration = 16.0;       // [s] sim time
constexpr double kTimeTolerance = 1e-9;  // [s] lockstep sim times are k · 5 ms, printed exactly

TEST(InjectLawSwitchTest, AsmToSmcHasNoThrustStep) {
  const std::string scenario =
      scheduled_scenario("inject_law_switch_scenario", "[]", "[{at_s: 10, command: \"law smc\"}]");
  const std::string out = fresh_dir("inject_law_switch");
  const ExitStatus sim = run_lockstep_sim(scenario, 124, out, kDuration);
  const std::string log = read_file(out + "/rov_sim.log");
  ASSERT_TRUE(sim.exited && sim.code == 0) << log;
  EXPECT_NE(log.find("t = 10.000 s: scheduled event 1/1 (at_s 10) 'law smc' applied"),
            std::string::npos)
      << log;

  // The switch: the first status sample that reports smc.
  const CsvTable status = CsvTable::read(out + "/csv/controller_status.csv");
  double switched = -1.0;
  for (std::size_t r = 0; r < status.rows(); ++r) {
    if (status.text(r, "law") != "smc") continue;
    const double t = status.number(r, "sim_time");
    if (switched < 0.0 || t < switched) switched = t;
  }
  ASSERT_NEAR(switched, kSwitchAt, kTimeTolerance) << "no switch at its time in the record";
  ASSERT_LT(switched + kTransferS + 1.0, kDuration) << "switched too late to see the transfer";

  const CsvTable thrust = CsvTable::read(out + "/csv/thrust_cmd.csv");
  const double asm_before = largest_thrust_step(thrust, switched - 2.0, switched - kStepS / 2);
  const double at_switch = largest_thrust_step(thrust, switched - kStepS / 2, switched + kWindowS);
  const double smc_after = largest_thrust_step(thrust, switched + kTransferS, kDuration);
  std::printf(
      "largest thrust step per sample: %.1f N in the 2 s of ASM before the switch at "
      "t = %.3f s, %.1f N in the %.0f ms after it, %.1f N under SMC once the transfer "
      "is over\n",
      asm_before, switched, at_switch, 1000 * kWindowS, smc_after);
  EXPECT_LE(at_switch, kBoundN);
  // The bound means something: SMC itself steps by far more, and so would an abrupt switch.
  EXPECT_GT(smc_after, 10.0 * kBoundN);
}

}  // namespace
}  // namespace rovsim::testing
