// The libraries of all five processes in one loop, without DDS: the plant at 1000 Hz, the
// controller and allocator at 200 Hz, the disturbance at 50 Hz, with the shipped configuration.
// It proves the control design tracks the spiral; the distributed loop is tested in
// tests/integration.
#include <cstdio>

#include <gtest/gtest.h>

#include "allocator/thruster_allocator.h"
#include "controller/controller_config.h"
#include "disturbance/disturbance_model.h"
#include "monitor/run_metrics.h"
#include "plant/plant_config.h"

namespace rovsim {
namespace {

const std::string kScenario = std::string(ROVSIM_SOURCE_DIR) + "/config/paper/";

struct LoopSetup {
  ControlLaw law = ControlLaw::kAsm;
  DisturbancePreset preset = DisturbancePreset::kMedium;
  double duration_s = 30.0;
  std::string gains = "tuned";
};

MetricsSummary run_closed_loop(const LoopSetup& setup) {
  const PlantConfig plant_config =
      PlantConfig::from_config(ConfigNode::load_file(kScenario + "plant.yaml"));
  const ConfigNode controller_file = ConfigNode::load_file(kScenario + "controller.yaml");
  ControllerConfig controller_config = ControllerConfig::from_config(controller_file);
  if (setup.gains != controller_config.gains_preset) {
    const std::string yaml =
        "gains: " + setup.gains + "\nmodel_file: " + ROVSIM_SOURCE_DIR + "/config/vehicle.yaml\n";
    controller_config.gains =
        ControllerConfig::from_config(ConfigNode::from_string(yaml, "override")).gains;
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
  RunMetrics metrics(10.0);

  constexpr int kPhysicsPerControl = 5;      // 1000 Hz / 200 Hz
  constexpr int kControlPerDisturbance = 4;  // 200 Hz / 50 Hz
  const double dt = 1.0 / plant_config.physics_hz;
  PlantInputs inputs;
  bool saturated = false;
  const int control_ticks = static_cast<int>(setup.duration_s * 200.0 + 0.5);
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
    for (int i = 0; i < kPhysicsPerControl; ++i) plant.step(inputs, dt);
  }
  const MetricsSummary s = metrics.summary();
  std::printf(
      "%s %s %s: max rel err %% x %.3f y %.3f z %.3f, rms [m] %.4f %.4f %.4f, "
      "yaw %.4f rad, settle %.2f s, peak %.0f N, chattering %.0f N/s\n",
      to_string(setup.law).c_str(), setup.gains.c_str(), to_string(setup.preset).c_str(),
      s.max_rel_error_pct[0], s.max_rel_error_pct[1], s.max_rel_error_pct[2], s.rms_error_m[0],
      s.rms_error_m[1], s.rms_error_m[2], s.max_yaw_error_rad, s.settle_time_s.value_or(-1.0),
      s.peak_thrust_n, s.chattering_n_per_s);
  return s;
}

// Issue 2's bar, in-process: ASM under the 800 N disturbance stays within 1 % after 10 s.
TEST(ClosedLoopTest, AsmTracksTheSpiralUnderMediumDisturbance) {
  const MetricsSummary s = run_closed_loop({});
  for (int i = 0; i < 3; ++i) EXPECT_LE(s.max_rel_error_pct[i], 1.0) << "axis " << i;
  EXPECT_LE(s.peak_thrust_n, 5000.0);
  ASSERT_TRUE(s.settle_time_s.has_value());
  EXPECT_LT(*s.settle_time_s, 10.0);
}

// The adaptive law keeps tracking at the paper's largest disturbance (1200 N).
TEST(ClosedLoopTest, AsmTracksTheSpiralUnderLargeDisturbance) {
  LoopSetup setup;
  setup.preset = DisturbancePreset::kLarge;
  const MetricsSummary s = run_closed_loop(setup);
  for (int i = 0; i < 3; ++i) EXPECT_LE(s.max_rel_error_pct[i], 1.0) << "axis " << i;
  EXPECT_LE(s.peak_thrust_n, 5000.0);
}

// The SMC baseline chatters: its thrust varies far more than the ASM's.
TEST(ClosedLoopTest, SmcBaselineChattersMoreThanAsm) {
  LoopSetup setup;
  const MetricsSummary asm_run = run_closed_loop(setup);
  setup.law = ControlLaw::kSmc;
  const MetricsSummary smc_run = run_closed_loop(setup);
  EXPECT_GT(smc_run.chattering_n_per_s, 10.0 * asm_run.chattering_n_per_s);
  EXPECT_LE(smc_run.peak_thrust_n, 5000.0);
}

}  // namespace
}  // namespace rovsim
