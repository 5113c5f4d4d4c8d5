#include "water/wave_field.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "water/dispersion.h"
#include "water/jonswap.h"

namespace rovsim {
namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

WaveField::WaveField(const SeaState& sea) : sea_(sea) {
  const std::string why = sea.invalid_reason();
  if (!why.empty()) throw std::invalid_argument("WaveField: " + why);
  depth_m_ = sea.depth_m;
  start_time_s_ = sea.start_time_s;
  ramp_s_ = sea.ramp_s;
  if (sea.kind == WaveKind::kRegular) {
    WaveComponent c;
    c.amplitude_m = 0.5 * sea.height_m;
    c.omega_rad_s = 2.0 * kPi / sea.period_s;
    c.wave_number_rad_m = wave_number(c.omega_rad_s, sea.depth_m, sea.gravity_m_s2);
    c.direction_rad = sea.direction_deg * kPi / 180.0;
    components_.push_back(c);
  } else if (sea.kind == WaveKind::kJonswap) {
    components_ = jonswap_components(sea);
  }
  prepare();
}

WaveField::WaveField(std::vector<WaveComponent> components, double depth_m, double start_time_s,
                     double ramp_s)
    : components_(std::move(components)),
      depth_m_(depth_m),
      start_time_s_(start_time_s),
      ramp_s_(ramp_s) {
  sea_.depth_m = depth_m;
  sea_.start_time_s = start_time_s;
  sea_.ramp_s = ramp_s;
  sea_.kind = components_.empty() ? WaveKind::kNone : WaveKind::kRegular;
  prepare();
}

void WaveField::prepare() {
  terms_.clear();
  for (const WaveComponent& c : components_) {
    if (c.amplitude_m == 0.0) continue;
    Term t;
    t.k = c.wave_number_rad_m;
    t.cos_beta = std::cos(c.direction_rad);
    t.sin_beta = std::sin(c.direction_rad);
    t.kx = t.k * t.cos_beta;
    t.ky = t.k * t.sin_beta;
    t.omega = c.omega_rad_s;
    t.phase = c.phase_rad;
    t.amplitude = c.amplitude_m;
    const double a_omega = c.amplitude_m * c.omega_rad_s;
    const bool deep = depth_m_ <= 0.0;
    const double image_factor = deep ? 0.0 : std::exp(-2.0 * t.k * depth_m_);
    const double denominator = 1.0 - image_factor;
    t.velocity_scale = a_omega / denominator;
    t.acceleration_scale = a_omega * c.omega_rad_s / denominator;
    t.image_factor = image_factor;
    terms_.push_back(t);
  }
}

void WaveField::ramp(double t, double& r, double& r_dot) const {
  r = 1.0;
  r_dot = 0.0;
  if (t < start_time_s_) {
    r = 0.0;
  } else if (ramp_s_ > 0.0 && t < start_time_s_ + ramp_s_) {
    const double phase = kPi * (t - start_time_s_) / ramp_s_;
    r = 0.5 * (1.0 - std::cos(phase));
    r_dot = 0.5 * kPi / ramp_s_ * std::sin(phase);
  }
}

WaveKinematics WaveField::at(const Vector3d& p, double t) const {
  WaveKinematics out;
  if (terms_.empty()) return out;
  double r = 0.0, r_dot = 0.0;
  ramp(t, r, r_dot);
  if (r == 0.0 && r_dot == 0.0) return out;
  const bool deep = depth_m_ <= 0.0;
  double z_up = std::min(-p[2], 0.0);
  if (!deep) z_up = std::max(z_up, -depth_m_);
  double eta = 0.0, uh_n = 0.0, uh_e = 0.0, w = 0.0, ah_n = 0.0, ah_e = 0.0, aw = 0.0;
  for (const Term& c : terms_) {
    const double theta = c.kx * p[0] + c.ky * p[1] - c.omega * t + c.phase;
    const double cos_t = std::cos(theta);
    const double sin_t = std::sin(theta);
    // (F_h, F_v without their denominator, which the scales carry.) An e that underflows to 0
    // (k (h − z_up) beyond ~745) has an image below it that underflows too.
    const double e = std::exp(c.k * z_up);
    const double image = e > 0.0 ? c.image_factor / e : 0.0;
    const double fh = e + image;
    const double fv = e - image;
    eta += c.amplitude * cos_t;
    const double uh = c.velocity_scale * fh * cos_t;
    const double ah = c.acceleration_scale * fh * sin_t;
    uh_n += uh * c.cos_beta;
    uh_e += uh * c.sin_beta;
    ah_n += ah * c.cos_beta;
    ah_e += ah * c.sin_beta;
    w += c.velocity_scale * fv * sin_t;
    aw -= c.acceleration_scale * fv * cos_t;
  }
  // NED: z down, so the upward w and ∂w/∂t change sign.
  const Vector3d u(uh_n, uh_e, -w);
  const Vector3d a(ah_n, ah_e, -aw);
  out.elevation_m = r * eta;
  out.velocity_ned = r * u;
  out.acceleration_ned = r * a + r_dot * u;
  return out;
}

double WaveField::elevation(double x, double y, double t) const {
  if (terms_.empty()) return 0.0;
  double r = 0.0, r_dot = 0.0;
  ramp(t, r, r_dot);
  double eta = 0.0;
  for (const Term& c : terms_)
    eta += c.amplitude * std::cos(c.kx * x + c.ky * y - c.omega * t + c.phase);
  return r * eta;
}

}  // namespace rovsim
