// The paper's adaptive sliding-mode law (ASM, eq. 7–18) and the traditional SMC baseline,
// written in the NED frame (DESIGN.md §4) because ẋ₁ = x₂ (eq. 3) holds only when J(η) = I:
//
//   e = η − η_d (angles wrapped),  ė = J(η) ν − η̇_d,  s = ė + Λ e
//   ASM:  η̈_cmd = η̈_d − Λ ė − K1(s) ⊙ sat(s/ε) − R s − d̂,  K1_i = g_i / h(s_i),
//         h(s) = γ0 + (1 − γ0) e^(−α|s|)                               (eq. 8–10)
//         d̂̇ = σ s, with |d̂_i| <= d̂_max,i (projection) and held while the allocator
//         saturates in the direction that would grow it (anti-windup)  (eq. 18)
//   SMC:  η̈_cmd = η̈_d − Λ ė − K sgn(s) − R s      (constant K, no boundary layer, no d̂)
//   both: ν̇_cmd = J⁻¹ (η̈_cmd − J̇ ν),  τ = M̂ ν̇_cmd + Ĉ(ν)ν + D̂(ν)ν + ĝ(η)
//
// With J = I this is eq. (14). Hats are the controller's own nominal model. The gains act on
// accelerations: g, K, d̂ in m/s² (rad/s²), R in 1/s, Λ in 1/s, σ in 1/s², ε in m/s (rad/s).
#pragma once

#include "common/config.h"
#include "common/types.h"
#include "controller/trajectory_reference.h"
#include "plant/vehicle_model.h"

namespace rovsim {

enum class ControlLaw { kAsm, kSmc };

struct SlidingModeGains {
  Vector6d lambda = Vector6d::Constant(1.0);     // Λ [1/s], eq. 7
  Vector6d g = Vector6d::Constant(0.2);          // g_i [m/s², rad/s²], eq. 9
  Vector6d r = Vector6d::Constant(2.0);          // R_i [1/s], eq. 7
  double alpha = 2.0;                            // α, eq. 10 (Table 3)
  double gamma0 = 0.1;                           // γ0, eq. 10 (Table 3)
  Vector6d epsilon = Vector6d::Constant(0.05);   // ε boundary layer [m/s, rad/s], eq. 8
  Vector6d sigma = Vector6d::Constant(5.0);      // σ [1/s²], eq. 18
  Vector6d d_hat_max = Vector6d::Constant(2.0);  // projection bound on |d̂_i| [m/s², rad/s²]
  Vector6d smc_k = Vector6d::Constant(0.5);      // K of the traditional SMC [m/s², rad/s²]

  // Reads lambda, g, r, alpha, gamma0, epsilon, sigma, d_hat_max, smc_k (each optional).
  static SlidingModeGains from_config(const ConfigNode& config, const SlidingModeGains& defaults);
};

struct ControllerOutput {
  Vector6d tau = Vector6d::Zero();      // [N, N·m] body wrench to allocate
  Vector6d error = Vector6d::Zero();    // e
  Vector6d surface = Vector6d::Zero();  // s
  Vector6d d_hat = Vector6d::Zero();    // d̂ after this step's update
  Vector6d k1 = Vector6d::Zero();       // K1 (ASM) or K (SMC)
  bool adaptation_frozen = false;
};

// Eq. 8 with the boundary layer folded in: sat(s/ε) = sgn(s) if |s| > ε, s/ε otherwise.
double saturation(double s, double epsilon);
// Eq. 10: h(s) = γ0 + (1 − γ0) e^(−α|s|).
double reaching_shape(double s, double alpha, double gamma0);

class SlidingModeController {
 public:
  SlidingModeController(const VehicleModel& nominal_model, const SlidingModeGains& gains,
                        ControlLaw law);

  // One control step at state (η, ν) against the reference point, dt [s] since the last step
  // (integrates d̂). `allocator_saturated`: the last allocation could not meet the wrench.
  ControllerOutput compute(const Vector6d& eta, const Vector6d& nu, const ReferencePoint& ref,
                           double dt, bool allocator_saturated);

  ControlLaw law() const { return law_; }
  void set_law(ControlLaw law) { law_ = law; }
  const Vector6d& d_hat() const { return d_hat_; }
  void reset() { d_hat_.setZero(); }

 private:
  VehicleModel model_;
  SlidingModeGains gains_;
  ControlLaw law_;
  Vector6d d_hat_ = Vector6d::Zero();
};

}  // namespace rovsim
