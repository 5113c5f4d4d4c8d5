// The libraries of all five processes in one loop, without DDS: the plant at 1000 Hz, the
// controller and allocator at 200 Hz, the disturbance at 50 Hz, with the shipped configuration.
// It proves the control design tracks the spiral; the distributed loop is tested in
// tests/integration.
//
// What is scored is checked independently of the code under test: the tracking error is the
// plant's own pose against the spiral of eq. 21–22 written out here (not SpiralReference, not the
// controller's e), at every physics step; the thrust limit is checked on the thrust the plant
// delivered (PlantSimulator::thrust()), not on the allocator's clamped command. The monitor's
// metrics (RunMetrics, fed the controller's error as rov_monitor is) must agree with both.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include <gtest/gtest.h>

#include "allocator/thruster_allocator.h"
#include "controller/controller_config.h"
#include "disturbance/disturbance_model.h"
#include "monitor/run_metrics.h"
#include "plant/plant_config.h"

namespace rovsim {
namespace {

const std::string kScenario = std::string(ROVSIM_SOURCE_DIR) + "/config/paper/";
constexpr double kSettleAfterS = 10.0;  // [s] DESIGN.md §6 default window start
constexpr double kMaxThrustN = 5000.0;  // [N] DESIGN.md §5 f_max, config/paper/vehicle.yaml

// Eq. 21–22 as DESIGN.md §4 reads them: θ = ω t with ω = 0.05π, r² = 25 + 10 (sin θ − cos θ)
// (a circle of radius √75 m about (−5, 5)), x_d = r cos θ, y_d = r sin θ, z_d = +0.25 t (a dive
// in z-down NED, the sign docs/paper-errata.md explains), φ_d = θ_d = 0, ψ_d = ω t.
Vector6d spiral_pose(double t) {
  const double omega = 0.05 * M_PI;
  const double theta = omega * t;
  const double r = std::sqrt(25.0 + 10.0 * (std::sin(theta) - std::cos(theta)));
  Vector6d pose;
  pose << r * std::cos(theta), r * std::sin(theta), 0.25 * t, 0.0, 0.0, omega * t;
  return pose;
}

struct LoopSetup {
  ControlLaw law = ControlLaw::kAsm;
  DisturbancePreset preset = DisturbancePreset::kMedium;
  double duration_s = 30.0;
  std::string gains = "tuned";
  double model_error_scale = 1.0;                  // model_error.mass_scale and damping_scale
  std::optional<double> thruster_time_constant_s;  // [s] overrides plant.yaml
};

struct LoopResult {
  MetricsSummary metrics;                // RunMetrics over the controller's own error
  Vector3d max_rel_error_pct;            // independent: plant pose against spiral_pose, t >= 10 s
  Vector3d max_abs_error_m;              // the same, in metres
  double max_yaw_error_rad = 0.0;        // independent, t >= 10 s
  double peak_delivered_thrust_n = 0.0;  // max |f_i| the plant delivered, every physics step
  double max_command_lag_n = 0.0;        // max |delivered − commanded| of a healthy thruster [N]
};

LoopResult run_closed_loop(const LoopSetup& setup) {
  PlantConfig plant_config =
      PlantConfig::from_config(ConfigNode::load_file(kScenario + "plant.yaml"));
  if (setup.thruster_time_constant_s) {
    plant_config.thruster_time_constant_s = *setup.thruster_time_constant_s;
  }
  const ConfigNode controller_file = ConfigNode::load_file(kScenario + "controller.yaml");
  ControllerConfig controller_config = ControllerConfig::from_config(controller_file);
  if (setup.gains != controller_config.gains_preset || setup.model_error_scale != 1.0) {
    // The keys scripts/experiment edits, read through the same config code as rov_controller.
    const std::string scale = std::to_string(setup.model_error_scale);
    const std::string yaml = "gains: " + setup.gains + "\nmodel_file: " + ROVSIM_SOURCE_DIR +
                             "/config/paper/vehicle.yaml\nmodel_error: {mass_scale: " + scale +
                             ", damping_scale: " + scale + "}\n";
    const ControllerConfig edited =
        ControllerConfig::from_config(ConfigNode::from_string(yaml, "override"));
    controller_config.gains = edited.gains;
    controller_config.nominal_model = edited.nominal_model;
    // The premise: the controller's model really is off by the scale.
    EXPECT_DOUBLE_EQ(controller_config.nominal_model.mass,
                     setup.model_error_scale * plant_config.vehicle.mass);
    EXPECT_DOUBLE_EQ(controller_config.nominal_model.linear_damping[0],
                     setup.model_error_scale * plant_config.vehicle.linear_damping[0]);
  }
  DisturbanceConfig disturbance_config = DisturbanceConfig::from_config(
      ConfigNode::load_file(kScenario + "disturbance.yaml").section("model"));
  disturbance_config.preset = setup.preset;

  PlantSimulator plant(VehicleModel(plant_config.vehicle), plant_config.layout,
                       plant_config.thruster_time_constant_s, plant_config.initial);
  SlidingModeController controller(VehicleModel(controller_config.nominal_model),
                                   controller_config.gains, setup.law);
  const auto reference = controller_config.make_reference();
  ThrusterAllocator allocator(plant_config.layout);
  DisturbanceModel disturbance(disturbance_config);
  RunMetrics metrics(kSettleAfterS);

  LoopResult result;
  Vector3d amplitude = Vector3d::Zero();  // A_i = max_t |η_d,i| (DESIGN.md §6)
  Vector3d max_abs_error = Vector3d::Zero();
  auto score = [&](double t) {
    const Vector6d desired = spiral_pose(t);
    const Vector6d pose = plant.eta();
    amplitude = amplitude.cwiseMax(desired.head<3>().cwiseAbs());
    result.peak_delivered_thrust_n =
        std::max(result.peak_delivered_thrust_n, plant.thrust().cwiseAbs().maxCoeff());
    if (t < kSettleAfterS) return;
    max_abs_error = max_abs_error.cwiseMax((pose - desired).head<3>().cwiseAbs());
    const double yaw_error = pose[5] - desired[5];
    result.max_yaw_error_rad = std::max(
        result.max_yaw_error_rad, std::abs(std::atan2(std::sin(yaw_error), std::cos(yaw_error))));
  };

  constexpr int kPhysicsPerControl = 5;      // 1000 Hz / 200 Hz
  constexpr int kControlPerDisturbance = 4;  // 200 Hz / 50 Hz
  const double dt = 1.0 / plant_config.physics_hz;
  PlantInputs inputs = PlantInputs::idle(plant_config.layout.count());
  bool saturated = false;
  const int control_ticks = static_cast<int>(setup.duration_s * 200.0 + 0.5);
  score(plant.time());
  for (int k = 0; k < control_ticks; ++k) {
    if (k % kControlPerDisturbance == 0) {
      const DisturbanceSample d = disturbance.sample(plant.time());
      inputs.current_ned = d.current_ned;
      inputs.external_wrench_body = d.wrench_body;
    }
    const ReferencePoint ref = reference->at(plant.time());
    const ControllerOutput out =
        controller.compute(plant.eta(), plant.nu(), ref, k == 0 ? 0.0 : 0.005, saturated);
    const AllocationResult allocation = allocator.allocate(out.tau);
    saturated = !allocation.reachable;
    metrics.add_tracking(plant.time(), ref.eta, out.error);
    metrics.add_thrust(plant.time(), allocation.thrust);
    inputs.thrust_command = allocation.thrust;
    for (int i = 0; i < kPhysicsPerControl; ++i) {
      plant.step(inputs, dt);
      score(plant.time());
      result.max_command_lag_n = std::max(
          result.max_command_lag_n, (plant.thrust() - inputs.thrust_command).cwiseAbs().maxCoeff());
    }
  }
  result.metrics = metrics.summary();
  result.max_abs_error_m = max_abs_error;
  result.max_rel_error_pct = 100.0 * max_abs_error.cwiseQuotient(amplitude);
  const MetricsSummary& s = result.metrics;
  std::printf(
      "%s %s %s model x%.2f lag %.3f s: independent max rel err %% x %.4f y %.4f z %.4f, "
      "yaw %.5f rad, delivered peak %.0f N, delivered − commanded up to %.0f N | monitor: max rel "
      "err %% x %.4f y %.4f z %.4f, "
      "rms [m] %.4f %.4f %.4f, yaw %.5f rad, settle %.2f s, peak %.0f N, chattering %.0f N/s\n",
      to_string(setup.law).c_str(), setup.gains.c_str(), to_string(setup.preset).c_str(),
      setup.model_error_scale, plant_config.thruster_time_constant_s, result.max_rel_error_pct[0],
      result.max_rel_error_pct[1], result.max_rel_error_pct[2], result.max_yaw_error_rad,
      result.peak_delivered_thrust_n, result.max_command_lag_n, s.max_rel_error_pct[0],
      s.max_rel_error_pct[1], s.max_rel_error_pct[2], s.rms_error_m[0], s.rms_error_m[1],
      s.rms_error_m[2], s.max_yaw_error_rad, s.settle_time_s.value_or(-1.0), s.peak_thrust_n,
      s.chattering_n_per_s);
  return result;
}

// The monitor's figures, computed from the controller's own error at the 200 Hz control ticks,
// agree with the independent ones computed at every 1 kHz physics step: a wrong reference, a
// wrong error or a wrong metric would split them. Measured: within 0.01 % of each other (the
// monitor's A_z ends at the last control tick, 29.995 s, so its z figure is 0.02 % higher).
void expect_monitor_agrees(const LoopResult& r) {
  constexpr double kAgreement = 0.005;  // relative
  for (int i = 0; i < 3; ++i) {
    EXPECT_LE(r.metrics.max_rel_error_pct[i], r.max_rel_error_pct[i] * (1.0 + kAgreement)) << i;
    EXPECT_GE(r.metrics.max_rel_error_pct[i], r.max_rel_error_pct[i] * (1.0 - kAgreement)) << i;
    EXPECT_LE(r.metrics.rms_error_m[i], r.max_abs_error_m[i] * 1.0001) << i;
    EXPECT_GT(r.metrics.rms_error_m[i], 0.0) << i;
  }
  EXPECT_LE(r.metrics.max_yaw_error_rad, r.max_yaw_error_rad * (1.0 + kAgreement));
  EXPECT_GE(r.metrics.max_yaw_error_rad, r.max_yaw_error_rad * (1.0 - kAgreement));
}

// Bounds on the independent figures: max relative error per axis [%] and max |e_ψ| [rad].
void expect_tracks_within(const LoopResult& r, const Vector3d& max_rel_error_pct,
                          double max_yaw_error_rad) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_LE(r.max_rel_error_pct[i], max_rel_error_pct[i]) << "axis " << i;
  }
  EXPECT_LE(r.max_yaw_error_rad, max_yaw_error_rad);
  // The thrust the plant delivered stayed within f_max (and the thrusters were worked hard).
  EXPECT_LE(r.peak_delivered_thrust_n, kMaxThrustN);
  EXPECT_GT(r.peak_delivered_thrust_n, 0.5 * kMaxThrustN);
  expect_monitor_agrees(r);
}

