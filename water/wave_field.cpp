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
  terms_ = Terms{};
  for (const WaveComponent& c : components_) {
    if (c.amplitude_m == 0.0) continue;
    const double k = c.wave_number_rad_m;
    const double cos_beta = std::cos(c.direction_rad);
    const double sin_beta = std::sin(c.direction_rad);
    terms_.k.push_back(k);
    terms_.cos_beta.push_back(cos_beta);
    terms_.sin_beta.push_back(sin_beta);
    terms_.kx.push_back(k * cos_beta);
    terms_.ky.push_back(k * sin_beta);
    terms_.omega.push_back(c.omega_rad_s);
    terms_.phase.push_back(c.phase_rad);
    terms_.amplitude.push_back(c.amplitude_m);
    const double a_omega = c.amplitude_m * c.omega_rad_s;
    const bool deep = depth_m_ <= 0.0;
    const double image_factor = deep ? 0.0 : std::exp(-2.0 * k * depth_m_);
    const double denominator = 1.0 - image_factor;
    terms_.velocity_scale.push_back(a_omega / denominator);
    terms_.acceleration_scale.push_back(a_omega * c.omega_rad_s / denominator);
    terms_.image_factor.push_back(image_factor);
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
// (k (h − z_up) beyond ~745) has an image below it that underflows too. The terms first (a loop
// that vectorises), then their sums in the components' order.
void WaveField::add(std::size_t first, std::size_t count, const double* cos_t, const double* sin_t,
                    const double* e, Sums& sums) const {
  double eta[kChunk], uh_n[kChunk], uh_e[kChunk], ah_n[kChunk], ah_e[kChunk], w[kChunk], aw[kChunk];
  const double* amplitude = terms_.amplitude.data() + first;
  const double* velocity_scale = terms_.velocity_scale.data() + first;
  const double* acceleration_scale = terms_.acceleration_scale.data() + first;
  const double* cos_beta = terms_.cos_beta.data() + first;
  const double* sin_beta = terms_.sin_beta.data() + first;
  const double* image_factor = terms_.image_factor.data() + first;
#pragma GCC ivdep  // (separate arrays: no iteration writes what another reads)
  for (std::size_t j = 0; j < count; ++j) {
    const double quotient = image_factor[j] / e[j];
    const double image = e[j] > 0.0 ? quotient : 0.0;
    const double fh = e[j] + image;
    const double fv = e[j] - image;
    eta[j] = amplitude[j] * cos_t[j];
    const double uh = velocity_scale[j] * fh * cos_t[j];
    const double ah = acceleration_scale[j] * fh * sin_t[j];
    uh_n[j] = uh * cos_beta[j];
    uh_e[j] = uh * sin_beta[j];
    ah_n[j] = ah * cos_beta[j];
    ah_e[j] = ah * sin_beta[j];
    w[j] = velocity_scale[j] * fv * sin_t[j];
    aw[j] = acceleration_scale[j] * fv * cos_t[j];
  }
  for (std::size_t j = 0; j < count; ++j) {
    sums.eta += eta[j];
    sums.uh_n += uh_n[j];
    sums.uh_e += uh_e[j];
    sums.ah_n += ah_n[j];
    sums.ah_e += ah_e[j];
    sums.w += w[j];
    sums.aw -= aw[j];
  }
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
  double s = 1.0 + x * (1.0 / 8.0);
  s = 1.0 + x * (1.0 / 7.0) * s;
  s = 1.0 + x * (1.0 / 6.0) * s;
  s = 1.0 + x * (1.0 / 5.0) * s;
  s = 1.0 + x * (1.0 / 4.0) * s;
  s = 1.0 + x * (1.0 / 3.0) * s;
  s = 1.0 + x * (1.0 / 2.0) * s;
  return 1.0 + x * s;
}

}  // namespace

WaveKinematics WaveField::at(const Vector3d& p, double t, WaveReference* keep) const {
  if (keep) keep->field = nullptr;
  if (terms_.empty()) return {};
  double r = 0.0, r_dot = 0.0;
  ramp(t, r, r_dot);
  if (r == 0.0 && r_dot == 0.0) return {};
  const double z_up = clamped_z_up(p);
  const std::size_t n = terms_.size();
  if (keep) {
    keep->cos_theta.resize(n);
    keep->sin_theta.resize(n);
    keep->attenuation.resize(n);
  }
  Sums sums;
  for (std::size_t first = 0; first < n; first += kChunk) {
    const std::size_t count = std::min(kChunk, n - first);
    double theta[kChunk], cos_t[kChunk], sin_t[kChunk], e[kChunk];
    const double* kx = terms_.kx.data() + first;
    const double* ky = terms_.ky.data() + first;
    const double* omega = terms_.omega.data() + first;
    const double* phase = terms_.phase.data() + first;
#pragma GCC ivdep
    for (std::size_t j = 0; j < count; ++j)
      theta[j] = kx[j] * p[0] + ky[j] * p[1] - omega[j] * t + phase[j];
    for (std::size_t j = 0; j < count; ++j) {
      cos_t[j] = std::cos(theta[j]);
      sin_t[j] = std::sin(theta[j]);
      e[j] = std::exp(terms_.k[first + j] * z_up);
    }
    add(first, count, cos_t, sin_t, e, sums);
    if (keep) {
      std::copy(cos_t, cos_t + count, keep->cos_theta.begin() + first);
      std::copy(sin_t, sin_t + count, keep->sin_theta.begin() + first);
      std::copy(e, e + count, keep->attenuation.begin() + first);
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
  const std::size_t n = terms_.size();
  Sums sums;
  for (std::size_t first = 0; first < n; first += kChunk) {
    const std::size_t count = std::min(kChunk, n - first);
    const double* kx = terms_.kx.data() + first;
    const double* ky = terms_.ky.data() + first;
    const double* k = terms_.k.data() + first;
    const double* omega = terms_.omega.data() + first;
    const double* cos_0 = reference.cos_theta.data() + first;
    const double* sin_0 = reference.sin_theta.data() + first;
    const double* e_0 = reference.attenuation.data() + first;
    double d[kChunk], kz[kChunk], cos_t[kChunk], sin_t[kChunk], e[kChunk];
#pragma GCC ivdep
    for (std::size_t j = 0; j < count; ++j) {
      d[j] = kx[j] * dx + ky[j] * dy - omega[j] * dt;
      kz[j] = k[j] * dz;
      double sin_d = 0.0, cos_d = 0.0;
      sincos_series(d[j], sin_d, cos_d);
      cos_t[j] = cos_0[j] * cos_d - sin_0[j] * sin_d;
      sin_t[j] = sin_0[j] * cos_d + cos_0[j] * sin_d;
      e[j] = e_0[j] * exp_series(kz[j]);
    }
    for (std::size_t j = 0; j < count; ++j) {
      if (!(std::abs(d[j]) <= kNearLimit && std::abs(kz[j]) <= kNearLimit)) return at(p, t);
    }
    add(first, count, cos_t, sin_t, e, sums);
  }
  return sums.ramped(r, r_dot);
}

double WaveField::elevation(double x, double y, double t) const {
  if (terms_.empty()) return 0.0;
  double r = 0.0, r_dot = 0.0;
  ramp(t, r, r_dot);
  double eta = 0.0;
  for (std::size_t j = 0; j < terms_.size(); ++j) {
    eta += terms_.amplitude[j] *
           std::cos(terms_.kx[j] * x + terms_.ky[j] * y - terms_.omega[j] * t + terms_.phase[j]);
  }
  return r * eta;
}

}  // namespace rovsim
