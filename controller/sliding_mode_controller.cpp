#include "controller/sliding_mode_controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/frames.h"

namespace rovsim {

namespace {

// Attitude errors are angles: wrap them so that ψ = π − δ and ψ_d = −π + δ differ by 2δ.
Vector6d pose_error(const Vector6d& eta, const Vector6d& eta_d) {
  Vector6d e = eta - eta_d;
  for (int i = 3; i < 6; ++i) e[i] = wrap_angle(e[i]);
  return e;
}

double sign(double x) {
  return (x > 0.0) - (x < 0.0);
}

}  // namespace

SlidingModeGains SlidingModeGains::from_config(const ConfigNode& config,
                                               const SlidingModeGains& defaults) {
  SlidingModeGains g = defaults;
  g.lambda = config.get_non_negative("lambda", g.lambda);
  g.g = config.get_non_negative("g", g.g);
  g.r = config.get_non_negative("r", g.r);
  g.alpha = config.get_positive("alpha", g.alpha);
  g.gamma0 = config.get_in_range("gamma0", g.gamma0, 0.0, 1.0);
  if (g.gamma0 == 0.0) config.fail("gamma0", "must be > 0 (K1 = g / h(s) needs h > 0)");
  g.epsilon = config.get_non_negative("epsilon", g.epsilon);
  for (int i = 0; i < kDof; ++i) {
    if (!(g.epsilon[i] > 0.0)) config.fail("epsilon", "every element must be > 0");
  }
  g.sigma = config.get_non_negative("sigma", g.sigma);
  g.d_hat_max = config.get_non_negative("d_hat_max", g.d_hat_max);
  g.smc_k = config.get_non_negative("smc_k", g.smc_k);
  return g;
}

double saturation(double s, double epsilon) {
  if (std::abs(s) > epsilon) return sign(s);
  return s / epsilon;
}

double reaching_shape(double s, double alpha, double gamma0) {
  return gamma0 + (1.0 - gamma0) * std::exp(-alpha * std::abs(s));
}

SlidingModeController::SlidingModeController(const VehicleModel& nominal_model,
                                             const SlidingModeGains& gains, ControlLaw law)
    : model_(nominal_model), gains_(gains), law_(law) {
  if (!(gains.gamma0 > 0.0 && gains.gamma0 <= 1.0)) {
    throw std::invalid_argument("SlidingModeController: gamma0 must be in (0, 1]");
  }
  for (int i = 0; i < kDof; ++i) {
    if (!(gains.epsilon[i] > 0.0)) {
      throw std::invalid_argument("SlidingModeController: epsilon must be > 0");
    }
  }
}

ControllerOutput SlidingModeController::compute(const Vector6d& eta, const Vector6d& nu,
                                                const ReferencePoint& ref, double dt,
                                                bool allocator_saturated) {
  ControllerOutput out;
  const Matrix6d j = kinematic_jacobian(eta);
  out.error = pose_error(eta, ref.eta);
  const Vector6d error_dot = j * nu - ref.eta_dot;
  out.surface = error_dot + gains_.lambda.cwiseProduct(out.error);

  Vector6d reaching;  // K1 sat(s/ε) + R s, or K sgn(s) + R s
  for (int i = 0; i < kDof; ++i) {
    const double s = out.surface[i];
    if (law_ == ControlLaw::kAsm) {
      out.k1[i] = gains_.g[i] / reaching_shape(s, gains_.alpha, gains_.gamma0);
      reaching[i] = out.k1[i] * saturation(s, gains_.epsilon[i]) + gains_.r[i] * s;
    } else {
      out.k1[i] = gains_.smc_k[i];
      reaching[i] = out.k1[i] * sign(s) + gains_.r[i] * s;
    }
  }

  if (law_ == ControlLaw::kAsm) {
    for (int i = 0; i < kDof; ++i) {
      const double increment = gains_.sigma[i] * out.surface[i] * dt;
      // Anti-windup: while the thrusters cannot deliver, do not grow |d̂| further.
      const bool grows = increment * d_hat_[i] > 0.0 || d_hat_[i] == 0.0;
      if (allocator_saturated && grows) {
        out.adaptation_frozen = true;
        continue;
      }
      d_hat_[i] = std::clamp(d_hat_[i] + increment, -gains_.d_hat_max[i], gains_.d_hat_max[i]);
    }
  }
  out.d_hat = d_hat_;

  const Vector6d eta_ddot_cmd =
      ref.eta_ddot - gains_.lambda.cwiseProduct(error_dot) - reaching - d_hat_;
  const Vector6d nu_dot_cmd = kinematic_jacobian_inverse(eta) *
                              (eta_ddot_cmd - kinematic_jacobian_derivative(eta, nu) * nu);
  const Matrix3d rotation = rotation_from_euler(eta.tail<3>());
  // The controller does not know the current: its model sees ν_r = ν.
  out.tau = model_.mass_matrix() * nu_dot_cmd + model_.passive_forces(nu, nu, rotation);
  return out;
}

}  // namespace rovsim