// Issue 2's bar (1 %) with bounds at about 3× what the loop achieves. Measured (ASM, tuned,
// medium, plant pose against eq. 21–22 at 1 kHz, t >= 10 s): max rel err x 0.054 %, y 0.023 %,
// z 0.013 %, yaw 0.00011 rad; settles (2 % band) at 3.5 s.
TEST(ClosedLoopTest, AsmTracksTheSpiralUnderMediumDisturbance) {
  const LoopResult r = run_closed_loop({});
  expect_tracks_within(r, Vector3d(0.16, 0.07, 0.04), 0.00035);
  EXPECT_EQ(r.max_command_lag_n, 0.0);  // no lag: the plant delivers the command at once
  ASSERT_TRUE(r.metrics.settle_time_s.has_value());
  EXPECT_LT(*r.metrics.settle_time_s, 10.0);
}

// The adaptive law keeps tracking at the paper's largest disturbance (1200 N). Measured: x
// 0.057 %, y 0.026 %, z 0.020 %, yaw 0.00011 rad.
TEST(ClosedLoopTest, AsmTracksTheSpiralUnderLargeDisturbance) {
  LoopSetup setup;
  setup.preset = DisturbancePreset::kLarge;
  expect_tracks_within(run_closed_loop(setup), Vector3d(0.17, 0.08, 0.06), 0.00035);
}

