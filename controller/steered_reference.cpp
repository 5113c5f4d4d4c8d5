#include "controller/steered_reference.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rovsim {

namespace {

constexpr double kTwoPi = 2.0 * M_PI;
// Peaks of the quintic's basis functions on [0, 1] (see the header): max|h0'| = 15/8,
// max|h0''| = 10/√3 at τ = (3 ∓ √3)/6, max|h1''| ≈ 3.94 at τ ≈ 0.243 (rounded up).
constexpr double kPeakH0Rate = 1.875;
constexpr double kPeakH0Accel = 5.7735026918962576;
constexpr double kPeakH1Accel = 3.95;

struct Basis {
  double h0, h1, h2;     // values
  double d0, d1, d2;     // d/dτ
  double dd0, dd1, dd2;  // d²/dτ²
};

Basis basis(double tau) {
  const double t2 = tau * tau, t3 = t2 * tau, t4 = t3 * tau, t5 = t4 * tau;
  Basis b;
  b.h0 = 1.0 - 10.0 * t3 + 15.0 * t4 - 6.0 * t5;
  b.d0 = -30.0 * t2 + 60.0 * t3 - 30.0 * t4;
  b.dd0 = -60.0 * tau + 180.0 * t2 - 120.0 * t3;
  b.h1 = tau - 6.0 * t3 + 8.0 * t4 - 3.0 * t5;
  b.d1 = 1.0 - 18.0 * t2 + 32.0 * t3 - 15.0 * t4;
  b.dd1 = -36.0 * tau + 96.0 * t2 - 60.0 * t3;
  b.h2 = 0.5 * (t2 - 3.0 * t3 + 3.0 * t4 - t5);
  b.d2 = 0.5 * (2.0 * tau - 9.0 * t2 + 12.0 * t3 - 5.0 * t4);
  b.dd2 = 0.5 * (2.0 - 18.0 * tau + 36.0 * t2 - 20.0 * t3);
  return b;
}

// Least T with kPeakH0Rate |d| / T <= v and kPeakH0Accel |d| / T² + kPeakH1Accel |ḋ| / T <= a.
double axis_duration(double d, double d_dot, double v, double a) {
  const double by_speed = kPeakH0Rate * std::abs(d) / v;
  // a T² − kPeakH1Accel |ḋ| T − kPeakH0Accel |d| = 0, positive root.
  const double b = kPeakH1Accel * std::abs(d_dot);
  const double by_accel = (b + std::sqrt(b * b + 4.0 * a * kPeakH0Accel * std::abs(d))) / (2.0 * a);
  return std::max(by_speed, by_accel);
}

double positive(const ConfigNode& config, const std::string& key, double value) {
  return config.get_positive(key, value);
}

}  // namespace

SteeringLimits SteeringLimits::from_config(const ConfigNode& config) {
  SteeringLimits l;
  l.min_transition_s = positive(config, "min_transition_s", l.min_transition_s);
  l.max_speed_m_s = positive(config, "max_speed_m_s", l.max_speed_m_s);
  l.max_accel_m_s2 = positive(config, "max_accel_m_s2", l.max_accel_m_s2);
  l.max_turn_rate_rad_s = positive(config, "max_turn_rate_rad_s", l.max_turn_rate_rad_s);
  l.max_turn_accel_rad_s2 = positive(config, "max_turn_accel_rad_s2", l.max_turn_accel_rad_s2);
  return l;
}

SteeredReference::SteeredReference(const SpiralParams& spiral, ReferenceKind initial,
                                   const Vector6d& pose, const SteeringLimits& limits)
    : spiral_(spiral), limits_(limits), kind_(initial), pose_(pose) {
  const double values[] = {limits.min_transition_s, limits.max_speed_m_s, limits.max_accel_m_s2,
                           limits.max_turn_rate_rad_s, limits.max_turn_accel_rad_s2};
  for (double v : values) {
    if (!(v > 0.0 && std::isfinite(v))) {
      throw std::invalid_argument("SteeredReference: every steering limit must be > 0");
    }
  }
}

ReferencePoint SteeredReference::base_at(double t) const {
  if (kind_ == ReferenceKind::kAltitude) {
    ReferencePoint p = HoldReference(pose_).at(t);
    p.eta_dot[2] = seabed_rate_;
    return p;
  }
  if (kind_ != ReferenceKind::kSpiral) return HoldReference(pose_).at(t);
  ReferencePoint p = spiral_.at(t - spiral_offset_);
  p.eta[5] += spiral_yaw_turns_;
  return p;
}

