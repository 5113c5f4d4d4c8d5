// What one tick of each process's algorithm costs, without DDS: a plant state period (5 RK4
// steps at 1000 Hz), one controller command, one disturbance sample.
#include <benchmark/benchmark.h>

#include "controller/sliding_mode_controller.h"
#include "controller/spiral_reference.h"
#include "disturbance/disturbance_model.h"
#include "plant/plant_simulator.h"
#include "vehicle/thruster_layout.h"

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

}  // namespace
}  // namespace rovsim

BENCHMARK_MAIN();