// The "uncertain parameters" case (scripts/experiment's asm-model20-large): the controller's
// nominal mass, inertia, added mass and damping are 20 % below the plant's (model_error 0.8),
// under the large disturbance; d̂ has to absorb the mismatch (about 0.2 · 4900 N of surge
// damping at 1 m/s), so the error is ten times the exact-model one but stays inside issue 2's
// 1 % on y and z. Measured: x 0.57 %, y 0.11 %, z 0.21 %, yaw 0.00073 rad.
TEST(ClosedLoopTest, AsmTracksWithTwentyPercentModelError) {
  LoopSetup setup;
  setup.preset = DisturbancePreset::kLarge;
  setup.model_error_scale = 0.8;
  expect_tracks_within(run_closed_loop(setup), Vector3d(1.7, 0.33, 0.63), 0.0022);
}

// Thruster lag on (T = 0.1 s, the plant's thruster_time_constant_s) under the medium
// disturbance: the delivered thrust trails the command (by up to kN in the start-up), and the
// loop, whose surface converges over ~0.25 s (1/R, 1/λ), tracks about as well as without it.
// Measured: x 0.059 %, y 0.025 %, z 0.014 %, yaw 0.00012 rad.
TEST(ClosedLoopTest, AsmTracksWithThrusterLag) {
  LoopSetup setup;
  setup.thruster_time_constant_s = 0.1;
  const LoopResult r = run_closed_loop(setup);
  expect_tracks_within(r, Vector3d(0.18, 0.075, 0.042), 0.00036);
  EXPECT_GT(r.max_command_lag_n, 100.0);  // the lag really was on
}

// The SMC baseline chatters: its thrust varies far more than the ASM's, and still tracks.
TEST(ClosedLoopTest, SmcBaselineChattersMoreThanAsm) {
  LoopSetup setup;
  const LoopResult asm_run = run_closed_loop(setup);
  setup.law = ControlLaw::kSmc;
  const LoopResult smc_run = run_closed_loop(setup);
  EXPECT_GT(smc_run.metrics.chattering_n_per_s, 10.0 * asm_run.metrics.chattering_n_per_s);
  // Measured: x 0.029 %, y 0.0076 %, z 0.0075 %, yaw 0.00037 rad.
  expect_tracks_within(smc_run, Vector3d(0.09, 0.023, 0.023), 0.0011);
}

}  // namespace
}  // namespace rovsim
