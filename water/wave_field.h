// Linear (Airy) waves: a sum of regular components, and their kinematics at a point and time.
//
// Each component j of amplitude a, angular frequency ω, wave number k (the dispersion relation,
// dispersion.h), direction β (towards which it travels, from north to east) and phase φ, on water
// of depth h (Dean & Dalrymple 1991, ch. 3; DNV-RP-C205 §3.2), in NED with z_up = −z:
//
//   θ   = k (x cos β + y sin β) − ω t + φ
//   η   = a cos θ                                   elevation, up [m]
//   u_h = a ω F_h(z) cos θ   along (cos β, sin β)   horizontal orbital velocity
//   w   = a ω F_v(z) sin θ   up                     vertical orbital velocity
//   ∂u_h/∂t = a ω² F_h sin θ,   ∂w/∂t = −a ω² F_v cos θ
//   F_h = cosh(k (z_up + h)) / sinh(k h),   F_v = sinh(k (z_up + h)) / sinh(k h)
//       = (e^{k z_up} ± e^{−k (z_up + 2h)}) / (1 − e^{−2 k h})   (evaluated so; no overflow)
//   deep water (h = 0 here): F_h = F_v = e^{k z_up}
//
// The waves' field is summed over the components. Choices linear theory leaves to us:
// - Points above the mean surface (z_up > 0) take the kinematics at z_up = 0, points below the
//   bottom those at z_up = −h (no Wheeler stretching; the vehicle and the tether are below the
//   surface, and the error is of the order of the wave steepness).
// - The acceleration is the local ∂u/∂t: the convective term u·∇u is of second order in the
//   steepness and is left out, as linear theory does.
// - A ramp of length T_r from t0 multiplies the field by r(t) = ½ (1 − cos(π (t − t0) / T_r))
//   (0 before t0, 1 after t0 + T_r): a sea switched on does not start with a jump. The velocity
//   is r u and the acceleration r ∂u/∂t + ṙ u, its exact time derivative.
#pragma once

#include <vector>

#include "common/types.h"
#include "water/sea_state.h"

namespace rovsim {

struct WaveComponent {
  double amplitude_m = 0.0;        // a
  double omega_rad_s = 0.0;        // ω
  double wave_number_rad_m = 0.0;  // k
  double direction_rad = 0.0;      // β, towards which it travels, from north to east
  double phase_rad = 0.0;          // φ
};

struct WaveKinematics {
  double elevation_m = 0.0;                      // η at the point's (x, y), up
  Vector3d velocity_ned = Vector3d::Zero();      // [m/s] orbital velocity
  Vector3d acceleration_ned = Vector3d::Zero();  // [m/s²] ∂u/∂t
};

class WaveField {
 public:
  WaveField() = default;  // calm water
  // The waves of `sea` (components from jonswap.h for a JONSWAP sea, one for a regular wave).
  // Throws std::invalid_argument if sea.invalid_reason() is not empty.
  explicit WaveField(const SeaState& sea);
  // Given components on water of depth `depth_m` (0: deep), ramped in from start_time_s over
  // ramp_s.
  WaveField(std::vector<WaveComponent> components, double depth_m, double start_time_s = 0.0,
            double ramp_s = 0.0);

  bool calm() const { return terms_.empty(); }
  const std::vector<WaveComponent>& components() const { return components_; }
  const SeaState& sea() const { return sea_; }

  // At point p (NED) and time t [s]. Nothing allocates.
  WaveKinematics at(const Vector3d& p_ned, double t) const;
  // Elevation only, at (x, y).
  double elevation(double x, double y, double t) const;

 private:
  // Per component, what at() needs (precomputed once). With e = e^{k z_up} the depth factors
  // are F_h, F_v = (e ± image) / (1 − e^{−2kh}) and image = e^{−k (z_up + 2h)} = e^{−2kh} / e:
  // one exponential a point, the denominator folded into the scales (deep: image 0, scale 1).
  struct Term {
    double kx, ky, k, omega, phase;
    double amplitude;
    double velocity_scale;      // a ω / (1 − e^{−2kh})
    double acceleration_scale;  // a ω² / (1 − e^{−2kh})
    double cos_beta, sin_beta;
    double image_factor;  // e^{−2kh} on finite depth, 0 in deep water
  };
  void prepare();
  void ramp(double t, double& r, double& r_dot) const;

  SeaState sea_;
  std::vector<WaveComponent> components_;
  std::vector<Term> terms_;
  double depth_m_ = 0.0;
  double start_time_s_ = 0.0;
  double ramp_s_ = 0.0;
};

}  // namespace rovsim