ReferencePoint SteeredReference::at(double t) const {
  ReferencePoint p = base_at(t);
  if (!transition_ || t >= t0_ + duration_) return p;
  const double tau = std::max(0.0, (t - t0_) / duration_);
  const Basis b = basis(tau);
  const double T = duration_;
  p.eta += delta_ * b.h0 + delta_dot_ * (T * b.h1) + delta_ddot_ * (T * T * b.h2);
  p.eta_dot += delta_ * (b.d0 / T) + delta_dot_ * b.d1 + delta_ddot_ * (T * b.d2);
  p.eta_ddot += delta_ * (b.dd0 / (T * T)) + delta_dot_ * (b.dd1 / T) + delta_ddot_ * b.dd2;
  return p;
}

double SteeredReference::transfer(double t) const {
  if (!transition_) return 1.0;
  return std::clamp((t - t0_) / duration_, 0.0, 1.0);
}

Vector6d SteeredReference::target(double t) const {
  return base_at(t).eta;
}

void SteeredReference::start_transition(const ReferencePoint& old, double t0) {
  ReferencePoint next = base_at(t0);
  // Whole turns so that the yaw offset is in (−π, π]: the short way round, ψ_d continuous.
  const double turns = kTwoPi * std::round((old.eta[5] - next.eta[5]) / kTwoPi);
  if (kind_ == ReferenceKind::kSpiral) {
    spiral_yaw_turns_ += turns;
  } else {
    pose_[5] += turns;
  }
  next.eta[5] += turns;
  delta_ = old.eta - next.eta;
  delta_dot_ = old.eta_dot - next.eta_dot;
  delta_ddot_ = old.eta_ddot - next.eta_ddot;
  double duration = limits_.min_transition_s;
  for (int i = 0; i < kDof; ++i) {
    const bool linear = i < 3;
    const double v = linear ? limits_.max_speed_m_s : limits_.max_turn_rate_rad_s;
    const double a = linear ? limits_.max_accel_m_s2 : limits_.max_turn_accel_rad_s2;
    duration = std::max(duration, axis_duration(delta_[i], delta_dot_[i], v, a));
  }
  transition_ = true;
  t0_ = t0;
  duration_ = duration;
}

void SteeredReference::leave_spiral(double t) {
  if (kind_ == ReferenceKind::kSpiral) spiral_left_at_ = t - spiral_offset_;
}

void SteeredReference::hold(const Vector6d& vehicle_pose, double t) {
  const ReferencePoint old = at(t);
  leave_spiral(t);
  kind_ = ReferenceKind::kHold;
  pose_ = vehicle_pose;
  pose_[3] = 0.0;
  pose_[4] = 0.0;
  start_transition(old, t);
}

void SteeredReference::go_to(double x, double y, double z, double psi, double t) {
  const ReferencePoint old = at(t);
  leave_spiral(t);
  kind_ = ReferenceKind::kWaypoint;
  pose_ << x, y, z, 0.0, 0.0, psi;
  start_transition(old, t);
}

void SteeredReference::hold_altitude(double altitude_m, double x, double y, double psi,
                                     double seabed_depth_m, double t) {
  const ReferencePoint old = at(t);
  leave_spiral(t);
  // From one altitude hold to another (a survey's next lane) the seabed's filter carries on:
  // restarting it on this one measurement, at rest, would put the measurement's noise and the
  // old ĥ's rate into the move (its z rate mismatch, integrated over a lane's 100 s transition,
  // drifted z_d by 2 m on the estimated altitude).
  if (kind_ != ReferenceKind::kAltitude) {
    seabed_filtered_ = seabed_depth_m;
    seabed_rate_ = 0.0;
    seabed_time_ = t;
  }
  kind_ = ReferenceKind::kAltitude;
  altitude_m_ = altitude_m;
  pose_ << x, y, seabed_filtered_ - altitude_m, 0.0, 0.0, psi;
  start_transition(old, t);
}

void SteeredReference::track_seabed(std::optional<double> seabed_depth_m, double t) {
  if (kind_ != ReferenceKind::kAltitude) return;
  const double dt = std::max(0.0, t - seabed_time_);
  seabed_time_ = t;
  if (!seabed_depth_m || !std::isfinite(*seabed_depth_m)) {
    seabed_rate_ = 0.0;
    return;
  }
  const double h = *seabed_depth_m;
  seabed_filtered_ += (h - seabed_filtered_) * (1.0 - std::exp(-dt / altitude_filter_s_));
  seabed_rate_ = (h - seabed_filtered_) / altitude_filter_s_;
  pose_[2] = seabed_filtered_ - altitude_m_;
}

void SteeredReference::resume_spiral(double t) {
  if (kind_ == ReferenceKind::kSpiral) return;
  const ReferencePoint old = at(t);
  kind_ = ReferenceKind::kSpiral;
  spiral_offset_ = t - spiral_left_at_;
  spiral_yaw_turns_ = 0.0;
  start_transition(old, t);
}

}  // namespace rovsim
