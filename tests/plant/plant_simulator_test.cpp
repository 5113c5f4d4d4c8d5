// Tests of plant/plant_simulator.h: steady speeds, restoring, current, thruster lag and faults,
// and the order of the RK4 integrator.
#include "plant/plant_simulator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "common/frames.h"
#include "tests/support/allocation_counter.h"

namespace rovsim {
namespace {

constexpr double kDt = 0.01;            // [s] step for the physics tests (the node runs 1 kHz)
constexpr double kRoundOffTol = 1e-12;  // relative/absolute round-off on unit-size quantities
constexpr double kSteadyTol = 1e-9;     // what a decayed transient leaves, in SI units

// The paper's vehicle with B raised to W, so that it neither sinks nor rises.
VehicleParams neutral_params() {
  VehicleParams p;
  p.buoyancy = p.weight;
  return p;
}

PlantSimulator make_plant(const VehicleParams& params, double time_constant = 0.0,
                          const PlantInitialState& initial = {}) {
  return PlantSimulator(VehicleModel(params), ThrusterLayout::paper_default(), time_constant,
                        initial);
}

// The paper's eight thrusters at rest, all healthy.
PlantInputs idle() {
  return PlantInputs::idle(8);
}

void run(PlantSimulator& plant, const PlantInputs& inputs, double duration, double dt = kDt) {
  const int steps = static_cast<int>(std::lround(duration / dt));
  for (int k = 0; k < steps; ++k) plant.step(inputs, dt);
}

// Positive root of a x² + b x − c = 0 (steady speed against linear + quadratic damping).
double steady_speed(double linear, double quadratic, double force) {
  return (-linear + std::sqrt(linear * linear + 4.0 * quadratic * force)) / (2.0 * quadratic);
}

// Proves the thrust path reaches the steady surge speed of Table 2's damping: thrusters 1–4 at
// f = 1000 / (4c) N each (c = √½) give τ = (1000, 0, 0, 0, 0, 0) (the sway parts ±c f and the yaw
// moments ±2c f cancel), and 3610 u + 952 u² = 1000 has the root u ≈ 0.2593 m/s (DESIGN.md §2).
// W = B, so heave and pitch do not couple in. Time constant M₁₁ / D₁₁ ≈ 4136 / 3610 ≈ 1.1 s, so
// 40 s is dozens of time constants.
TEST(PlantSimulatorTest, SteadySurgeUnderConstantForce) {
  PlantSimulator plant = make_plant(neutral_params());
  PlantInputs inputs = idle();
  const double f = 1000.0 / (4.0 * std::sqrt(0.5));
  inputs.thrust_command.head<4>().setConstant(f);
  run(plant, inputs, 40.0);
  const double expected_u = steady_speed(3610.0, 952.0, 1000.0);
  EXPECT_NEAR(expected_u, 0.2593, 1e-4);  // the figure DESIGN.md quotes, to 4 places
  constexpr double kSpeedTol = 1e-9;  // [m/s] the transient decays like e^(−t / 1 s): gone by 40 s
  EXPECT_NEAR(plant.nu()[0], expected_u, kSpeedTol);
  for (int i = 1; i < kDof; ++i) EXPECT_NEAR(plant.nu()[i], 0.0, kSteadyTol) << "i = " << i;
  EXPECT_TRUE(
      plant.thrust_wrench().isApprox((Vector6d() << 1000, 0, 0, 0, 0, 0).finished(), kSteadyTol))
      << plant.thrust_wrench().transpose();
  // x advances at u and nothing else moves; ν̇ has died out.
  EXPECT_GT(plant.eta()[0], expected_u * 30.0);
  EXPECT_NEAR(plant.eta()[1], 0.0, kSteadyTol);
  EXPECT_LT(plant.nu_dot().norm(), kSteadyTol);
}

// Proves the paper's W and B (49 N heavy) sink the unpowered vehicle at the steady heave speed
// 11772 w + 3561 w² = 49 → w ≈ 0.004157 m/s, level, with z growing at that rate. Time constant
// M₃₃ / D₃₃ = 5500 / 11772 ≈ 0.47 s.
TEST(PlantSimulatorTest, HeavyVehicleSinksAtSteadySpeed) {
  PlantSimulator plant = make_plant(VehicleParams{});
  constexpr double kDuration = 30.0;  // [s]
  run(plant, idle(), kDuration);
  const double expected_w = steady_speed(11772.0, 3561.0, 24574.0 - 24525.0);
  EXPECT_NEAR(expected_w, 0.004157, 1e-6);  // the root, to 4 significant figures
  constexpr double kSpeedTol = 1e-9;        // [m/s]
  EXPECT_NEAR(plant.nu()[2], expected_w, kSpeedTol);
  // z = w (t − lag): the start-up from rest loses about one time constant's worth of depth.
  EXPECT_GT(plant.eta()[2], expected_w * (kDuration - 1.0));
  EXPECT_LT(plant.eta()[2], expected_w * kDuration);
  for (int i : {0, 1, 3, 4, 5}) EXPECT_NEAR(plant.eta()[i], 0.0, kRoundOffTol) << "i = " << i;
}

// Proves buoyancy rights the vehicle: from φ = 0.3 rad, θ = 0.2 rad it returns to level. Roll:
// stiffness −z_b B = 12262.5 N·m/rad against 440 + 9810 kg·m², ω_n ≈ 1.09 rad/s, linear damping
// ratio 1664 / (2 √(12262.5·10250)) ≈ 0.074, decay time ≈ 12 s; pitch: ω_n ≈ 0.77 rad/s,
// ζ ≈ 0.061, decay time ≈ 21 s. After 150 s the envelope is below 0.2·e^(−150/21) ≈ 2e−4 rad.
TEST(PlantSimulatorTest, RollAndPitchReturnToLevel) {
  PlantInitialState initial;
  initial.eta << 0.0, 0.0, 0.0, 0.3, 0.2, 0.0;
  PlantSimulator plant = make_plant(VehicleParams{}, 0.0, initial);
  EXPECT_NEAR(plant.eta()[3], 0.3, kRoundOffTol);
  EXPECT_NEAR(plant.eta()[4], 0.2, kRoundOffTol);
  // Early on it oscillates: after half a roll period (π / 1.09 ≈ 2.9 s) φ has swung negative.
  run(plant, idle(), 2.9);
  EXPECT_LT(plant.eta()[3], 0.0);
  run(plant, idle(), 150.0 - 2.9);
  constexpr double kLevelTol = 1e-3;  // [rad]
  EXPECT_LT(std::abs(plant.eta()[3]), kLevelTol);
  EXPECT_LT(std::abs(plant.eta()[4]), kLevelTol);
  EXPECT_LT(plant.nu().tail<3>().norm(), kLevelTol);
}

// The whole state as one vector for error norms: p [m], q (sign-aligned), ν, f / 1000 [kN].
Eigen::Matrix<double, 21, 1> state_vector(const PlantSimulator& plant,
                                          const Eigen::Quaterniond& reference_attitude) {
  Eigen::Matrix<double, 21, 1> x;
  const double sign = plant.attitude().coeffs().dot(reference_attitude.coeffs()) < 0.0 ? -1.0 : 1.0;
  x << plant.eta().head<3>(), sign * plant.attitude().coeffs(), plant.nu(), plant.thrust() / 1000.0;
  return x;
}

// Proves the integrator is fourth order over the whole state (position, quaternion, ν and the
// thruster lag): the error at t = 2 s against a 1/512-step reference falls by 2⁴ = 16 per halving
// of the step. The manoeuvre is smooth: every velocity component starts positive and is driven
// positive (a constant external wrench and a lagged thrust command), so |ν|ν never meets its kink
// at 0 (the test checks this), and the vehicle yaws, rolls and pitches as it goes.
TEST(PlantSimulatorTest, Rk4ErrorFallsWithFourthPowerOfStep) {
  PlantInitialState initial;
  initial.eta << 1.0, -2.0, 3.0, 0.1, -0.2, 0.5;
  initial.nu << 0.5, 0.3, 0.2, 0.05, 0.04, 0.2;
  PlantInputs inputs = idle();
  inputs.external_wrench_body << 3000, 2000, 1500, 2500, 900, 600;
  inputs.thrust_command << 500, 800, 900, 400, 600, 300, 200, 700;
  inputs.current_ned << 0.1, -0.05, 0.02;
  constexpr double kTimeConstant = 0.3;  // [s] thruster lag, in the RK4 state
  constexpr double kDuration = 2.0;      // [s]
  constexpr double kCoarseDt = 0.08;     // [s]
  const VehicleParams params;

  // Smallest value each relative-velocity component reaches over the run.
  Vector6d min_nu_r = Vector6d::Constant(1e9);
  auto simulate = [&](double dt) {
    PlantSimulator plant = make_plant(params, kTimeConstant, initial);
    const int steps = static_cast<int>(std::lround(kDuration / dt));
    for (int k = 0; k < steps; ++k) {
      plant.step(inputs, dt);
      Vector6d nu_r = plant.nu();
      nu_r.head<3>() -= plant.attitude().toRotationMatrix().transpose() * inputs.current_ned;
      min_nu_r = min_nu_r.cwiseMin(nu_r);
    }
    return plant;
  };
  const PlantSimulator reference = simulate(kCoarseDt / 512.0);
  // The premise: no component of ν_r reaches the kink of |ν_r|ν_r at zero.
  EXPECT_GT(min_nu_r.minCoeff(), 0.0) << "min ν_r over the run: " << min_nu_r.transpose();
  const Eigen::Quaterniond q_ref = reference.attitude();
  const auto x_ref = state_vector(reference, q_ref);
  double errors[3];
  for (int level = 0; level < 3; ++level) {
    const PlantSimulator plant = simulate(kCoarseDt / (1 << level));
    errors[level] = (state_vector(plant, q_ref) - x_ref).norm();
  }
  // Round-off floor is ~1e-13 here; the finest error must sit well above it.
  constexpr double kAboveRoundOff = 1e-11;
  EXPECT_GT(errors[2], kAboveRoundOff);
  constexpr double kMinRatio = 12.0, kMaxRatio = 20.0;  // 16 for a fourth-order method
  const double ratio_1 = errors[0] / errors[1];
  const double ratio_2 = errors[1] / errors[2];
  EXPECT_GT(ratio_1, kMinRatio) << "errors " << errors[0] << " " << errors[1];
  EXPECT_LT(ratio_1, kMaxRatio) << "errors " << errors[0] << " " << errors[1];
  EXPECT_GT(ratio_2, kMinRatio) << "errors " << errors[1] << " " << errors[2];
  EXPECT_LT(ratio_2, kMaxRatio) << "errors " << errors[1] << " " << errors[2];
  std::printf("RK4 errors at dt = %g, %g, %g s: %.3e %.3e %.3e; ratios %.2f %.2f\n", kCoarseDt,
              kCoarseDt / 2, kCoarseDt / 4, errors[0], errors[1], errors[2], ratio_1, ratio_2);
}

// Proves the quaternion stays unit length over a long tumbling run (100 000 steps with a constant
// roll and yaw moment), and the published Euler angles stay consistent with it.
TEST(PlantSimulatorTest, QuaternionNormDoesNotDrift) {
  PlantInitialState initial;
  initial.nu << 0.2, 0.0, 0.0, 0.5, 0.3, 1.0;
  PlantSimulator plant = make_plant(neutral_params(), 0.0, initial);
  PlantInputs inputs = idle();
  inputs.external_wrench_body << 0, 0, 0, 3000, 0, 2000;
  constexpr double kNormTol = 1e-14;
  double max_norm_error = 0.0;
  for (int k = 0; k < 100000; ++k) {
    plant.step(inputs, 0.001);
    max_norm_error = std::max(max_norm_error, std::abs(plant.attitude().norm() - 1.0));
  }
  EXPECT_LT(max_norm_error, kNormTol);
  EXPECT_GT(std::abs(plant.nu()[5]), 0.1);  // it really is still turning
  EXPECT_TRUE(rotation_from_euler(plant.eta().tail<3>())
                  .isApprox(plant.attitude().toRotationMatrix(), kRoundOffTol));
}

// Proves the kinematics: with yaw +90° a surge moves the vehicle east (ẏ = u sψ cθ), and over a
// short interval the change of η is J(η) ν·dt to first order.
TEST(PlantSimulatorTest, PositionFollowsRotatedBodyVelocity) {
  PlantInitialState initial;
  initial.eta << 0.0, 0.0, 0.0, 0.0, 0.0, M_PI / 2;
  initial.nu << 0.2, 0.0, 0.0, 0.0, 0.0, 0.0;
  PlantSimulator plant = make_plant(neutral_params(), 0.0, initial);
  constexpr double kShortDt = 0.001;  // [s]
  plant.step(idle(), kShortDt);
  EXPECT_NEAR(plant.eta()[0], 0.0, kRoundOffTol);
  // y = u·dt + ½ u̇ dt², u̇ = −(3610 + 952·0.2)·0.2 / 4136 ≈ −0.184 m/s²; next term is O(dt³).
  const double u_dot = -(3610.0 + 952.0 * 0.2) * 0.2 / 4136.0;
  constexpr double kTaylorTol = 1e-10;  // [m]
  EXPECT_NEAR(plant.eta()[1], 0.2 * kShortDt + 0.5 * u_dot * kShortDt * kShortDt, kTaylorTol);

  initial.eta << 1.0, 2.0, 3.0, 0.3, -0.2, 1.0;
  initial.nu << 0.4, -0.3, 0.2, 0.1, -0.05, 0.15;
  PlantSimulator general = make_plant(neutral_params(), 0.0, initial);
  constexpr double kStep = 1e-5;  // [s]
  general.step(idle(), kStep);
  const Vector6d rate = (general.eta() - initial.eta) / kStep;
  const Vector6d expected = kinematic_jacobian(initial.eta) * initial.nu;
  constexpr double kFirstOrderTol = 1e-4;  // relative: the O(dt) term over dt = 1e-5 s
  EXPECT_TRUE(rate.isApprox(expected, kFirstOrderTol)) << rate.transpose() << "\n"
                                                       << expected.transpose();
}

// Proves the first-order lag: a step command f_c reaches f_c (1 − e^(−t/T)), so 63.2 % at t = T,
// and T = 0 delivers the command at once.
TEST(PlantSimulatorTest, ThrusterLagReaches63PercentAtTimeConstant) {
  constexpr double kTimeConstant = 0.5;  // [s]
  constexpr double kCommand = 1000.0;    // [N]
  PlantSimulator lagged = make_plant(neutral_params(), kTimeConstant);
  PlantInputs inputs = idle();
  inputs.thrust_command[0] = kCommand;
  inputs.thrust_command[5] = -kCommand;
  run(lagged, inputs, kTimeConstant, 0.001);
  const double expected = kCommand * (1.0 - std::exp(-1.0));  // 632.12 N
  constexpr double kThrustTol = 1e-6;  // [N] RK4 on an exponential at dt / T = 0.002
  EXPECT_NEAR(lagged.thrust()[0], expected, kThrustTol);
  EXPECT_NEAR(lagged.thrust()[5], -expected, kThrustTol);
  EXPECT_DOUBLE_EQ(lagged.thrust()[1], 0.0);
  EXPECT_TRUE(lagged.thrust_wrench().isApprox(
      ThrusterLayout::paper_default().configuration_matrix() * lagged.thrust(), kRoundOffTol));

  PlantSimulator ideal = make_plant(neutral_params(), 0.0);
  ideal.step(inputs, 0.001);
  EXPECT_DOUBLE_EQ(ideal.thrust()[0], kCommand);
  EXPECT_DOUBLE_EQ(ideal.thrust()[5], -kCommand);
}

// Proves per-thruster dynamics reach the physics and the reported thrust: thruster 1 lags with
// τ = 0.15 s, thruster 2 has a 100 N dead band, thruster 5 a reverse curve that halves the
// thrust, the others are ideal. After 0.15 s of a step, thruster 1 delivers 1000 (1 − e⁻¹) N,
// thruster 2 nothing for 80 N, thruster 5 −300 N for −600 N, and the wrench is B times that.
TEST(PlantSimulatorTest, PerThrusterDynamicsAreWhatIsDelivered) {
  std::vector<ThrusterDynamicsParams> dynamics(8);
  dynamics[0].time_constant_s = 0.15;
  dynamics[1].dead_band_n = 100.0;
  dynamics[4].reverse = ThrustCurve({{5000.0, 2500.0}}, 5000.0);
  PlantSimulator plant(VehicleModel(neutral_params()), ThrusterLayout::paper_default(), dynamics);
  PlantInputs inputs = idle();
  inputs.thrust_command << 1000.0, 80.0, 500.0, 0.0, -600.0, 0.0, 0.0, 0.0;
  run(plant, inputs, 0.15, 0.001);
  constexpr double kThrustTol = 1e-9;  // [N] the lag's exact solution after 150 steps
  EXPECT_NEAR(plant.thrust()[0], 1000.0 * (1.0 - std::exp(-1.0)), kThrustTol);
  EXPECT_EQ(plant.thrust()[1], 0.0);
  EXPECT_EQ(plant.thrust()[2], 500.0);
  EXPECT_EQ(plant.thrust()[4], -300.0);
  EXPECT_TRUE(plant.thrust_wrench().isApprox(
      ThrusterLayout::paper_default().configuration_matrix() * plant.thrust(), kRoundOffTol));
  // The snapshot carries each thruster's output: a restored plant continues the same lag.
  PlantSimulator resumed(VehicleModel(neutral_params()), ThrusterLayout::paper_default(), dynamics);
  resumed.restore(plant.snapshot());
  plant.step(inputs, 0.001);
  resumed.step(inputs, 0.001);
  EXPECT_EQ(resumed.thrust()[0], plant.thrust()[0]);
  EXPECT_EQ(resumed.nu(), plant.nu());
}

// Proves the constructor rejects a negative or NaN time constant and dynamics for another
// thruster count, and step() rejects dt ≤ 0. A step much longer than the lag is fine: the
// thrusters' ODE is solved exactly (ThrusterDynamics), not by RK4.
TEST(PlantSimulatorTest, RejectsInvalidArguments) {
  EXPECT_THROW(make_plant(VehicleParams{}, -0.1), std::invalid_argument);
  EXPECT_THROW(make_plant(VehicleParams{}, std::nan("")), std::invalid_argument);
  EXPECT_THROW(PlantSimulator(VehicleModel(VehicleParams{}), ThrusterLayout::paper_default(),
                              std::vector<ThrusterDynamicsParams>(7)),
               std::invalid_argument);
  PlantSimulator plant = make_plant(VehicleParams{}, 0.01);
  EXPECT_THROW(plant.step(idle(), 0.0), std::invalid_argument);
  EXPECT_THROW(plant.step(idle(), -0.001), std::invalid_argument);
  EXPECT_NO_THROW(plant.step(idle(), 0.03));
  EXPECT_DOUBLE_EQ(plant.time(), 0.03);
}

// Proves a command beyond a thruster's max_thrust_n delivers exactly max_thrust_n (with its
// sign), only on the thrusters that asked too much, and that every such step is counted: the
// 50 kN rogue command of issue 8 becomes 5000 N, a thruster at its limit exactly is not clamped.
TEST(PlantSimulatorTest, ThrustBeyondMaxIsClampedAndCounted) {
  PlantSimulator plant = make_plant(neutral_params());
  PlantInputs rogue = idle();
  rogue.thrust_command << 50000.0, -50000.0, 5000.0, -5000.0, 1000.0, 0.0, 5000.1, -1e300;
  for (int k = 0; k < 7; ++k) plant.step(rogue, 0.001);
  ThrustVector expected(8);
  expected << 5000.0, -5000.0, 5000.0, -5000.0, 1000.0, 0.0, 5000.0, -5000.0;
  for (int i = 0; i < 8; ++i) EXPECT_EQ(plant.thrust()[i], expected[i]) << i;
  EXPECT_EQ(plant.steps(), 7u);
  EXPECT_EQ(plant.clamped_steps(), 7u);
  EXPECT_EQ(plant.non_finite_steps(), 0u);

  PlantInputs at_limit = idle();
  at_limit.thrust_command.setConstant(5000.0);
  for (int k = 0; k < 3; ++k) plant.step(at_limit, 0.001);
  EXPECT_EQ(plant.steps(), 10u);
  EXPECT_EQ(plant.clamped_steps(), 7u) << "a command at the limit is not beyond it";
}

// Proves each thruster is clamped to its own limits, forwards and in reverse: thruster 3 with
// 1200 N reverse stops at −1200 N, thruster 4 with 700 N forward at +700 N, and a zero limit is
// refused.
TEST(PlantSimulatorTest, EachThrusterHasItsOwnLimits) {
  ThrusterLayout layout = ThrusterLayout::paper_default();
  layout.thrusters[2].max_reverse_n = 1200.0;
  layout.thrusters[3].max_forward_n = 700.0;
  PlantSimulator plant(VehicleModel(neutral_params()), layout, 0.0);
  PlantInputs inputs = idle();
  inputs.thrust_command.setConstant(-3000.0);
  inputs.thrust_command[3] = 3000.0;
  plant.step(inputs, 0.001);
  EXPECT_EQ(plant.thrust()[2], -1200.0);
  EXPECT_EQ(plant.thrust()[3], 700.0);
  EXPECT_EQ(plant.thrust()[4], -3000.0);
  EXPECT_EQ(plant.clamped_steps(), 1u);
  inputs.thrust_command[2] = 1500.0;  // forwards thruster 3 keeps its 5000 N
  inputs.thrust_command[3] = -3000.0;
  plant.step(inputs, 0.001);
  EXPECT_EQ(plant.thrust()[2], 1500.0);
  EXPECT_EQ(plant.thrust()[3], -3000.0);
  layout.thrusters[4].max_forward_n = 0.0;
  EXPECT_THROW(PlantSimulator(VehicleModel(neutral_params()), layout, 0.0), std::invalid_argument);
}

// Proves a command or efficiency vector that is not one per thruster is refused, not read past.
TEST(PlantSimulatorTest, RefusesInputsOfAnotherThrusterCount) {
  PlantSimulator plant = make_plant(neutral_params());
  EXPECT_THROW(plant.step(PlantInputs::idle(6), 0.001), std::invalid_argument);
  PlantInputs inputs = idle();
  inputs.thruster_efficiency = ThrustVector::Ones(9);
  EXPECT_THROW(plant.step(inputs, 0.001), std::invalid_argument);
  EXPECT_EQ(plant.steps(), 0u);
}

// Proves the clamp comes before the lag: with T = 0.05 s a 50 kN command approaches 5000 N,
// never beyond it, and reaches it to within 1 mN after 1 s (20 T: e^-20 · 5000 ≈ 1e-5 N).
TEST(PlantSimulatorTest, LaggedThrusterNeverExceedsItsLimit) {
  constexpr double kTimeConstant = 0.05;  // [s]
  PlantSimulator plant = make_plant(neutral_params(), kTimeConstant);
  PlantInputs rogue = idle();
  rogue.thrust_command.setConstant(50000.0);
  rogue.thrust_command[1] = -50000.0;
  double peak = 0.0;
  for (int k = 0; k < 1000; ++k) {
    plant.step(rogue, 0.001);
    peak = std::max(peak, plant.thrust().cwiseAbs().maxCoeff());
  }
  EXPECT_LE(peak, 5000.0);
  EXPECT_NEAR(plant.thrust()[0], 5000.0, 1e-3);
  EXPECT_NEAR(plant.thrust()[1], -5000.0, 1e-3);
  EXPECT_EQ(plant.clamped_steps(), 1000u);
  // Long steps (dt = 2.5 T, once RK4's limit on the lag): f moves towards the limit without
  // overshoot.
  PlantSimulator coarse = make_plant(neutral_params(), kTimeConstant);
  for (int k = 0; k < 40; ++k) {
    coarse.step(rogue, 2.5 * kTimeConstant);
    EXPECT_LE(coarse.thrust().cwiseAbs().maxCoeff(), 5000.0) << "step " << k;
  }
}

// Proves a NaN or an infinite command never reaches the physics: that thruster delivers 0, the
// others their command, the state stays finite, and the steps are counted. (rov_plant's reader
// already drops such samples, see tests/integration/bad_input_test.cpp; this is the last line.)
TEST(PlantSimulatorTest, NonFiniteThrustDeliversZero) {
  PlantSimulator plant = make_plant(neutral_params());
  PlantInputs corrupt = idle();
  corrupt.thrust_command << std::nan(""), 1000.0, std::numeric_limits<double>::infinity(), 0.0, 0.0,
      0.0, 0.0, -std::numeric_limits<double>::infinity();
  for (int k = 0; k < 4; ++k) plant.step(corrupt, 0.001);
  EXPECT_EQ(plant.thrust()[0], 0.0);
  EXPECT_EQ(plant.thrust()[1], 1000.0);
  EXPECT_EQ(plant.thrust()[2], 0.0);
  EXPECT_EQ(plant.thrust()[7], 0.0);
  EXPECT_TRUE(plant.nu().allFinite());
  EXPECT_TRUE(plant.eta().allFinite());
  EXPECT_EQ(plant.non_finite_steps(), 4u);
  EXPECT_EQ(plant.clamped_steps(), 0u);
  PlantSimulator lagged = make_plant(neutral_params(), 0.05);
  lagged.step(corrupt, 0.001);
  EXPECT_TRUE(lagged.thrust().allFinite());
  EXPECT_TRUE(lagged.nu().allFinite());
}

// Proves a current drags an unpowered, neutral vehicle along until it moves with the water:
// the hydrodynamic forces see ν_r = ν − [Rᵀ v_c; 0], which decays to zero, so R ν₁ → v_c in NED.
// The vehicle starts yawed (ψ = 0.7 rad) so the body and NED frames differ.
TEST(PlantSimulatorTest, CurrentDragsVehicleToCurrentVelocity) {
  PlantInitialState initial;
  initial.eta << 0.0, 0.0, 0.0, 0.0, 0.0, 0.7;
  PlantSimulator plant = make_plant(neutral_params(), 0.0, initial);
  PlantInputs inputs = idle();
  inputs.current_ned << 0.3, -0.2, 0.0;  // [m/s] horizontal, as DESIGN.md §3
  run(plant, inputs, 60.0);
  const Vector3d velocity_ned = plant.attitude().toRotationMatrix() * plant.nu().head<3>();
  constexpr double kVelocityTol = 1e-6;  // [m/s] after ~60 surge/sway time constants
  EXPECT_TRUE((velocity_ned - inputs.current_ned).norm() < kVelocityTol)
      << velocity_ned.transpose();
  EXPECT_LT(plant.nu().tail<3>().norm(), kVelocityTol);
  // It drifted with the water, roughly v_c t less the start-up lag.
  EXPECT_GT(plant.eta()[0], 0.3 * 55.0);
  EXPECT_LT(plant.eta()[1], -0.2 * 55.0);
}

// Proves a failed thruster (efficiency 0) turns its command into no wrench and no motion, while a
// half-efficient one delivers half: thruster 1's column of B times 0.5 · 1000 N.
TEST(PlantSimulatorTest, FailedThrusterProducesNoWrench) {
  PlantInputs inputs = idle();
  inputs.thrust_command[0] = 1000.0;
  inputs.thruster_efficiency[0] = 0.0;
  PlantSimulator failed = make_plant(neutral_params());
  run(failed, inputs, 1.0);
  EXPECT_TRUE(failed.thrust_wrench().isZero(0.0)) << failed.thrust_wrench().transpose();
  EXPECT_DOUBLE_EQ(failed.thrust()[0], 0.0);
  EXPECT_TRUE(failed.nu().isZero(0.0)) << failed.nu().transpose();
  EXPECT_TRUE(failed.eta().isZero(0.0)) << failed.eta().transpose();

  inputs.thruster_efficiency[0] = 0.5;
  PlantSimulator weak = make_plant(neutral_params());
  weak.step(inputs, kDt);
  const Vector6d expected = ThrusterLayout::paper_default().configuration_matrix().col(0) * 500.0;
  EXPECT_TRUE(weak.thrust_wrench().isApprox(expected, kRoundOffTol))
      << weak.thrust_wrench().transpose();
  EXPECT_GT(weak.nu()[0], 0.0);  // thruster 1 pushes (c, −c, 0): forward …
  EXPECT_LT(weak.nu()[1], 0.0);  // … and to port

  // The same failure with a lag: the motor spins up but delivers nothing.
  inputs.thruster_efficiency[0] = 0.0;
  PlantSimulator lagged = make_plant(neutral_params(), 0.2);
  run(lagged, inputs, 1.0);
  EXPECT_TRUE(lagged.thrust_wrench().isZero(0.0));
  EXPECT_TRUE(lagged.nu().isZero(0.0));
}

// Proves step() allocates nothing on the heap (fixed-size Eigen only), with the lag, a current,
// thrust and an external wrench all active: the allocation counter (every malloc-family call) does
// not move over 1000 steps, and it does move for a new, a std::vector and a VectorXd.
TEST(PlantSimulatorTest, StepDoesNotAllocate) {
  if (!test_support::counts_allocations()) GTEST_SKIP() << "allocation counting needs glibc";
  PlantSimulator plant = make_plant(VehicleParams{}, 0.1);
  PlantInputs inputs = idle();
  inputs.thrust_command.setConstant(300.0);
  inputs.thruster_efficiency[3] = 0.0;
  inputs.current_ned << 0.2, 0.1, 0.0;
  inputs.external_wrench_body << 100, -50, 20, 10, -5, 30;
  plant.step(inputs, 0.001);
  const long before = test_support::allocation_count();
  for (int k = 0; k < 1000; ++k) plant.step(inputs, 0.001);
  const long after = test_support::allocation_count();
  EXPECT_EQ(after - before, 0);
  test_support::expect_counter_sees_new_vector_and_eigen();
}

// Proves nu_dot() is eq. 2's acceleration at the end-of-step state and inputs, and time() adds dt.
TEST(PlantSimulatorTest, NuDotIsAccelerationAtEndOfStep) {
  PlantInitialState initial;
  initial.eta << 0.0, 0.0, 0.0, 0.2, -0.1, 0.4;
  initial.nu << 0.3, -0.1, 0.05, 0.02, -0.03, 0.1;
  const VehicleModel model{VehicleParams{}};
  PlantSimulator plant(model, ThrusterLayout::paper_default(), 0.0, initial);
  PlantInputs inputs = idle();
  inputs.thrust_command << 100, 200, -150, 50, 300, -100, 0, 80;
  inputs.external_wrench_body << 20, -30, 10, 5, -4, 3;
  inputs.current_ned << 0.1, 0.2, 0.0;
  plant.step(inputs, kDt);
  plant.step(inputs, kDt);
  EXPECT_DOUBLE_EQ(plant.time(), 2 * kDt);
  const Matrix3d r = plant.attitude().toRotationMatrix();
  Vector6d nu_r = plant.nu();
  nu_r.head<3>() -= r.transpose() * inputs.current_ned;
  const Vector6d tau =
      ThrusterLayout::paper_default().configuration_matrix() * inputs.thrust_command +
      inputs.external_wrench_body;
  const Vector6d expected = model.acceleration(plant.nu(), nu_r, r, tau);
  EXPECT_TRUE(plant.nu_dot().isApprox(expected, kRoundOffTol)) << plant.nu_dot().transpose() << "\n"
                                                               << expected.transpose();
}

}  // namespace
}  // namespace rovsim
