// A 3000 N body-force step into the five real processes, asserted from the monitor's record:
// - physics (lockstep, the step scheduled at an exact sim time in rov_sim): the ASM controller
//   is back inside 2 % relative error within 10 s of the step's end. Real time is not the
//   point of this claim; lockstep makes it deterministic and takes 1 s instead of 30.
// - the live path (real time, rov_inject): the step lands in the record when rov_inject says
//   it was applied and lasts as long as it asked. (Every command's confirmation in both clocks:
//   InjectLiveCommandsTest.)
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "tests/integration/inject_test_support.h"

namespace rovsim::testing {
namespace {

constexpr double kBandPct = 2.0;            // DESIGN.md §6
constexpr double kRecoveryLimitS = 5.0;     // [s] issue 4 asks 10 s; measured 1.6 s in-process
constexpr double kStepN = 3000.0;           // issue 4
constexpr double kStepS = 5.0;              // issue 4
constexpr double kInjectAt = 14.0;          // [s] sim time: after the start-up transient
constexpr double kAmplitudeN = 800.0;       // medium preset of config/paper (eq. 25)
constexpr double kForceOmega = 0.1 * M_PI;  // eq. 24
// The model's force noise is σ = 20 N per sample: 6σ separates "step on" from "step off".
constexpr double kForceNoiseBoundN = 120.0;
constexpr double kEdgeS = 0.03;         // [s] 1.5 generator periods
constexpr double kMaxThrustN = 5000.0;  // per thruster, config/paper/vehicle.yaml
// MEASURED figures, then the bounds set from them.
constexpr double kFeltFactor = 2.0;
constexpr double kRecoveredFactor = 1.5;

// The disturbance record shows a kStepN surge step from `start` to `end`: Δf_x − A sin(ω t) is
// 3000 N (± noise) inside, 0 outside, and the samples of the step span [start, end) to a
// generator period (0.02 s at 50 Hz, doubled for a real-time sample that repeats a sim time).
void expect_step_in_record(const CsvTable& disturbance, double start, double end) {
  ASSERT_GT(disturbance.rows(), 0u);
  double first_on = 1e9, last_on = -1e9, last = 0.0;
  for (std::size_t r = 0; r < disturbance.rows(); ++r) {
    const double t = disturbance.number(r, "sim_time");
    last = std::max(last, t);
    const double extra = disturbance.number(r, "X") - kAmplitudeN * std::sin(kForceOmega * t);
    const bool in_step = t >= start - 1e-6 && t < end - 1e-6;
    if (in_step) first_on = std::min(first_on, t), last_on = std::max(last_on, t);
    // In real time a sample may repeat a sim time: leave one period either side of the edges.
    if (std::abs(t - start) < kEdgeS || std::abs(t - end) < kEdgeS) continue;
    EXPECT_NEAR(extra, in_step ? kStepN : 0.0, kForceNoiseBoundN) << "t = " << t;
  }
  EXPECT_GT(last, end + 10 * kEdgeS) << "the record ends before the step was seen to end";
  EXPECT_NEAR(first_on, start, 1e-6);
  EXPECT_NEAR(last_on, end, kEdgeS + 0.02);
}

TEST(InjectForceStepTest, AsmRecoversWithinTenSecondsOfA3000NewtonStep) {
  constexpr double kDuration = 30.0;  // the step ends at 19 s; 5 s to recover; the rest to stay
  const std::string scenario = scheduled_scenario(
      "inject_force_step_scenario", "[{at_s: 14, command: \"force 3000 0 0 --for 5\"}]");
  const std::string out = fresh_dir("inject_force_step");
  const ExitStatus sim = run_lockstep_sim(scenario, 122, out, kDuration);
  ASSERT_TRUE(sim.exited && sim.code == 0) << read_file(out + "/rov_sim.log");
  const std::string log = read_file(out + "/rov_sim.log");
  EXPECT_NE(log.find("t = 14.000 s: scheduled event 1/1 (at_s 14) 'force 3000 0 0 --for 5' "
                     "applied: force (3000, 0, 0) N"),
            std::string::npos)
      << log;
  const double start = kInjectAt;
  const double end = start + kStepS;
  const CsvTable disturbance = CsvTable::read(out + "/csv/disturbance.csv");
  ASSERT_GT(disturbance.rows(), 1000u);
  expect_step_in_record(disturbance, start, end);

  // Scored on the plant's pose against the spiral computed on its own (not the controller's e).
  const CsvTable state = CsvTable::read(out + "/csv/state.csv");
  const TrackingRecord tracking = spiral_tracking_record(state);
  ASSERT_GE(tracking.end(), end + kRecoveryLimitS + 2.0) << "the record ends too early";
  const double before = tracking.max_pct(10.0, start);
  const double during = tracking.max_pct(start, end + kEdgeS);
  const double band = kRecoveredFactor * before;
  const double back = tracking.last_outside(end, band);
  std::printf(
      "3000 N step from t = %.3f to %.3f s: max rel err %.3f %% before (from 10 s), %.3f %% "
      "during, %.3f %% in the 10 s after, %.3f %% from then to the end; back inside %.3f %% "
      "(%.1fx before) from t = %.3f s (%.3f s after the step); peak delivered thrust %.0f N\n",
      start, end, before, during, tracking.max_pct(end, end + kRecoveryLimitS),
      tracking.max_pct(end + kRecoveryLimitS, tracking.end()), band, kRecoveredFactor, back,
      back - end, peak_delivered_thrust(state));
  // The step was felt: without it (or with a controller that ignores it) `during` would not
  // stand out from `before`, and "recovered" would prove nothing.
  EXPECT_GE(during, kFeltFactor * before);
  EXPECT_LE(during, kBandPct);
  // Recovered: back near the pre-step error, not merely inside the 2 % band it never left.
  EXPECT_LE(back - end, kRecoveryLimitS);
  EXPECT_LE(tracking.max_pct(end + kRecoveryLimitS, tracking.end()), band);
  EXPECT_LE(peak_delivered_thrust(state), kMaxThrustN);
}

// rov_inject's force step into the running real-time loop: confirmed with its sim time, and the
// record shows 3000 N from that time for the 1 s asked (a short step: the physics after a long
// one is the test above).
TEST(InjectForceStepTest, LiveStepIsRecordedFromItsAppliedTimeForItsDuration) {
  constexpr double kLiveStepS = 1.0;
  LoopOptions options;
  options.domain = 95;
  options.duration_s = 120.0;  // longer than needed: stopped once the step is seen to end
  LiveLoop loop("inject_force_step_live", options);
  ASSERT_TRUE(loop.wait_for_sim_time(1.0, 60.0)) << loop.log("plant");
  std::string output;
  const ExitStatus inject = loop.inject({"force", "3000", "0", "0", "--for", "1"}, output);
  ASSERT_TRUE(inject.exited && inject.code == 0) << output;
  EXPECT_NE(output.find("step for 1 s"), std::string::npos) << output;
  const double start = applied_time(output);
  ASSERT_GT(start, 1.0 - 0.1) << output;
  const double end = start + kLiveStepS;
  ASSERT_TRUE(loop.wait_for_sim_time(end + 1.0, 60.0)) << loop.log("plant");
  loop.finish(0.0);
  expect_step_in_record(loop.csv("disturbance"), start, end);
  EXPECT_LE(peak_delivered_thrust(loop.csv("state")), kMaxThrustN);
  EXPECT_NE(loop.log("disturbance").find("applied: force (3000, 0, 0) N"), std::string::npos)
      << loop.log("disturbance");
}

}  // namespace
}  // namespace rovsim::testing
