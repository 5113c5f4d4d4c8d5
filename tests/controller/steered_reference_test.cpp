#include "controller/steered_reference.h"

#include <cmath>

#include <gtest/gtest.h>

namespace rovsim {
namespace {

constexpr double kTol = 1e-9;
// One-sided difference over kStep of a quintic: error ~ kStep · |third derivative| (small).
constexpr double kStep = 1e-6;
constexpr double kContinuityTol = 1e-5;
constexpr double kDt = 0.005;  // [s] the controller's step

SteeringLimits limits() {
  return SteeringLimits{};
}

SteeredReference spiral_reference() {
  return SteeredReference(SpiralParams{}, ReferenceKind::kSpiral, Vector6d::Zero(), limits());
}

// η_d, η̇_d, η̈_d just before and at the switch agree: the reference does not jump.
void expect_continuous(const ReferencePoint& before, const ReferencePoint& after) {
  for (int i = 0; i < kDof; ++i) {
    EXPECT_NEAR(before.eta[i], after.eta[i], kContinuityTol) << "eta " << i;
    EXPECT_NEAR(before.eta_dot[i], after.eta_dot[i], kContinuityTol) << "eta_dot " << i;
    EXPECT_NEAR(before.eta_ddot[i], after.eta_ddot[i], kContinuityTol) << "eta_ddot " << i;
  }
}

// Without steering the reference is the paper's spiral, bit for bit.
TEST(SteeredReferenceTest, UnsteeredIsTheSpiral) {
  const SteeredReference steered = spiral_reference();
  const SpiralReference spiral{SpiralParams{}};
  for (double t = 0.0; t < 30.0; t += 0.37) {
    const ReferencePoint a = steered.at(t), b = spiral.at(t);
    EXPECT_EQ(a.eta, b.eta);
    EXPECT_EQ(a.eta_dot, b.eta_dot);
    EXPECT_EQ(a.eta_ddot, b.eta_ddot);
  }
  EXPECT_EQ(steered.transfer(5.0), 1.0);
}

// Hold from the moving spiral: continuous at the switch, then at rest at the captured pose
// (levelled) once the transition is over.
TEST(SteeredReferenceTest, HoldIsContinuousAndEndsAtRest) {
  SteeredReference r = spiral_reference();
  const double t0 = 10.0;
  const ReferencePoint before = r.at(t0);
  Vector6d vehicle = before.eta;
  vehicle[3] = 0.02;  // a little roll, levelled by hold
  r.hold(vehicle, t0);
  EXPECT_EQ(r.kind(), ReferenceKind::kHold);
  expect_continuous(before, r.at(t0));
  const double end = t0 + r.transition_s();
  EXPECT_GE(r.transition_s(), limits().min_transition_s);
  const ReferencePoint rest = r.at(end + 1.0);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(rest.eta[i], vehicle[i], kTol);
  EXPECT_NEAR(rest.eta[3], 0.0, kTol);
  EXPECT_NEAR(std::remainder(rest.eta[5] - vehicle[5], 2 * M_PI), 0.0, kTol);
  EXPECT_NEAR(rest.eta_dot.norm(), 0.0, kTol);
  EXPECT_NEAR(rest.eta_ddot.norm(), 0.0, kTol);
  // Also smooth at the end of the transition.
  expect_continuous(r.at(end - kStep), r.at(end));
  EXPECT_NEAR(r.transfer(t0 + 0.5 * r.transition_s()), 0.5, kTol);
}

// The rate and acceleration that η̇_d and η̈_d carry are consistent: numeric derivatives of
// η_d match them during a transition (the quintic's formulas are right).
TEST(SteeredReferenceTest, DerivativesAreConsistent) {
  SteeredReference r = spiral_reference();
  r.go_to(2.0, -3.0, 4.0, 1.0, 6.0);
  for (double t = 6.1; t < 6.0 + r.transition_s(); t += 1.3) {
    const ReferencePoint a = r.at(t), b = r.at(t + kStep);
    for (int i = 0; i < kDof; ++i) {
      EXPECT_NEAR((b.eta[i] - a.eta[i]) / kStep, a.eta_dot[i], 1e-4) << t << " axis " << i;
      EXPECT_NEAR((b.eta_dot[i] - a.eta_dot[i]) / kStep, a.eta_ddot[i], 1e-4) << t << " " << i;
    }
  }
}

// A far waypoint takes long enough that the move's own speed stays within max_speed_m_s
// (a hold start: the old reference is at rest, so all the motion is the move's).
TEST(SteeredReferenceTest, WaypointRespectsTheLimits) {
  SteeredReference r(SpiralParams{}, ReferenceKind::kHold, Vector6d::Zero(), limits());
  r.go_to(20.0, 0.0, 0.0, 0.0, 0.0);
  // 1.875 · 20 m / 0.5 m/s = 75 s
  EXPECT_NEAR(r.transition_s(), 75.0, 1e-9);
  double peak_speed = 0.0, peak_accel = 0.0;
  for (double t = 0.0; t <= r.transition_s(); t += kDt) {
    const ReferencePoint p = r.at(t);
    peak_speed = std::max(peak_speed, std::abs(p.eta_dot[0]));
    peak_accel = std::max(peak_accel, std::abs(p.eta_ddot[0]));
  }
  EXPECT_LE(peak_speed, limits().max_speed_m_s + kTol);
  EXPECT_NEAR(peak_speed, limits().max_speed_m_s, 1e-3);  // T is the least that meets it
  EXPECT_LE(peak_accel, limits().max_accel_m_s2);
  EXPECT_NEAR(r.at(r.transition_s()).eta[0], 20.0, kTol);
  EXPECT_EQ(r.kind(), ReferenceKind::kWaypoint);
}

// Stopping from the spiral's speed: the move's acceleration respects max_accel_m_s2.
TEST(SteeredReferenceTest, HoldFromSpeedRespectsTheAcceleration) {
  SteeredReference r = spiral_reference();
  const double t0 = 7.0;
  const ReferencePoint start = r.at(t0);
  r.hold(start.eta, t0);
  // η̈_d = δ̈ (the hold itself is at rest): the move's own part is at most max_accel, and the
  // part carried over from the start, δ̈0 h2(τ)'', at most |δ̈0| (max |h2''| = 1, at τ = 0).
  for (double t = t0; t <= t0 + r.transition_s(); t += kDt) {
    const ReferencePoint p = r.at(t);
    for (int i = 0; i < 3; ++i) {
      EXPECT_LE(std::abs(p.eta_ddot[i]),
                limits().max_accel_m_s2 + std::abs(start.eta_ddot[i]) + kTol)
          << "t " << t << " axis " << i;
    }
  }
}

// Yaw takes the short way round: from ψ_d = 3 rad to a waypoint at −3 rad turns by 0.28 rad,
// not by 6 rad; ψ_d stays continuous.
TEST(SteeredReferenceTest, YawTakesTheShortWay) {
  Vector6d pose = Vector6d::Zero();
  pose[5] = 3.0;
  SteeredReference r(SpiralParams{}, ReferenceKind::kHold, pose, limits());
  r.go_to(0.0, 0.0, 0.0, -3.0, 1.0);
  EXPECT_NEAR(r.at(1.0).eta[5], 3.0, kTol);
  const double end = r.at(1.0 + r.transition_s()).eta[5];
  EXPECT_NEAR(end, 2.0 * M_PI - 3.0, kTol);  // ≡ −3 rad, reached by turning +0.283 rad
}

// Resume: the spiral continues from where it was left (its own clock stopped during the
// hold), reached without a jump; the spiral clock then runs again.
TEST(SteeredReferenceTest, ResumeContinuesWhereTheSpiralWasLeft) {
  SteeredReference r = spiral_reference();
  const SpiralReference spiral{SpiralParams{}};
  const double left = 12.0;
  r.hold(r.at(left).eta, left);
  const double resume = 60.0;  // 48 s of hold: "now" on the spiral would be 12 m deeper
  const ReferencePoint before = r.at(resume);
  r.resume_spiral(resume);
  EXPECT_EQ(r.kind(), ReferenceKind::kSpiral);
  expect_continuous(before, r.at(resume));
  EXPECT_NEAR(r.spiral_clock(resume), left, kTol);
  const double after = resume + r.transition_s() + 1.0;
  const ReferencePoint on = r.at(after), expected = spiral.at(left + (after - resume));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(on.eta[i], expected.eta[i], kTol) << i;
  EXPECT_NEAR(std::remainder(on.eta[5] - expected.eta[5], 2 * M_PI), 0.0, kTol);
  EXPECT_NEAR((on.eta_dot - expected.eta_dot).norm(), 0.0, kTol);
  // `spiral` while on the spiral changes nothing.
  const double clock = r.spiral_clock(after);
  r.resume_spiral(after);
  EXPECT_EQ(r.spiral_clock(after), clock);
}

// A command in the middle of a transition starts from where that one had got to.
TEST(SteeredReferenceTest, SwitchDuringATransitionIsContinuous) {
  SteeredReference r = spiral_reference();
  r.go_to(5.0, 5.0, 2.0, 0.5, 3.0);
  const double t1 = 3.0 + 0.4 * r.transition_s();
  const ReferencePoint before = r.at(t1);
  r.hold(before.eta, t1);
  expect_continuous(before, r.at(t1));
  const double t2 = t1 + 0.3 * r.transition_s();
  const ReferencePoint before2 = r.at(t2);
  r.resume_spiral(t2);
  expect_continuous(before2, r.at(t2));
}

// Limits come from the steering: section and must be positive.
// Proves the altitude hold follows the seabed: fed the seabed's depth under a vehicle flying
// over a 10 % slope, z_d settles at depth − H with the first-order filter's lag (τ × the rate
// the seabed moves), keeps x y ψ, starts continuously, and holds the depth when not fed.
TEST(SteeredReferenceTest, AltitudeFollowsTheSeabedThroughItsFilter) {
  SteeredReference r = spiral_reference();
  r.set_altitude_filter_s(1.0);
  const double t0 = 3.0;
  const ReferencePoint before = r.at(t0 - kStep);
  const double seabed0 = 20.0;
  r.hold_altitude(2.0, 1.0, 2.0, 0.5, seabed0, t0);
  expect_continuous(before, r.at(t0));
  EXPECT_EQ(r.kind(), ReferenceKind::kAltitude);
  ASSERT_LT(r.transition_s(), 150.0);  // from the spiral's pose at 3 s: over well before 200 s
  // The seabed deepens at 0.05 m/s under the vehicle (0.5 m/s over a 10 % slope).
  double t = t0;
  for (; t < t0 + 200.0; t += kDt) r.track_seabed(seabed0 + 0.05 * (t - t0), t);  // past the move
  t -= kDt;
  const ReferencePoint p = r.at(t);
  const double seabed = seabed0 + 0.05 * (t - t0);
  EXPECT_NEAR(p.eta[2], seabed - 2.0 - 0.05 * 1.0, 1e-3);  // lag: rate × τ
  EXPECT_NEAR(p.eta_dot[2], 0.05, 1e-3);
  EXPECT_NEAR(p.eta[0], 1.0, kTol);
  EXPECT_NEAR(p.eta[1], 2.0, kTol);
  EXPECT_NEAR(p.eta[5], 0.5, kTol);
  EXPECT_NEAR(r.target(t)[2], p.eta[2], kTol);
  // The altitude lost: the depth is held, at rest.
  r.track_seabed(std::nullopt, t + kDt);
  EXPECT_EQ(r.at(t + 10.0).eta[2], p.eta[2]);
  EXPECT_EQ(r.at(t + 10.0).eta_dot[2], 0.0);
  // Other references ignore the seabed.
  r.hold(p.eta, t);
  r.track_seabed(100.0, t + 1.0);
  EXPECT_NEAR(r.target(t + 1.0)[2], p.eta[2], kTol);
}

// From one altitude hold to the next (a survey's lanes), the seabed's filter carries on: with
// the seabed rising under the vehicle at 0.05 m/s when the next lane starts, z_d keeps following
// it through the lane's long move (not the old ĥ's rate, integrated over the move), and the
// move is continuous.
TEST(SteeredReferenceTest, NextAltitudeLaneKeepsFollowingTheSeabed) {
  SteeredReference r = spiral_reference();
  r.set_altitude_filter_s(0.3);
  constexpr double kRate = 0.05;  // [m/s] the seabed rising under the vehicle
  const auto seabed = [](double time) { return 20.0 - kRate * (time - 3.0); };
  const double lag = kRate * 0.3;  // rate × τ
  double t = 3.0;
  r.hold_altitude(2.0, 0.0, 0.0, 0.0, seabed(t), t);
  for (; t < 160.0; t += kDt) r.track_seabed(seabed(t), t);  // past the move from the spiral
  r.track_seabed(seabed(t), t);
  const ReferencePoint before = r.at(t);
  ASSERT_NEAR(before.eta[2], seabed(t) - 2.0 + lag, 1e-3);
  r.hold_altitude(2.0, 0.0, 18.0, 0.0, seabed(t), t);  // an 18 m lane: a 40 s move here
  expect_continuous(before, r.at(t));
  ASSERT_GT(r.transition_s(), 30.0);
  const double start = t;
  double worst = 0.0;
  for (; t < start + 60.0; t += kDt) {
    r.track_seabed(seabed(t), t);
    worst = std::max(worst, std::abs(r.at(t).eta[2] - (seabed(t) - 2.0 + lag)));
  }
  EXPECT_LT(worst, 1e-3);  // the filter's lag only
}

TEST(SteeredReferenceTest, LimitsFromConfig) {
  const SteeringLimits l = SteeringLimits::from_config(
      ConfigNode::from_string("min_transition_s: 3\nmax_speed_m_s: 0.2\n", "controller.yaml"));
  EXPECT_EQ(l.min_transition_s, 3.0);
  EXPECT_EQ(l.max_speed_m_s, 0.2);
  EXPECT_EQ(l.max_accel_m_s2, SteeringLimits{}.max_accel_m_s2);
  EXPECT_THROW(SteeringLimits::from_config(ConfigNode::from_string("max_accel_m_s2: 0\n", "c")),
               ConfigError);
}

}  // namespace
}  // namespace rovsim
