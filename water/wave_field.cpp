#include "water/wave_field.h"

#include <algorithm>
#include <atomic>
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
  static std::atomic<std::uint64_t> fields{0};
  id_ = ++fields;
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

// |x| ≤ kNearLimit: the Taylor series of sin, cos and exp below leave out less than
// x¹³/13! ≈ 1.3e-19 (sin, exp) and x¹⁴/14! ≈ 2e-21 (cos).
constexpr double kNearLimit = 0.2;

// sin d = d S(d²) to d¹¹/11! and cos d = C(d²) to d¹²/12!, the polynomials in y = d² evaluated
// in Estrin's form (pairs, then pairs of pairs: a short chain of dependent operations, where
// Horner's is as long as the degree). Inlined: the loops that call it vectorise.
[[gnu::always_inline]] inline void sincos_series(double d, double& sin_d, double& cos_d) {
  const double y = d * d;
  const double y2 = y * y;
  const double y4 = y2 * y2;
  const double s0 = 1.0 - y * (1.0 / 6.0);
  const double s1 = 1.0 / 120.0 - y * (1.0 / 5040.0);
  const double s2 = 1.0 / 362880.0 - y * (1.0 / 39916800.0);
  sin_d = d * ((s0 + y2 * s1) + y4 * s2);
  const double c0 = 1.0 - y * (1.0 / 2.0);
  const double c1 = 1.0 / 24.0 - y * (1.0 / 720.0);
  const double c2 = 1.0 / 40320.0 - y * (1.0 / 3628800.0);
  const double c3 = 1.0 / 479001600.0;
  cos_d = (c0 + y2 * c1) + y4 * (c2 + y2 * c3);
}

// e^x to x¹²/12!, in Estrin's form as above.
[[gnu::always_inline]] inline double exp_series(double x) {
  const double x2 = x * x;
  const double x4 = x2 * x2;
  const double x8 = x4 * x4;
  const double a0 = 1.0 + x;
  const double a1 = 1.0 / 2.0 + x * (1.0 / 6.0);
  const double a2 = 1.0 / 24.0 + x * (1.0 / 120.0);
  const double a3 = 1.0 / 720.0 + x * (1.0 / 5040.0);
  const double a4 = 1.0 / 40320.0 + x * (1.0 / 362880.0);
  const double a5 = 1.0 / 3628800.0 + x * (1.0 / 39916800.0);
  const double a6 = 1.0 / 479001600.0;
  return ((a0 + x2 * a1) + x4 * (a2 + x2 * a3)) + x8 * (a4 + x2 * a5 + x4 * a6);
}

// cos θ, sin θ and e^{k z_up} of `count` components from those kept at a nearby point and time
// (cos_0, sin_0, e_0) and the small steps of their phases d and depths kz:
//   cos θ = cos θ₀ cos d − sin θ₀ sin d,  sin θ = sin θ₀ cos d + cos θ₀ sin d,
//   e^{k z_up} = e₀ e^{kz},
// with the series above. False when a step is beyond their reach (kNearLimit); the results
// are then not to be used. Inlined: its loop vectorises in its callers'.
[[gnu::always_inline]] inline bool carry(std::size_t count, const double* d, const double* kz,
                                         const double* cos_0, const double* sin_0,
                                         const double* e_0, double* cos_t, double* sin_t,
                                         double* e) {
#pragma GCC ivdep
  for (std::size_t j = 0; j < count; ++j) {
    double sin_d = 0.0, cos_d = 0.0;
    sincos_series(d[j], sin_d, cos_d);
    cos_t[j] = cos_0[j] * cos_d - sin_0[j] * sin_d;
    sin_t[j] = sin_0[j] * cos_d + cos_0[j] * sin_d;
    e[j] = e_0[j] * exp_series(kz[j]);
  }
  for (std::size_t j = 0; j < count; ++j) {
    if (!(std::abs(d[j]) <= kNearLimit && std::abs(kz[j]) <= kNearLimit)) return false;
  }
  return true;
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
    }
    if (!carry(count, d, kz, cos_0, sin_0, e_0, cos_t, sin_t, e)) return at(p, t);
    add(first, count, cos_t, sin_t, e, sums);
  }
  return sums.ramped(r, r_dot);
}

