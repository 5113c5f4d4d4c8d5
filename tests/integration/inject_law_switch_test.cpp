// A live ASM → SMC switch with rov_inject while the five real processes run (real time): no
// step in thrust at the switch (bumpless transfer), asserted from the monitor's record.
//
// The bound. The traditional SMC's K sgn(s) flips with s; on this vehicle one flip moves a
// horizontal thruster by up to 2 f_max = 10 kN in one 5 ms sample (measured below, and in
// tests/disturbance/live_closed_loop_test.cpp). An abrupt switch therefore steps by that much at
// once. The bumpless transfer blends the two laws' commands with w = 10τ³ − 15τ⁴ + 6τ⁵ over
// steering.law_transfer_s = 2 s: in the first 100 ms after the switch the SMC part weighs at
// most w(0.05) = 1.2e−3, i.e. ≤ 12 N of a 10 kN flip, on top of the ASM's own sample-to-sample
// change (≈ 16 N in the in-process loop, a few tens of N in real time). So no thruster may move
// by more than kBoundN = 100 N (2 % of f_max) between consecutive samples in that window: 6× the
// ASM's own steps, 1 % of the abrupt switch. After 100 ms SMC's chattering fades in as the
// transfer proceeds (that is the law being switched to, not the transfer).
#include <cstdio>

#include <gtest/gtest.h>

#include "tests/integration/inject_test_support.h"

namespace rovsim::testing {
namespace {

constexpr double kBoundN = 100.0;   // see above
constexpr double kWindowS = 0.1;    // [s] after the switch
constexpr double kTransferS = 2.0;  // steering.law_transfer_s, config/paper/controller.yaml
constexpr double kSwitchAt = 10.0;  // [s] sim time
constexpr double kStepS = 0.005;    // [s] one control period

TEST(InjectLawSwitchTest, AsmToSmcHasNoThrustStep) {
  LoopOptions options;
  options.domain = 124;
  options.duration_s = 16.0;
  LiveLoop loop("inject_law_switch", options);
  ASSERT_TRUE(loop.wait_for_sim_time(kSwitchAt, 60.0)) << loop.log("plant");
  std::string output;
  const ExitStatus inject = loop.inject({"law", "smc"}, output);
  ASSERT_TRUE(inject.exited && inject.code == 0) << output;
  EXPECT_NE(output.find("now: law smc"), std::string::npos) << output;
  const ExitStatus monitor = loop.finish(90.0);
  ASSERT_TRUE(monitor.exited && monitor.code == 0) << loop.log("monitor");

  // The switch: the first status sample that reports smc.
  const CsvTable status = loop.csv("controller_status");
  double switched = -1.0;
  for (std::size_t r = 0; r < status.rows(); ++r) {
    if (status.text(r, "law") != "smc") continue;
    const double t = status.number(r, "sim_time");
    if (switched < 0.0 || t < switched) switched = t;
  }
  ASSERT_GT(switched, kSwitchAt - 0.1) << "no switch in the record";
  ASSERT_LT(switched + kTransferS + 1.0, 16.0) << "switched too late to see the transfer";
  EXPECT_NEAR(switched, applied_time(output), 0.1);  // rov_inject may see a later sample

  const CsvTable thrust = loop.csv("thrust_cmd");
  const double asm_before = largest_thrust_step(thrust, switched - 2.0, switched - kStepS / 2);
  const double at_switch = largest_thrust_step(thrust, switched - kStepS / 2, switched + kWindowS);
  const double smc_after = largest_thrust_step(thrust, switched + kTransferS, 16.0);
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
