// A regular Airy wave's orbital velocity and acceleration against linear potential theory,
// written out here from the velocity potential (not the library's form), at several depths.
#include "water/wave_field.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include <gtest/gtest.h>

namespace rovsim {
namespace {

constexpr double kG = 9.80665;
constexpr double kPi = 3.14159265358979323846;
constexpr double kTol = 1e-9;  // [m/s, m/s², m] the bar

// k of ω² = g k tanh(k h) by bisection: independent of the library's Newton iteration.
double bisected_wave_number(double omega, double h) {
  double lo = 1e-9, hi = 100.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (kG * mid * std::tanh(mid * h) > omega * omega ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

SeaState regular(double height, double period, double direction_deg, double depth) {
  SeaState s;
  s.kind = WaveKind::kRegular;
  s.height_m = height;
  s.period_s = period;
  s.direction_deg = direction_deg;
  s.depth_m = depth;
  s.gravity_m_s2 = kG;
  return s;
}

// Linear theory from the potential φ = (g H / 2ω) cosh(k(z + h)) / cosh(k h) sin θ, θ = k s − ω t
// (s along the wave's direction, z up): u_s = ∂φ/∂s, w = ∂φ/∂z, η = −(1/g) ∂φ/∂t at z = 0, and
// ∂u/∂t, ∂w/∂t. Returned in NED.
WaveKinematics potential_theory(double height, double period, double direction_deg, double h,
                                const Vector3d& p, double t) {
  const double omega = 2.0 * kPi / period;
  const double k = bisected_wave_number(omega, h);
  const double beta = direction_deg * kPi / 180.0;
  const double s = p[0] * std::cos(beta) + p[1] * std::sin(beta);
  const double z = -p[2];
  const double theta = k * s - omega * t;
  const double amplitude = kG * height / (2.0 * omega);  // of φ
  const double ch = std::cosh(k * (z + h)) / std::cosh(k * h);
  const double sh = std::sinh(k * (z + h)) / std::cosh(k * h);
  const double us = amplitude * k * ch * std::cos(theta);
  const double w = amplitude * k * sh * std::sin(theta);
  const double dus_dt = amplitude * k * ch * omega * std::sin(theta);
  const double dw_dt = -amplitude * k * sh * omega * std::cos(theta);
  WaveKinematics out;
  out.elevation_m = -(1.0 / kG) * amplitude * (-omega) * std::cos(theta);
  out.velocity_ned = Vector3d(us * std::cos(beta), us * std::sin(beta), -w);
  out.acceleration_ned = Vector3d(dus_dt * std::cos(beta), dus_dt * std::sin(beta), -dw_dt);
  return out;
}

// Proves the orbital velocity, acceleration and elevation of a regular wave (H 0.5 m, T 5 s,
// towards 30°, on 20 m of water) equal linear potential theory to 1e-9 from the surface to
// just above the bottom, at two places and times.
TEST(WaveFieldTest, RegularWaveEqualsLinearTheoryAtSeveralDepths) {
  const double h = 20.0;
  const WaveField field(regular(0.5, 5.0, 30.0, h));
  double worst = 0.0;
  for (const double depth : {0.0, 1.0, 5.0, 10.0, 19.9}) {
    for (const double t : {0.3, 7.1}) {
      const Vector3d p(3.7, -2.1, depth);
      const WaveKinematics got = field.at(p, t);
      const WaveKinematics want = potential_theory(0.5, 5.0, 30.0, h, p, t);
      EXPECT_NEAR(got.elevation_m, want.elevation_m, kTol);
      worst = std::max({worst, (got.velocity_ned - want.velocity_ned).cwiseAbs().maxCoeff(),
                        (got.acceleration_ned - want.acceleration_ned).cwiseAbs().maxCoeff()});
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(got.velocity_ned[i], want.velocity_ned[i], kTol) << depth << " m, t " << t;
        EXPECT_NEAR(got.acceleration_ned[i], want.acceleration_ned[i], kTol)
            << depth << " m, t " << t;
      }
    }
  }
  std::printf(
      "regular wave H 0.5 m T 5 s on 20 m, depths 0-19.9 m: largest difference from "
      "potential theory %.2e (m/s, m/s²)\n",
      worst);
}

// Proves the deep-water form (depth 0 = deep): velocity a ω e^{k z} on a circle, k = ω²/g, to
// 1e-9, and that it is what a very deep finite depth gives.
TEST(WaveFieldTest, DeepWaterOrbitsAreCircles) {
  const double a = 0.4, period = 4.0;
  const double omega = 2.0 * kPi / period;
  const double k = omega * omega / kG;
  const WaveField deep(regular(2.0 * a, period, 0.0, 0.0));
  const WaveField very_deep(regular(2.0 * a, period, 0.0, 2000.0));
  for (const double depth : {0.0, 2.0, 6.0}) {
    const Vector3d p(1.3, 0.0, depth);
    const double t = 2.2;
    const double theta = k * p[0] - omega * t;
    const double speed = a * omega * std::exp(-k * depth);
    const WaveKinematics got = deep.at(p, t);
    EXPECT_NEAR(got.velocity_ned[0], speed * std::cos(theta), kTol);
    EXPECT_NEAR(got.velocity_ned[2], -speed * std::sin(theta), kTol);
    EXPECT_NEAR(got.velocity_ned.norm(), speed, kTol);
    const WaveKinematics far = very_deep.at(p, t);
    EXPECT_NEAR((far.velocity_ned - got.velocity_ned).norm(), 0.0, kTol);
  }
}

// Proves the ramp: before its start the water is calm, during it the acceleration is the time
// derivative of the velocity (central differences, to 1e-6), after it the full wave.
TEST(WaveFieldTest, RampIsCalmThenGrowsWithAConsistentAcceleration) {
  SeaState s = regular(0.5, 5.0, 0.0, 20.0);
  s.start_time_s = 10.0;
  s.ramp_s = 5.0;
  const WaveField field(s);
  const Vector3d p(0.0, 0.0, 2.0);
  EXPECT_EQ(field.at(p, 9.0).velocity_ned.norm(), 0.0);
  const double dt = 1e-5;
  for (const double t : {10.5, 12.0, 14.7}) {
    const Vector3d numeric =
        (field.at(p, t + dt).velocity_ned - field.at(p, t - dt).velocity_ned) / (2.0 * dt);
    EXPECT_NEAR((field.at(p, t).acceleration_ned - numeric).norm(), 0.0, 1e-6) << t;
  }
  SeaState unramped = s;
  unramped.ramp_s = 0.0;
  const WaveField full(unramped);
  EXPECT_NEAR((field.at(p, 16.0).velocity_ned - full.at(p, 16.0).velocity_ned).norm(), 0.0, 0.0);
}

// Proves points above the surface take the surface's kinematics and points below the bottom
// the bottom's, where the vertical velocity vanishes (F_v(−h) = 0).
TEST(WaveFieldTest, ClampsAboveTheSurfaceAndBelowTheBottom) {
  const WaveField field(regular(1.0, 6.0, 0.0, 10.0));
  const double t = 1.1;
  EXPECT_EQ(field.at({2.0, 0.0, -1.0}, t).velocity_ned, field.at({2.0, 0.0, 0.0}, t).velocity_ned);
  const WaveKinematics bottom = field.at({2.0, 0.0, 12.0}, t);
  EXPECT_EQ(bottom.velocity_ned, field.at({2.0, 0.0, 10.0}, t).velocity_ned);
  EXPECT_NEAR(bottom.velocity_ned[2], 0.0, 1e-15);
}

// Proves near() (the RK4 stages' waves from the step's first stage) is at() to rounding: a
// 0.5 m JONSWAP sea of 32 components on 30 m, spread, at points and times within what an RK4
// step of 1 ms moves a vehicle (up to 5 mm and 1 ms, crossing the surface once), differs from
// at() by at most 1e-13 of the field's size, or 1e-12 after 1000 s, where the phase θ (some
// 4000 rad) is itself rounded to ~5e-13 in at(); a point or time beyond the series' reach, and
// a reference of another field, give at()'s own bits.
TEST(WaveFieldTest, NearAStageEqualsTheFieldToRounding) {
  SeaState sea;
  sea.kind = WaveKind::kJonswap;
  sea.height_m = 0.5;
  sea.period_s = 5.0;
  sea.direction_deg = 60.0;
  sea.spreading_n = 4.0;
  sea.components = 32;
  sea.depth_m = 30.0;
  sea.gravity_m_s2 = kG;
  const WaveField field(sea);
  const WaveField other(regular(0.5, 5.0, 0.0, 30.0));
  const Vector3d references[] = {{12.0, -40.0, 5.0}, {-3.0, 7.0, 0.002}, {60.0, 25.0, 29.99}};
  for (const auto& [t0, bound] : {std::pair{0.0, 1e-13}, {17.3, 1e-13}, {1000.0, 1e-12}}) {
    double worst = 0.0, scale = 0.0;
    for (const Vector3d& p0 : references) {
      WaveReference reference;
      const WaveKinematics exact0 = field.at(p0, t0, &reference);
      ASSERT_EQ(reference.field, &field);
      scale = std::max({scale, exact0.velocity_ned.norm(), exact0.acceleration_ned.norm()});
      for (int k = 0; k < 27; ++k) {
        const Vector3d offset(0.005 * (k % 3 - 1), 0.005 * (k / 3 % 3 - 1), 0.005 * (k / 9 - 1));
        for (const double dt : {0.0, 0.0005, 0.001}) {
          const WaveKinematics exact = field.at(p0 + offset, t0 + dt);
          const WaveKinematics approx = field.near(reference, p0 + offset, t0 + dt);
          worst = std::max({worst, std::abs(exact.elevation_m - approx.elevation_m),
                            (exact.velocity_ned - approx.velocity_ned).norm(),
                            (exact.acceleration_ned - approx.acceleration_ned).norm()});
        }
      }
      const Vector3d far = p0 + Vector3d(1.0, 0.0, 0.0);
      EXPECT_EQ(field.near(reference, far, t0).velocity_ned, field.at(far, t0).velocity_ned);
      EXPECT_EQ(field.near(reference, p0, t0 + 1.0).acceleration_ned,
                field.at(p0, t0 + 1.0).acceleration_ned);
      EXPECT_EQ(other.near(reference, p0, t0).velocity_ned, other.at(p0, t0).velocity_ned);
    }
    std::printf("t0 %g s: near() against at(), largest difference %.3g (the field up to %.3g)\n",
                t0, worst, scale);
    EXPECT_LT(worst, bound * scale);
  }
}

// Proves the anchored at() (the tether's nodes: one clock a call, each point from its anchor) is
// at() to rounding: three points of the same sea as above, drifting in circles of 0.3 m (the
// waves' orbits) and downstream at 0.5 m/s, asked 50 times a second for 30 s, re-anchored as they
// leave their anchors' reach, differ from at() by at most 1e-13 of the field's size; an anchor
// or a clock of another field is laid again, or not used.
TEST(WaveFieldTest, AnchoredPointsEqualTheFieldToRounding) {
  SeaState sea;
  sea.kind = WaveKind::kJonswap;
  sea.height_m = 0.5;
  sea.period_s = 5.0;
  sea.direction_deg = 60.0;
  sea.spreading_n = 4.0;
  sea.components = 32;
  sea.depth_m = 30.0;
  sea.gravity_m_s2 = kG;
  const WaveField field(sea);
  const WaveField copy = field;
  const WaveField other(regular(0.5, 5.0, 0.0, 30.0));
  EXPECT_EQ(copy.id(), field.id());
  EXPECT_NE(other.id(), field.id());
  const Vector3d starts[] = {{12.0, -40.0, 5.0}, {-3.0, 7.0, 0.05}, {60.0, 25.0, 29.0}};
  WaveAnchor anchors[3];
  WaveClock clock;
  double worst = 0.0, scale = 0.0;
  int laid = 0;
  for (int call = 0; call <= 1500; ++call) {
    const double t = 0.02 * call;
    field.clock(t, clock);
    for (int i = 0; i < 3; ++i) {
      const double a = 2.0 * kPi * t / 5.0 + i;
      const Vector3d p = starts[i] + Vector3d(0.5 * t + 0.3 * std::cos(a), 0.0, 0.3 * std::sin(a));
      const Vector3d before = anchors[i].point;
      const WaveKinematics exact = field.at(p, t);
      const WaveKinematics anchored = copy.at(p, clock, anchors[i]);
      laid += anchors[i].point != before;
      scale = std::max({scale, exact.velocity_ned.norm(), exact.acceleration_ned.norm()});
      worst = std::max({worst, std::abs(exact.elevation_m - anchored.elevation_m),
                        (exact.velocity_ned - anchored.velocity_ned).norm(),
                        (exact.acceleration_ned - anchored.acceleration_ned).norm()});
    }
  }
  std::printf(
      "anchored at() against at(): largest difference %.3g (the field up to %.3g), %d "
      "anchors laid in 4503 calls\n",
      worst, scale, laid);
  EXPECT_LT(worst, 1e-13 * scale);
  EXPECT_GT(laid, 3);     // the points left their anchors' reach
  EXPECT_LT(laid, 2000);  // and mostly did not
  // Another field's anchor is laid again; another field's clock is not used.
  const Vector3d p(1.0, 2.0, 3.0);
  EXPECT_EQ(other.at(p, clock, anchors[0]).velocity_ned, other.at(p, clock.time).velocity_ned);
  WaveClock other_clock;
  other.clock(clock.time, other_clock);
  EXPECT_LT(
      (other.at(p, other_clock, anchors[0]).velocity_ned - other.at(p, clock.time).velocity_ned)
          .norm(),
      1e-13);
  EXPECT_EQ(anchors[0].field_id, other.id());
}

}  // namespace
}  // namespace rovsim
