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

#include <cstdint>
#include <vector>

#include "common/types.h"
#include "water/sea_state.h"

namespace rovsim {

class WaveField;

struct WaveComponent {
  double amplitude_m = 0.0;        // a
  double omega_rad_s = 0.0;        // ω
  double wave_number_rad_m = 0.0;  // k
  double direction_rad = 0.0;      // β, towards which it travels, from north to east
  double phase_rad = 0.0;          // φ
};

// Each component's phase and depth factor at one point and time (WaveField::at keeps them), so
// that WaveField::near can give the kinematics at points and times close to it without a sine,
// a cosine or an exponential.
struct WaveReference {
  const WaveField* field = nullptr;  // whose components these are; null: none kept
  Vector3d point = Vector3d::Zero();
  double time = 0.0;
  double z_up = 0.0;  // the point's z_up, clamped as at() clamps it
  std::vector<double> cos_theta, sin_theta, attenuation;  // per component: cos θ, sin θ, e^{k z_up}
};

// A point's spatial phases α = k_x x + k_y y and depth factors e^{k z_up} (kept by the anchored
// WaveField::at), so that the waves at points within reach of it, at any time, cost no sine,
// cosine or exponential of their own.
struct WaveAnchor {
  std::uint64_t field_id = 0;  // WaveField::id() of whose components these are; 0: none
  Vector3d point = Vector3d::Zero();
  double z_up = 0.0;
  std::vector<double> cos_alpha, sin_alpha, attenuation;
};

// Each component's time phase ψ = φ − ω t at one time (WaveField::clock).
struct WaveClock {
  std::uint64_t field_id = 0;
  double time = 0.0;
  std::vector<double> cos_psi, sin_psi;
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

  // At point p (NED) and time t [s]. Nothing allocates. With `keep`, also each component's
  // phase and depth factor there (its vectors sized to the components the first time).
  WaveKinematics at(const Vector3d& p_ned, double t, WaveReference* keep = nullptr) const;
  // The same at a point and time near where `reference` was kept (an RK4 stage of the same
  // step), from the addition theorems: with δ = k_x Δx + k_y Δy − ω Δt and Δz_up from the
  // reference,
  //   cos θ = cos θ₀ cos δ − sin θ₀ sin δ,   sin θ = sin θ₀ cos δ + cos θ₀ sin δ,
  //   e^{k z_up} = e^{k z_up,0} e^{k Δz_up},
  // where cos δ, sin δ and e^{k Δz_up} are their Taylor series, for |δ|, |k Δz_up| ≤ 0.2
  // summed to below 2e-19 of the result (far under the rounding of θ itself, ~1e-14 at θ ~ 100).
  // Farther (or a reference of another field), at() itself.
  WaveKinematics near(const WaveReference& reference, const Vector3d& p_ned, double t) const;
  // Each component's time phase at t, for the anchored at() (its vectors sized the first time).
  void clock(double t, WaveClock& out) const;
  // At p and the clock's time from p's anchor, with θ = α + ψ:
  //   cos θ = cos α cos ψ − sin α sin ψ,   sin θ = sin α cos ψ + cos α sin ψ,
  // α and e^{k z_up} from the anchor as near() takes them from its reference. The anchor is
  // laid again at p first (exactly, as at()) when p is beyond its reach or it is of another
  // field. Equal to at() to rounding; for many points that move little between calls (the
  // tether's nodes), a sine and cosine per component a call instead of per point.
  WaveKinematics at(const Vector3d& p_ned, const WaveClock& clock, WaveAnchor& anchor) const;
  // Identifies the components: equal for copies, different for any other field built.
  std::uint64_t id() const { return id_; }
  // Elevation only, at (x, y).
  double elevation(double x, double y, double t) const;

 private:
  // Per component, what at() needs (precomputed once), one array each (the loops over the
  // components vectorise). With e = e^{k z_up} the depth factors are
  // F_h, F_v = (e ± image) / (1 − e^{−2kh}) and image = e^{−k (z_up + 2h)} = e^{−2kh} / e: one
  // exponential a point, the denominator folded into the scales (deep: image 0, scale 1).
  struct Terms {
    std::vector<double> kx, ky, k, omega, phase;
    std::vector<double> amplitude;
    std::vector<double> velocity_scale;      // a ω / (1 − e^{−2kh})
    std::vector<double> acceleration_scale;  // a ω² / (1 − e^{−2kh})
    std::vector<double> cos_beta, sin_beta;
    std::vector<double> image_factor;  // e^{−2kh} on finite depth, 0 in deep water
    std::size_t size() const { return k.size(); }
    bool empty() const { return k.empty(); }
  };
  // The components' sums before the ramp.
  struct Sums {
    double eta = 0.0, uh_n = 0.0, uh_e = 0.0, w = 0.0, ah_n = 0.0, ah_e = 0.0, aw = 0.0;
    WaveKinematics ramped(double r, double r_dot) const;
  };
  // Components [first, first + count) (count ≤ kChunk) added to the sums in their order, from
  // their cos θ, sin θ and e^{k z_up}.
  static constexpr std::size_t kChunk = 64;
  void add(std::size_t first, std::size_t count, const double* cos_t, const double* sin_t,
           const double* e, Sums& sums) const;
  void prepare();
  void ramp(double t, double& r, double& r_dot) const;
  // z_up as at() takes it: at most the surface, at least the bottom.
  double clamped_z_up(const Vector3d& p) const;
  void lay_anchor(const Vector3d& p, double z_up, WaveAnchor& anchor) const;

  SeaState sea_;
  std::vector<WaveComponent> components_;
  Terms terms_;
  double depth_m_ = 0.0;
  double start_time_s_ = 0.0;
  double ramp_s_ = 0.0;
  std::uint64_t id_ = 0;  // 0: calm
};

}  // namespace rovsim
