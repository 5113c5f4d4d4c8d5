// The paper's spiral dive (eq. 21–22) with analytic derivatives:
//
//   θ = ω t,  r(θ) = √(a + b (sin θ − cos θ)),  x_d = r cos θ,  y_d = r sin θ,
//   z_d = v_z t,  φ_d = θ_d = 0,  ψ_d = ω t
//
// with a = 25 m², b = 10 m², ω = 0.05π rad/s. Eq. 21 prints z_d = −0.25 t, which in the paper's
// own z-down frame is an ascent; the text calls it a dive, so v_z = +0.25 m/s (z grows, the
// vehicle goes deeper). The sign is a YAML setting.
#pragma once

#include "common/config.h"
#include "controller/trajectory_reference.h"

namespace rovsim {

struct SpiralParams {
  double omega_rad_s = 0.05 * M_PI;     // ω, eq. 21–22
  double radius_sq_base_m2 = 25.0;      // a, eq. 21
  double radius_sq_wave_m2 = 10.0;      // b, eq. 21 (needs b·√2 < a so that r stays real)
  double vertical_rate_m_s = 0.25;      // v_z, eq. 21 (sign: see above)
  double yaw_rate_rad_s = 0.05 * M_PI;  // ψ̇_d, eq. 22

  static SpiralParams from_config(const ConfigNode& config);
};

class SpiralReference : public TrajectoryReference {
 public:
  explicit SpiralReference(const SpiralParams& params);
  ReferencePoint at(double t) const override;

 private:
  SpiralParams params_;
};

}  // namespace rovsim
