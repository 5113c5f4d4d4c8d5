#include "controller/spiral_reference.h"

#include <cmath>
#include <stdexcept>

namespace rovsim {

SpiralParams SpiralParams::from_config(const ConfigNode& config) {
  SpiralParams p;
  p.omega_rad_s = config.get("omega_rad_s", p.omega_rad_s);
  p.radius_sq_base_m2 = config.get_positive("radius_sq_base_m2", p.radius_sq_base_m2);
  p.radius_sq_wave_m2 = config.get_non_negative("radius_sq_wave_m2", p.radius_sq_wave_m2);
  if (p.radius_sq_wave_m2 * std::sqrt(2.0) >= p.radius_sq_base_m2) {
    config.fail("radius_sq_wave_m2", "must be below radius_sq_base_m2 / √2 so the radius is real");
  }
  p.vertical_rate_m_s = config.get("vertical_rate_m_s", p.vertical_rate_m_s);
  p.yaw_rate_rad_s = config.get("yaw_rate_rad_s", p.yaw_rate_rad_s);
  return p;
}

SpiralReference::SpiralReference(const SpiralParams& params) : params_(params) {
  if (params.radius_sq_wave_m2 * std::sqrt(2.0) >= params.radius_sq_base_m2) {
    throw std::invalid_argument("SpiralReference: radius_sq_wave_m2 * sqrt(2) must be < base");
  }
}

ReferencePoint SpiralReference::at(double t) const {
  const double w = params_.omega_rad_s, a = params_.radius_sq_base_m2,
               b = params_.radius_sq_wave_m2;
  const double th = w * t, s = std::sin(th), c = std::cos(th);
  // r² = a + b (s − c)  ⇒  2 r ṙ = b ω (c + s)  ⇒  ṙ = b ω (c + s) / (2r)
  const double r = std::sqrt(a + b * (s - c));
  const double r_dot = b * w * (c + s) / (2.0 * r);
  // r̈ = (b ω / 2) [ω (c − s) / r − (c + s) ṙ / r²]
  const double r_ddot = 0.5 * b * w * (w * (c - s) / r - (c + s) * r_dot / (r * r));

  ReferencePoint p;
  p.eta << r * c, r * s, params_.vertical_rate_m_s * t, 0.0, 0.0, params_.yaw_rate_rad_s * t;
  p.eta_dot << r_dot * c - r * w * s, r_dot * s + r * w * c, params_.vertical_rate_m_s, 0.0, 0.0,
      params_.yaw_rate_rad_s;
  p.eta_ddot << r_ddot * c - 2.0 * r_dot * w * s - r * w * w * c,
      r_ddot * s + 2.0 * r_dot * w * c - r * w * w * s, 0.0, 0.0, 0.0, 0.0;
  return p;
}

}  // namespace rovsim
