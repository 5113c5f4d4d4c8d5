// Tests of the shipped BlueROV2 Heavy (config/bluerov2-heavy/vehicle.yaml) in the plant against
// hand calculations from its own published coefficients (von Benzon et al. 2022, Table A1) and its
// thrusters' dynamics (T200 datasheet).
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "plant/plant_simulator.h"
#include "vehicle/vehicle_file.h"

namespace rovsim {
namespace {

constexpr double kDt = 0.01;  // [s]

VehicleDescription heavy() {
  return VehicleDescription::load(std::string(ROVSIM_SOURCE_DIR) +
                                  "/config/bluerov2-heavy/vehicle.yaml");
}

// Positive root of q x² + l x − F = 0: the steady speed against linear and quadratic damping.
double steady_speed(double linear, double quadratic, double force) {
  return (-linear + std::sqrt(linear * linear + 4.0 * quadratic * force)) / (2.0 * quadratic);
}

void run(PlantSimulator& plant, const PlantInputs& inputs, double duration) {
  const int steps = static_cast<int>(std::lround(duration / kDt));
  for (int k = 0; k < steps; ++k) plant.step(inputs, kDt);
}

// Proves the steady surge speed under a 20 N force at the CG is the root of
// X_u u + X_|u|u u|u| = F with Table A1's 13.7 and 141: u = (−13.7 + √(13.7² + 4·141·20)) / 282
// = 0.3312 m/s. Neutral (B = W) so that heave stays out; the time constant is about
// (m − X_u̇) / (X_u + 2 X_|u|u u) = 19.9 / 107 ≈ 0.19 s, so 30 s leaves nothing of the transient.
TEST(BlueRov2ModelTest, SteadySurgeIsTheRootOfItsDamping) {
  VehicleDescription v = heavy();
  v.body.buoyancy = v.body.weight;
  PlantSimulator plant(VehicleModel(v.body), v.layout, 0.0);
  PlantInputs inputs = PlantInputs::idle(v.layout.count());
  inputs.external_wrench_body[0] = 20.0;
  run(plant, inputs, 30.0);
  const double expected = steady_speed(13.7, 141.0, 20.0);
  EXPECT_NEAR(expected, 0.3312, 1e-4);
  constexpr double kSpeedTol = 1e-9;  // [m/s]
  EXPECT_NEAR(plant.nu()[0], expected, kSpeedTol);
  for (int i = 1; i < kDof; ++i) EXPECT_NEAR(plant.nu()[i], 0.0, kSpeedTol) << i;
}

// Proves the Heavy, left alone, sinks at the root of Z_w w + Z_|w|w w|w| = W − B with W = 132.57
// and B = 131.588 N: 33 w + 190 w² = 0.982 gives w = 0.02590 m/s, level (B acts above the CG on
// the vertical through it, so no moment).
TEST(BlueRov2ModelTest, SinksAtTheSpeedItsNetWeightGives) {
  const VehicleDescription v = heavy();
  PlantSimulator plant(VehicleModel(v.body), v.layout, 0.0);
  run(plant, PlantInputs::idle(v.layout.count()), 30.0);
  const double net_weight = v.body.weight - v.body.buoyancy;
  EXPECT_NEAR(net_weight, 0.982, 1e-9);
  const double expected = steady_speed(33.0, 190.0, net_weight);
  EXPECT_NEAR(expected, 0.02590, 1e-5);
  constexpr double kSpeedTol = 1e-9;  // [m/s]
  EXPECT_NEAR(plant.nu()[2], expected, kSpeedTol);
  EXPECT_NEAR(plant.eta()[4], 0.0, 1e-12);  // level
}

// Proves the Heavy's thrusters deliver what Table A1's geometry gives by hand: surge from the
// four horizontal ones at ±45° (f on T1, T2 and −f on T3, T4 push forwards, 4 c f in all), with
// the pitch moment of their 0.085 m offset below the CG (4 · 0.085 · c f) and nothing else.
TEST(BlueRov2ModelTest, HorizontalThrustersGiveSurgeAndTheirPitchMoment) {
  const VehicleDescription v = heavy();
  const double c = std::sqrt(0.5);
  ThrustVector f = ThrustVector::Zero(8);
  f << 10.0, 10.0, -10.0, -10.0, 0, 0, 0, 0;
  const Vector6d tau = v.layout.configuration_matrix() * f;
  Vector6d expected;
  expected << 4 * c * 10.0, 0, 0, 0, 4 * 0.085 * c * 10.0, 0;
  EXPECT_TRUE(tau.isApprox(expected, 1e-6)) << tau.transpose();  // YAML's c to 7 places
}

// Proves issue 21's thruster test in the plant with the shipped file: a step of 30 N on thruster 1
// of the Heavy is delivered, as rovsim/state's thrust reports it, as a first-order response whose
// fitted time constant is within 5 % of vehicle.yaml's time_constant_s, towards the forward
// curve's value for 30 N: 17.882 + (30 − 25.7) (23.842 − 17.882) / (30.84 − 25.7) = 22.868 N
// (the T200 at 16 V under a linear driver). The slew limit stays out of it: the step's initial
// rate, 22.868 / 0.15 = 152 N/s, is below 300 N/s.
TEST(BlueRov2ModelTest, ThrusterStepResponseHasTheTimeConstantOfItsFile) {
  const VehicleDescription v = heavy();
  const ThrusterDynamicsParams& yaml = v.thruster_dynamics.at(0);
  ASSERT_GT(yaml.time_constant_s, 0.0);
  PlantSimulator plant(VehicleModel(v.body), v.layout, v.thruster_dynamics);
  PlantInputs inputs = PlantInputs::idle(v.layout.count());
  inputs.thrust_command[0] = 30.0;
  const double final_thrust = 17.882 + (30.0 - 25.7) * (23.842 - 17.882) / (30.84 - 25.7);
  constexpr double kStep = 0.001;  // [s] the plant's 1 kHz
  // ln(1 − f/f_final) = −t/τ, least squares through the origin over 5–95 % of the rise.
  double sum_tt = 0.0;
  double sum_ty = 0.0;
  for (int k = 1; k <= 2000; ++k) {
    plant.step(inputs, kStep);
    const double fraction = plant.thrust()[0] / final_thrust;
    if (fraction < 0.05 || fraction > 0.95) continue;
    sum_tt += (k * kStep) * (k * kStep);
    sum_ty += (k * kStep) * std::log(1.0 - fraction);
  }
  const double tau = -sum_tt / sum_ty;
  std::printf("thruster 1: fitted time constant %.6f s, vehicle.yaml %.3f s\n", tau,
              yaml.time_constant_s);
  constexpr double kTimeConstantTol = 0.05;  // relative, issue 21's bar
  EXPECT_NEAR(tau, yaml.time_constant_s, kTimeConstantTol * yaml.time_constant_s);
  EXPECT_NEAR(plant.thrust()[0], final_thrust, 1e-3);  // 2 s = 13 τ: e⁻¹³ · 23 N ≈ 0.05 mN
  for (int i = 1; i < v.layout.count(); ++i) EXPECT_EQ(plant.thrust()[i], 0.0) << i;
}

}  // namespace
}  // namespace rovsim
