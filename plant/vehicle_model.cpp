#include "plant/vehicle_model.h"

#include "common/frames.h"

namespace rovsim {

VehicleParams VehicleParams::from_config(const ConfigNode& config) {
  VehicleParams p;
  p.mass = config.get_positive("mass_kg", p.mass);
  p.inertia = config.get("inertia_kg_m2", p.inertia);
  for (int i = 0; i < 3; ++i) {
    if (!(p.inertia[i] > 0.0)) config.fail("inertia_kg_m2", "every element must be > 0");
  }
  p.added_mass = config.get("added_mass", p.added_mass);
  p.linear_damping = config.get("linear_damping", p.linear_damping);
  p.quadratic_damping = config.get("quadratic_damping", p.quadratic_damping);
  for (int i = 0; i < kDof; ++i) {
    // Fossen's sign convention: hydrodynamic derivatives are <= 0 (they oppose the motion).
    if (p.added_mass[i] > 0.0) config.fail("added_mass", "every element must be <= 0");
    if (p.linear_damping[i] > 0.0) config.fail("linear_damping", "every element must be <= 0");
    if (p.quadratic_damping[i] > 0.0) {
      config.fail("quadratic_damping", "every element must be <= 0");
    }
  }
  p.weight = config.get_positive("weight_n", p.weight);
  p.buoyancy = config.get_non_negative("buoyancy_n", p.buoyancy);
  p.center_of_buoyancy = config.get("center_of_buoyancy_m", p.center_of_buoyancy);
  return p;
}

VehicleModel::VehicleModel(const VehicleParams& params) : params_(params) {
  Vector6d rigid_body;
  rigid_body << params.mass, params.mass, params.mass, params.inertia;
  mass_ = (rigid_body - params.added_mass).asDiagonal();
  mass_inverse_ = mass_.inverse();
}

Matrix6d VehicleModel::coriolis_rigid_body(const Vector6d& nu) const {
  // CG at the origin: C_RB = [0, −m S(ν1); −m S(ν1), −S(I_g ν2)].
  const Vector3d nu1 = nu.head<3>();
  const Vector3d i_nu2 = params_.inertia.cwiseProduct(nu.tail<3>());
  Matrix6d c = Matrix6d::Zero();
  c.topRightCorner<3, 3>() = -params_.mass * skew(nu1);
  c.bottomLeftCorner<3, 3>() = -params_.mass * skew(nu1);
  c.bottomRightCorner<3, 3>() = -skew(i_nu2);
  return c;
}

Matrix6d VehicleModel::coriolis_added_mass(const Vector6d& nu_r) const {
  // Diagonal M_A: C_A = [0, −S(A11 ν1); −S(A11 ν1), −S(A22 ν2)].
  const Vector6d a_nu = -params_.added_mass.cwiseProduct(nu_r);
  Matrix6d c = Matrix6d::Zero();
  c.topRightCorner<3, 3>() = -skew(a_nu.head<3>());
  c.bottomLeftCorner<3, 3>() = -skew(a_nu.head<3>());
  c.bottomRightCorner<3, 3>() = -skew(a_nu.tail<3>());
  return c;
}

Matrix6d VehicleModel::damping(const Vector6d& nu_r) const {
  const Vector6d d =
      -params_.linear_damping - params_.quadratic_damping.cwiseProduct(nu_r.cwiseAbs());
  return d.asDiagonal();
}

Vector6d VehicleModel::restoring(const Matrix3d& rotation) const {
  // Weight acts at the CG, buoyancy at r_b; both are vertical in NED.
  const Vector3d weight_body = rotation.transpose() * Vector3d(0.0, 0.0, params_.weight);
  const Vector3d buoyancy_body = rotation.transpose() * Vector3d(0.0, 0.0, -params_.buoyancy);
  Vector6d g;
  g.head<3>() = -(weight_body + buoyancy_body);
  g.tail<3>() = -params_.center_of_buoyancy.cross(buoyancy_body);
  return g;
}

Vector6d VehicleModel::passive_forces(const Vector6d& nu, const Vector6d& nu_r,
                                      const Matrix3d& rotation) const {
  return coriolis_rigid_body(nu) * nu + coriolis_added_mass(nu_r) * nu_r + damping(nu_r) * nu_r +
         restoring(rotation);
}

Vector6d VehicleModel::acceleration(const Vector6d& nu, const Vector6d& nu_r,
                                    const Matrix3d& rotation, const Vector6d& tau) const {
  return mass_inverse_ * (tau - passive_forces(nu, nu_r, rotation));
}

}  // namespace rovsim
