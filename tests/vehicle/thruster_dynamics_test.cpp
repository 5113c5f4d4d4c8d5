// Tests of vehicle/thruster_dynamics.h: the step response's time constant, the slew limit, the
// dead band, the curves and their asymmetry, and the vehicle file's dynamics keys.
#include "vehicle/thruster_dynamics.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "vehicle/vehicle_file.h"

namespace rovsim {
namespace {

constexpr double kRoundOffTol = 1e-9;      // [N] closed-form solutions on thrusts of tens of N
constexpr double kTimeConstantTol = 0.05;  // relative: issue 21's bar for the fitted τ
constexpr double kDt = 0.001;              // [s] the plant's physics step at 1 kHz

// The response to a step of `command` from rest, sampled every kDt for `duration` [s].
std::vector<double> step_response(ThrusterDynamics& thruster, double command, double duration) {
  std::vector<double> out;
  for (int k = 0; k < static_cast<int>(std::lround(duration / kDt)); ++k) {
    thruster.advance(command, kDt);
    out.push_back(thruster.output());
  }
  return out;
}

// τ fitted to a step response towards `final_value` by least squares on ln(1 − f/f_final) = −t/τ,
// over the samples between 5 % and 95 % of the way (away from the slew ramp and the noise floor).
double fitted_time_constant(const std::vector<double>& response, double final_value) {
  double sum_tt = 0.0;
  double sum_ty = 0.0;
  for (std::size_t k = 0; k < response.size(); ++k) {
    const double fraction = response[k] / final_value;
    if (fraction < 0.05 || fraction > 0.95) continue;
    const double t = (k + 1) * kDt;
    const double y = std::log(1.0 - fraction);
    sum_tt += t * t;
    sum_ty += t * y;
  }
  return -sum_tt / sum_ty;  // slope of y = −t/τ through the origin
}

// T200-like dynamics as config/bluerov2*/vehicle.yaml ship them.
ThrusterDynamicsParams t200() {
  ThrusterDynamicsParams p;
  p.time_constant_s = 0.15;
  p.dead_band_n = 0.4;
  return p;
}

// Proves issue 21's test: the step response of a lagged thruster has a fitted time constant
// within 5 % of the one given (0.15 s, T200-like), and 63.2 % = 1 − e⁻¹ of the step at t = τ.
TEST(ThrusterDynamicsTest, StepResponseTimeConstantMatchesParameter) {
  ThrusterDynamics thruster(t200());
  const double command = 30.0;  // [N]
  const std::vector<double> response = step_response(thruster, command, 1.5);
  const double tau = fitted_time_constant(response, command);
  std::printf("fitted time constant %.6f s (given 0.15 s)\n", tau);
  EXPECT_NEAR(tau, 0.15, kTimeConstantTol * 0.15);
  // At t = τ = 0.15 s (sample 150): 30 (1 − e⁻¹) = 18.964 N.
  EXPECT_NEAR(response[149], command * (1.0 - std::exp(-1.0)), kRoundOffTol);
  EXPECT_NEAR(response.back(), command, 2e-3);  // 10 τ: e⁻¹⁰ · 30 N = 1.4 mN
}

// Proves the same fit with the slew limit on: τ is still found within 5 % once the ramp is over,
// and the output's rate never exceeds the limit.
TEST(ThrusterDynamicsTest, SlewLimitBoundsTheRate) {
  ThrusterDynamicsParams p = t200();
  p.slew_rate_n_s = 100.0;  // [N/s]: a 50 N step would start at 50 / 0.15 = 333 N/s unlimited
  ThrusterDynamics thruster(p);
  const double command = 50.0;
  const std::vector<double> response = step_response(thruster, command, 2.0);
  double previous = 0.0;
  for (const double f : response) {
    EXPECT_LE(f - previous, 100.0 * kDt + kRoundOffTol);
    previous = f;
  }
  // Ramp at 100 N/s until the error is s τ = 15 N, i.e. for (50 − 15) / 100 = 0.35 s: at 0.2 s
  // the output is 20 N, at 0.35 s it is 35 N; after that e^(−(t − 0.35)/τ) closes the last 15 N.
  EXPECT_NEAR(response[199], 20.0, kRoundOffTol);
  EXPECT_NEAR(response[349], 35.0, kRoundOffTol);
  EXPECT_NEAR(response[499], 50.0 - 15.0 * std::exp(-1.0), kRoundOffTol);
  // Without the lag, the slew limit alone ramps and stops exactly on the target.
  ThrusterDynamicsParams ramp;
  ramp.slew_rate_n_s = 100.0;
  ThrusterDynamics ramped(ramp);
  const std::vector<double> r = step_response(ramped, -30.0, 0.5);
  EXPECT_NEAR(r[99], -10.0, kRoundOffTol);  // 0.1 s at 100 N/s
  EXPECT_EQ(r[299], -30.0);                 // reached at 0.3 s, and held
  EXPECT_EQ(r.back(), -30.0);
}

// Proves a command within ±d gives zero thrust, just beyond it the curve's value, in both
// directions.
TEST(ThrusterDynamicsTest, DeadBandGivesZero) {
  const ThrusterDynamics thruster(t200());
  EXPECT_EQ(thruster.target(0.0), 0.0);
  EXPECT_EQ(thruster.target(0.4), 0.0);
  EXPECT_EQ(thruster.target(-0.4), 0.0);
  EXPECT_EQ(thruster.target(0.25), 0.0);
  EXPECT_EQ(thruster.target(0.41), 0.41);  // identity curves beyond the band
  EXPECT_EQ(thruster.target(-0.41), -0.41);
  ThrusterDynamics lagged(t200());
  const std::vector<double> response = step_response(lagged, 0.3, 1.0);
  EXPECT_EQ(response.back(), 0.0);
}

// Proves the forward and reverse curves act on their own direction: the T200's datasheet under
// a linear driver (docs/thruster-dynamics.md) gives 17.882 N for 25.7 N forward but 14.101 N for
// 19.95 N in reverse, and a reverse command never reads the forward table.
TEST(ThrusterDynamicsTest, ForwardAndReverseCurvesAreAsymmetric) {
  ThrusterDynamicsParams p;
  p.forward = ThrustCurve({{25.7, 17.882}, {51.4, 51.4}}, 51.4);
  p.reverse = ThrustCurve({{19.95, 14.101}, {39.9, 39.9}}, 39.9);
  const ThrusterDynamics thruster(p);
  EXPECT_NEAR(thruster.target(25.7), 17.882, kRoundOffTol);
  EXPECT_NEAR(thruster.target(-19.95), -14.101, kRoundOffTol);
  EXPECT_NEAR(thruster.target(51.4), 51.4, kRoundOffTol);
  EXPECT_NEAR(thruster.target(-39.9), -39.9, kRoundOffTol);
  // The same magnitude, 20 N, each way: 20 · 17.882 / 25.7 = 13.916 N forward; reverse
  // 14.101 + (20 − 19.95) (39.9 − 14.101) / 19.95 = 14.166 N.
  EXPECT_NEAR(thruster.target(20.0), 20.0 * 17.882 / 25.7, kRoundOffTol);
  EXPECT_NEAR(thruster.target(-20.0), -(14.101 + 0.05 * (39.9 - 14.101) / 19.95), kRoundOffTol);
}

// Proves command_for() is target()'s inverse (allocator.yaml invert_thruster_curves): the
// command for a thrust gives that thrust, each direction through its own curve, past the dead
// band; 0 for 0; a thrust below what the dead band's edge gives gets that edge (the nearest).
TEST(ThrusterDynamicsTest, CommandForInvertsTheTarget) {
  ThrusterDynamicsParams p;
  p.dead_band_n = 2.793;  // config/bluerov2-heavy's T200 forward and reverse curves' first rows
  p.forward = ThrustCurve({{3.598, 0.0}, {4.112, 0.4}, {25.7, 17.882}, {51.4, 51.4}}, 51.4);
  p.reverse = ThrustCurve({{2.793, 0.0}, {3.192, 0.356}, {19.95, 14.101}, {39.9, 39.9}}, 39.9);
  const ThrusterDynamics thruster(p);
  EXPECT_EQ(thruster.command_for(0.0), 0.0);
  for (const double f : {0.05, 0.4, 1.0, 13.916, 40.0, 51.4, -0.05, -0.356, -1.0, -14.166, -39.9}) {
    const double c = thruster.command_for(f);
    EXPECT_GT(std::abs(c), p.dead_band_n) << f;
    EXPECT_EQ(c > 0.0, f > 0.0) << f;
    EXPECT_NEAR(thruster.target(c), f, 1e-12) << f;
  }
  // A dead band with identity curves: target() jumps from 0 to just past 2 N at the band's edge.
  ThrusterDynamicsParams band;
  band.dead_band_n = 2.0;
  const ThrusterDynamics banded(band);
  EXPECT_GT(banded.command_for(0.5), 2.0);
  EXPECT_NEAR(banded.target(banded.command_for(0.5)), 2.0, 1e-12);
  EXPECT_EQ(banded.command_for(3.0), 3.0);
  EXPECT_EQ(banded.command_for(-3.0), -3.0);
  // Ideal: the thrust is the command, bit for bit.
  const ThrusterDynamics ideal;
  for (const double f : {0.0, 1e-9, -3.3, 5000.0}) EXPECT_EQ(ideal.command_for(f), f);
}

// Proves ideal dynamics deliver the command at once and exactly (the paper's thrusters), at any
// time into the step, and that a lag's output is exact for any step length (no RK4 limit).
TEST(ThrusterDynamicsTest, IdealIsTheCommandAndLagIsExactForLongSteps) {
  const ThrusterDynamics ideal;
  EXPECT_TRUE(ideal.params().ideal());
  for (const double c : {0.0, -0.0, 1e-300, -3.7, 4999.5}) {
    EXPECT_EQ(ideal.output_at(c, 0.0), c);
    EXPECT_EQ(ideal.output_at(c, 0.5), c);
  }
  ThrusterDynamicsParams p;
  p.time_constant_s = 0.1;
  ThrusterDynamics lagged(p);
  lagged.advance(10.0, 1.0);  // 10 τ in one step: 10 (1 − e⁻¹⁰)
  EXPECT_NEAR(lagged.output(), 10.0 * (1.0 - std::exp(-10.0)), kRoundOffTol);
  EXPECT_EQ(lagged.output_at(10.0, 0.0), lagged.output());  // a lag starts where it was
}

// Proves out-of-range parameters are refused by the class itself.
TEST(ThrusterDynamicsTest, RefusesOutOfRangeParameters) {
  ThrusterDynamicsParams p;
  p.time_constant_s = -0.1;
  EXPECT_THROW(ThrusterDynamics{p}, std::invalid_argument);
  p = {};
  p.slew_rate_n_s = std::nan("");
  EXPECT_THROW(ThrusterDynamics{p}, std::invalid_argument);
  p = {};
  p.dead_band_n = -1.0;
  EXPECT_THROW(ThrusterDynamics{p}, std::invalid_argument);
}

// A four-thruster vehicle file with `extra` appended and `thruster_extra` inside thruster 2's
// entry (limits 50 N forward, 40 N reverse).
std::string vehicle_yaml(const std::string& extra, const std::string& thruster_extra = "") {
  return "thrusters:\n"
         "  - {position: [1, 0, 0], direction: [1, 0, 0], max_forward_n: 50, max_reverse_n: 40}\n"
         "  - {position: [0, 1, 0], direction: [0, 1, 0], max_forward_n: 50, max_reverse_n: 40" +
         thruster_extra +
         "}\n"
         "  - {position: [0, 0, 1], direction: [0, 0, 1], max_forward_n: 50, max_reverse_n: 40}\n"
         "  - {position: [1, 1, 0], direction: [0, 0, 1], max_forward_n: 50, max_reverse_n: 40}\n"
         "uncontrolled_dof: [pitch, yaw]\n" +
         extra;
}

VehicleDescription load_yaml(const std::string& yaml) {
  const ConfigNode config = ConfigNode::from_string(yaml, "vehicle.yaml");
  VehicleDescription v = VehicleDescription::from_config(config);
  config.reject_unknown_keys();
  return v;
}

// Proves the vehicle file's default block applies to every thruster and a thruster's own
// `dynamics:` overrides it key by key; no block at all is ideal.
TEST(ThrusterDynamicsTest, VehicleFileDefaultsAndOverrides) {
  const VehicleDescription plain = load_yaml(vehicle_yaml(""));
  ASSERT_EQ(plain.thruster_dynamics.size(), 4u);
  for (const ThrusterDynamicsParams& p : plain.thruster_dynamics) EXPECT_TRUE(p.ideal());

  const VehicleDescription v = load_yaml(
      vehicle_yaml("thruster_dynamics:\n"
                   "  time_constant_s: 0.15\n"
                   "  slew_rate_n_s: 200\n"
                   "  dead_band_n: 0.4\n"
                   "  forward: [{command_n: 25, thrust_n: 18}, {command_n: 50, thrust_n: 50}]\n",
                   ", dynamics: {time_constant_s: 0.3, reverse: [{command_n: 40, thrust_n: 30}]}"));
  ASSERT_EQ(v.thruster_dynamics.size(), 4u);
  const ThrusterDynamicsParams& first = v.thruster_dynamics[0];
  EXPECT_EQ(first.time_constant_s, 0.15);
  EXPECT_EQ(first.slew_rate_n_s, 200.0);
  EXPECT_EQ(first.dead_band_n, 0.4);
  EXPECT_EQ(first.forward.points().size(), 2u);
  EXPECT_TRUE(first.reverse.identity());
  const ThrusterDynamicsParams& second = v.thruster_dynamics[1];
  EXPECT_EQ(second.time_constant_s, 0.3);
  EXPECT_EQ(second.slew_rate_n_s, 200.0);
  EXPECT_EQ(second.forward.points().size(), 2u);
  ASSERT_EQ(second.reverse.points().size(), 1u);
  EXPECT_EQ(second.reverse.points()[0].thrust_n, 30.0);
}

// Proves a bad dynamics key is refused with the file, the key's full path and what is wrong.
TEST(ThrusterDynamicsTest, VehicleFileRefusesBadDynamicsNamingTheKey) {
  const auto refused = [](const std::string& yaml, const std::string& what) {
    try {
      load_yaml(yaml);
      ADD_FAILURE() << "accepted, expected: " << what;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("vehicle.yaml"), std::string::npos) << e.what();
    }
  };
  refused(vehicle_yaml("thruster_dynamics: {time_constant_s: 11}\n"),
          "key 'thruster_dynamics.time_constant_s': must be in [0, 10], got 11");
  refused(vehicle_yaml("thruster_dynamics: {slew_rate_n_s: -5}\n"),
          "key 'thruster_dynamics.slew_rate_n_s'");
  refused(vehicle_yaml("thruster_dynamics: {dead_band_n: 40}\n"),
          "key 'thruster_dynamics.dead_band_n': must be below the thruster's smaller limit 40 N");
  refused(vehicle_yaml("", ", dynamics: {time_constant_s: -1}"),
          "key 'thrusters[1].dynamics.time_constant_s'");
  refused(vehicle_yaml("", ", dynamics: {forward: [{command_n: 10, thrust_n: 60}]}"),
          "key 'thrusters[1].dynamics.forward[0].thrust_n': thrust_n must be at least");
  refused(vehicle_yaml("thruster_dynamics: {reverse: [{command_n: 10, thrust_n: 5}, "
                       "{command_n: 8, thrust_n: 6}]}\n"),
          "key 'thruster_dynamics.reverse[1].command_n'");
  refused(vehicle_yaml("thruster_dynamics: {forward: [{command_n: 2e6, thrust_n: 1}]}\n"),
          "key 'thruster_dynamics.forward[0].command_n': command_n must be larger than the point "
          "before's (0 N) and at most 1000000 N, got 2000000");
  refused(vehicle_yaml("thruster_dynamics: {forward: [{command_n: 10}]}\n"),
          "key 'thruster_dynamics.forward[0].thrust_n': missing");
  refused(vehicle_yaml("thruster_dynamics: {time_constant: 0.1}\n"),
          "unknown key 'thruster_dynamics.time_constant'");
  refused(vehicle_yaml("", ", dynamics: {forward: [{command_n: 10, thrust_n: 5, pwm: 1}]}"),
          "unknown key 'thrusters[1].dynamics.forward[0].pwm'");
}

}  // namespace
}  // namespace rovsim
