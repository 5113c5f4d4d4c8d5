// What one tick of each process's algorithm costs, without DDS: a plant state period (5 RK4
// steps at 1000 Hz), one controller command, one disturbance sample; and the tethered
// BlueROV2 Heavy of config/bluerov2-tether (issue 30): its plant's RK4 step with and without the
// cable and the waves, and the cable's own parts (a step with fixed ends, the water at its
// nodes).
#include <benchmark/benchmark.h>

#include "common/config.h"
#include "controller/sliding_mode_controller.h"
#include "controller/spiral_reference.h"
#include "disturbance/disturbance_model.h"
#include "plant/plant_config.h"
#include "plant/plant_simulator.h"
#include "vehicle/thruster_layout.h"
#include "water/wave_field.h"

namespace rovsim {
namespace {

void BM_PlantStatePeriod(benchmark::State& state) {
  PlantSimulator plant(VehicleModel(VehicleParams{}), ThrusterLayout::paper_default(), 0.0);
  PlantInputs inputs = PlantInputs::idle(ThrusterLayout::paper_default().count());
  inputs.thrust_command.setConstant(1000.0);
  inputs.current_ned << 0.1, 0.05, 0.0;
  for (auto _ : state) {
    for (int k = 0; k < 5; ++k) plant.step(inputs, 0.001);
    benchmark::DoNotOptimize(plant.nu());
  }
}
BENCHMARK(BM_PlantStatePeriod);

void BM_PlantRk4Step(benchmark::State& state) {
  PlantSimulator plant(VehicleModel(VehicleParams{}), ThrusterLayout::paper_default(), 0.0);
  PlantInputs inputs = PlantInputs::idle(ThrusterLayout::paper_default().count());
  inputs.thrust_command.setConstant(1000.0);
  for (auto _ : state) {
    plant.step(inputs, 0.001);
    benchmark::DoNotOptimize(plant.nu());
  }
}
BENCHMARK(BM_PlantRk4Step);

void BM_ControllerCommand(benchmark::State& state) {
  const ControlLaw law = state.range(0) == 0 ? ControlLaw::kAsm : ControlLaw::kSmc;
  SlidingModeController controller(VehicleModel(VehicleParams{}), SlidingModeGains{}, law);
  const SpiralReference spiral{SpiralParams{}};
  Vector6d eta, nu;
  eta << 1.0, 2.0, 3.0, 0.01, -0.02, 0.5;
  nu << 0.2, 0.1, 0.05, 0.01, 0.0, 0.1;
  double t = 0.0;
  for (auto _ : state) {
    const ControllerOutput out = controller.compute(eta, nu, spiral.at(t), 0.005, false);
    benchmark::DoNotOptimize(out.tau);
    t += 0.005;
  }
}
BENCHMARK(BM_ControllerCommand)->Arg(0)->Arg(1)->ArgName("smc");

void BM_DisturbanceSample(benchmark::State& state) {
  DisturbanceModel model{DisturbanceConfig{}};
  double t = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(model.sample(t));
    t += 0.02;
  }
}
BENCHMARK(BM_DisturbanceSample);

// config/bluerov2-tether's plant.yaml (its vehicle file, 50 segments of Fathom tether) and its
// sea (disturbance.yaml's waves: a 0.5 m JONSWAP sea of 32 components).
const std::string kTetherScenario = std::string(ROVSIM_SOURCE_DIR) + "/config/bluerov2-tether";
PlantConfig tether_plant_config() {
  return PlantConfig::from_config(ConfigNode::load_file(kTetherScenario + "/plant.yaml"));
}
std::shared_ptr<const WaveField> tether_scenario_sea() {
  const ConfigNode waves = ConfigNode::load_file(kTetherScenario + "/disturbance.yaml")
                               .section("model")
                               .section("waves");
  SeaState sea = SeaState::from_config(waves);
  sea.depth_m = 30.0;
  return std::make_shared<const WaveField>(sea);
}

// One physics step (1 ms) of the tethered vehicle: range(0) 1 with the tether, range(1) 1 with
// the waves. The thrust holds it roughly on station against the current.
void BM_TetheredPlantStep(benchmark::State& state) {
  const PlantConfig c = tether_plant_config();
  PlantSimulator plant(VehicleModel(c.vehicle), c.layout, c.thruster_dynamics, c.initial);
  if (state.range(0) != 0) {
    plant.attach_tether(c.tether, c.tether_attachment, c.water.density_kg_m3, c.water.gravity_m_s2);
  }
  PlantInputs inputs = PlantInputs::idle(c.layout.count());
  inputs.current_ned << 0.5, 0.0, 0.0;
  if (state.range(1) != 0) inputs.waves = tether_scenario_sea();
  for (auto _ : state) {
    plant.step(inputs, 1.0 / c.physics_hz);
    benchmark::DoNotOptimize(plant.nu());
  }
  state.counters["sim_s_per_s"] =
      benchmark::Counter(1.0 / c.physics_hz, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_TetheredPlantStep)
    ->Args({0, 0})
    ->Args({0, 1})
    ->Args({1, 0})
    ->Args({1, 1})
    ->ArgNames({"tether", "waves"});

// The cable alone: one RK4 step (four stages' accelerations of its 49 interior nodes) with both
// ends fixed, its water held.
void BM_TetherStepFixedEnds(benchmark::State& state) {
  const PlantConfig c = tether_plant_config();
  TetherModel tether(c.tether, c.water.density_kg_m3, c.water.gravity_m_s2);
  TetherEnds ends;
  ends.top = c.tether.top.position(0.0);
  ends.bottom = Vector3d(0.0, 0.0, 5.0);
  tether.lay_straight(ends.top, ends.bottom);
  tether.update_water(Vector3d(0.5, 0.0, 0.0), nullptr, 0.0);
  double t = 0.0;
  for (auto _ : state) {
    tether.step(t, 0.001, [&](double) { return ends; });
    t += 0.001;
    benchmark::DoNotOptimize(tether.positions().data());
  }
}
BENCHMARK(BM_TetherStepFixedEnds);

// The water at every node (what the plant asks 50 times a second): the current alone, or with
// the scenario's sea.
void BM_TetherUpdateWater(benchmark::State& state) {
  const PlantConfig c = tether_plant_config();
  TetherModel tether(c.tether, c.water.density_kg_m3, c.water.gravity_m_s2);
  tether.lay_straight(c.tether.top.position(0.0), Vector3d(0.0, 0.0, 5.0));
  const std::shared_ptr<const WaveField> sea =
      state.range(0) != 0 ? tether_scenario_sea() : nullptr;
  double t = 20.0;
  for (auto _ : state) {
    tether.update_water(Vector3d(0.5, 0.0, 0.0), sea.get(), t);
    t += 0.02;
  }
}
BENCHMARK(BM_TetherUpdateWater)->Arg(0)->Arg(1)->ArgName("waves");

}  // namespace
}  // namespace rovsim

BENCHMARK_MAIN();
