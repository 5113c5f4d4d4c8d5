// Fossen's 6-DOF model of the paper's ROV (eq. 2, Tables 1–2, DESIGN.md §2):
//
//   M ν̇ + C_RB(ν) ν + C_A(ν_r) ν_r + D(ν_r) ν_r + g(η) = τ,     ν_r = ν − ν_c
//
// Body frame at the centre of gravity (x forward, y starboard, z down). The plant integrates it;
// the controller evaluates the same class with its own (nominal, possibly wrong) parameters.
#pragma once

#include "common/config.h"
#include "common/types.h"

namespace rovsim {

struct VehicleParams {
  double mass = 2500.0;                     // m [kg], Table 1
  Vector3d inertia{440.0, 1300.0, 1250.0};  // Ix, Iy, Iz [kg·m²] about the CG, Table 1
  // Added mass X_u̇ Y_v̇ Z_ẇ K_ṗ M_q̇ N_ṙ [kg, kg·m²], Table 2 (negative, as printed).
  Vector6d added_mass = (Vector6d() << -1636, -2140, -3000, -9810, -19620, -7848).finished();
  // Linear damping X_u Y_v Z_w K_p M_q N_r [N·s/m, N·m·s/rad], Table 2.
  Vector6d linear_damping = (Vector6d() << -3610, -4660, -11772, -1664, -1947, -1524).finished();
  // Quadratic damping X_|u|u … N_|r|r [N·s²/m², N·m·s²/rad²], Table 2.
  Vector6d quadratic_damping = (Vector6d() << -952, -1364, -3561, -890, -1876, -773).finished();
  double weight = 24574.0;    // W [N], Table 1
  double buoyancy = 24525.0;  // B [N], Table 1
  // Centre of buoyancy in body axes [m]: Z_B = 0.5 m above the CG (z is down), Table 1.
  Vector3d center_of_buoyancy{0.0, 0.0, -0.5};

  // Reads the keys of config/vehicle.yaml; a missing key keeps the paper's value.
  static VehicleParams from_config(const ConfigNode& config);
};

class VehicleModel {
 public:
  explicit VehicleModel(const VehicleParams& params);

  const VehicleParams& params() const { return params_; }
  // M = M_RB + M_A (constant, positive definite).
  const Matrix6d& mass_matrix() const { return mass_; }
  const Matrix6d& mass_matrix_inverse() const { return mass_inverse_; }

  // Skew-symmetric Coriolis–centripetal matrices (Fossen 2011, eq. 3.60 and 6.43).
  Matrix6d coriolis_rigid_body(const Vector6d& nu) const;
  Matrix6d coriolis_added_mass(const Vector6d& nu_r) const;
  // D(ν_r) = −diag(X_u, …) − diag(X_|u|u |u_r|, …).
  Matrix6d damping(const Vector6d& nu_r) const;
  // g(η) from weight and buoyancy (Fossen 2011, eq. 4.5), with R the body-to-NED rotation.
  Vector6d restoring(const Matrix3d& rotation) const;

  // n = C_RB(ν)ν + C_A(ν_r)ν_r + D(ν_r)ν_r + g(η): everything in eq. 2 except M ν̇ and τ.
  Vector6d passive_forces(const Vector6d& nu, const Vector6d& nu_r, const Matrix3d& rotation) const;
  // ν̇ = M⁻¹ (τ − n).
  Vector6d acceleration(const Vector6d& nu, const Vector6d& nu_r, const Matrix3d& rotation,
                        const Vector6d& tau) const;

 private:
  VehicleParams params_;
  Matrix6d mass_;
  Matrix6d mass_inverse_;
};

}  // namespace rovsim