void WaveField::clock(double t, WaveClock& out) const {
  const std::size_t n = terms_.size();
  out.cos_psi.resize(n);
  out.sin_psi.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const double psi = terms_.phase[j] - terms_.omega[j] * t;
    out.cos_psi[j] = std::cos(psi);
    out.sin_psi[j] = std::sin(psi);
  }
  out.field_id = id_;
  out.time = t;
}

void WaveField::lay_anchor(const Vector3d& p, double z_up, WaveAnchor& anchor) const {
  const std::size_t n = terms_.size();
  anchor.cos_alpha.resize(n);
  anchor.sin_alpha.resize(n);
  anchor.attenuation.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const double alpha = terms_.kx[j] * p[0] + terms_.ky[j] * p[1];
    anchor.cos_alpha[j] = std::cos(alpha);
    anchor.sin_alpha[j] = std::sin(alpha);
    anchor.attenuation[j] = std::exp(terms_.k[j] * z_up);
  }
  anchor.field_id = id_;
  anchor.point = p;
  anchor.z_up = z_up;
}

WaveKinematics WaveField::at(const Vector3d& p, const WaveClock& clock, WaveAnchor& anchor) const {
  if (terms_.empty()) return {};
  if (clock.field_id != id_) return at(p, clock.time);
  double r = 0.0, r_dot = 0.0;
  ramp(clock.time, r, r_dot);
  if (r == 0.0 && r_dot == 0.0) return {};
  const double z_up = clamped_z_up(p);
  if (anchor.field_id != id_) lay_anchor(p, z_up, anchor);
  const std::size_t n = terms_.size();
  for (int attempt = 0; attempt < 2; ++attempt) {
    const double dx = p[0] - anchor.point[0];
    const double dy = p[1] - anchor.point[1];
    const double dz = z_up - anchor.z_up;
    Sums sums;
    bool beyond = false;
    for (std::size_t first = 0; first < n && !beyond; first += kChunk) {
      const std::size_t count = std::min(kChunk, n - first);
      const double* kx = terms_.kx.data() + first;
      const double* ky = terms_.ky.data() + first;
      const double* k = terms_.k.data() + first;
      const double* cos_0 = anchor.cos_alpha.data() + first;
      const double* sin_0 = anchor.sin_alpha.data() + first;
      const double* e_0 = anchor.attenuation.data() + first;
      const double* cos_psi = clock.cos_psi.data() + first;
      const double* sin_psi = clock.sin_psi.data() + first;
      double d[kChunk], kz[kChunk], cos_a[kChunk], sin_a[kChunk], e[kChunk];
      double cos_t[kChunk], sin_t[kChunk];
#pragma GCC ivdep
      for (std::size_t j = 0; j < count; ++j) {
        d[j] = kx[j] * dx + ky[j] * dy;
        kz[j] = k[j] * dz;
      }
      beyond = !carry(count, d, kz, cos_0, sin_0, e_0, cos_a, sin_a, e);
      if (beyond) break;
#pragma GCC ivdep
      for (std::size_t j = 0; j < count; ++j) {  // θ = α + ψ
        cos_t[j] = cos_a[j] * cos_psi[j] - sin_a[j] * sin_psi[j];
        sin_t[j] = sin_a[j] * cos_psi[j] + cos_a[j] * sin_psi[j];
      }
      add(first, count, cos_t, sin_t, e, sums);
    }
    if (!beyond) return sums.ramped(r, r_dot);
    lay_anchor(p, z_up, anchor);  // then at the anchor itself: d = kz = 0
  }
  return at(p, clock.time);  // (not reached: at its anchor a point is within reach)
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
