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

double WaveField::clamped_z_up(const Vector3d& p) const {
  const double z_up = std::min(-p[2], 0.0);
  return depth_m_ > 0.0 ? std::max(z_up, -depth_m_) : z_up;
}

// The components' sums (the ramp applied after) into kinematics, in NED (z down: the upward w
// and ∂w/∂t change sign).
WaveKinematics WaveField::Sums::ramped(double r, double r_dot) const {
  const Vector3d u(uh_n, uh_e, -w);
  const Vector3d a(ah_n, ah_e, -aw);
  WaveKinematics out;
  out.elevation_m = r * eta;
  out.velocity_ned = r * u;
  out.acceleration_ned = r * a + r_dot * u;
  return out;
}

// (F_h, F_v without their denominator, which the scales carry.) An e that underflows to 0
// (k (h − z_up) beyond ~745) has an image below it that underflows too.
void WaveField::Sums::add(const Term& c, double cos_t, double sin_t, double e) {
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

namespace {

// |x| ≤ kNearLimit: the Taylor series of sin, cos and exp in near() leave out less than
// x⁹/9! ≈ 5e-18 (sin, exp) and x¹⁰/10! ≈ 3e-20 (cos).
constexpr double kNearLimit = 0.05;

// sin d = d (1 − d²/(2·3) (1 − d²/(4·5) (1 − d²/(6·7)))) to d⁷/7!, and cos d the same way to
// d⁸/8! (Horner's forms; the reciprocals are constants).
void sincos_series(double d, double& sin_d, double& cos_d) {
  const double d2 = d * d;
  sin_d = d * (1.0 - d2 * (1.0 / 6.0) * (1.0 - d2 * (1.0 / 20.0) * (1.0 - d2 * (1.0 / 42.0))));
  cos_d =
      1.0 - d2 * (1.0 / 2.0) *
                (1.0 - d2 * (1.0 / 12.0) * (1.0 - d2 * (1.0 / 30.0) * (1.0 - d2 * (1.0 / 56.0))));
}

// e^x = 1 + x (1 + x/2 (1 + x/3 (… (1 + x/8)))) to x⁸/8!.
double exp_series(double x) {
  constexpr double kInverse[9] = {0.0,       1.0,       1.0 / 2.0, 1.0 / 3.0, 1.0 / 4.0,
                                  1.0 / 5.0, 1.0 / 6.0, 1.0 / 7.0, 1.0 / 8.0};
  double s = 1.0;
  for (int n = 8; n >= 1; --n) s = 1.0 + x * kInverse[n] * s;
  return s;
}

}  // namespace

WaveKinematics WaveField::at(const Vector3d& p, double t, WaveReference* keep) const {
  if (keep) keep->field = nullptr;
  if (terms_.empty()) return {};
  double r = 0.0, r_dot = 0.0;
  ramp(t, r, r_dot);
  if (r == 0.0 && r_dot == 0.0) return {};
  const double z_up = clamped_z_up(p);
  if (keep) {
    keep->cos_theta.resize(terms_.size());
    keep->sin_theta.resize(terms_.size());
    keep->attenuation.resize(terms_.size());
  }
  Sums sums;
  for (std::size_t j = 0; j < terms_.size(); ++j) {
    const Term& c = terms_[j];
    const double theta = c.kx * p[0] + c.ky * p[1] - c.omega * t + c.phase;
    const double cos_t = std::cos(theta);
    const double sin_t = std::sin(theta);
    const double e = std::exp(c.k * z_up);
    sums.add(c, cos_t, sin_t, e);
    if (keep) {
      keep->cos_theta[j] = cos_t;
      keep->sin_theta[j] = sin_t;
      keep->attenuation[j] = e;
    }
  }
  if (keep) {
    keep->field = this;
    keep->point = p;
    keep->time = t;
    keep->z_up = z_up;
  }
  return sums.ramped(r, r_dot);
}

WaveKinematics WaveField::near(const WaveReference& reference, const Vector3d& p, double t) const {
  if (reference.field != this) return at(p, t);
  double r = 0.0, r_dot = 0.0;
  ramp(t, r, r_dot);
  if (r == 0.0 && r_dot == 0.0) return {};
  const double dx = p[0] - reference.point[0];
  const double dy = p[1] - reference.point[1];
  const double dt = t - reference.time;
  const double dz = clamped_z_up(p) - reference.z_up;
  Sums sums;
  for (std::size_t j = 0; j < terms_.size(); ++j) {
    const Term& c = terms_[j];
    const double d = c.kx * dx + c.ky * dy - c.omega * dt;
    const double kz = c.k * dz;
    if (!(std::abs(d) <= kNearLimit && std::abs(kz) <= kNearLimit)) return at(p, t);
    double sin_d = 0.0, cos_d = 0.0;
    sincos_series(d, sin_d, cos_d);
    const double exp_kz = exp_series(kz);
    const double cos_t = reference.cos_theta[j] * cos_d - reference.sin_theta[j] * sin_d;
    const double sin_t = reference.sin_theta[j] * cos_d + reference.cos_theta[j] * sin_d;
    const double e = reference.attenuation[j] * exp_kz;
    sums.add(c, cos_t, sin_t, e);
  }
  return sums.ramped(r, r_dot);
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
