// Frame math for the NED world frame and the body frame (x forward, y starboard, z down).
// Euler angles are Θ = (φ, θ, ψ), zyx convention: R = Rz(ψ) Ry(θ) Rx(φ) (Fossen 2011, eq. 2.18).
#pragma once

#include "common/types.h"

namespace rovsim {

// Wraps an angle to (−π, π].
double wrap_angle(double angle);

// Skew-symmetric matrix S(a) such that S(a) b = a × b.
Matrix3d skew(const Vector3d& a);

// Body-to-NED rotation R(Θ). This is the standard matrix; note that the paper's eq. (1) prints
// the ẏ row with two sign errors (DESIGN.md §2).
Matrix3d rotation_from_euler(const Vector3d& euler);

// Euler-rate transform T(Θ): Θ̇ = T(Θ) ω. Singular at θ = ±90°.
Matrix3d euler_rate_transform(const Vector3d& euler);

// T(Θ)⁻¹, so that ω = T⁻¹ Θ̇ (no singularity).
Matrix3d euler_rate_transform_inverse(const Vector3d& euler);

// dT/dt for Euler rates Θ̇.
Matrix3d euler_rate_transform_derivative(const Vector3d& euler, const Vector3d& euler_rate);

// J(η) = diag(R(Θ), T(Θ)): η̇ = J(η) ν. Only the attitude part of η (elements 3..5) is read.
Matrix6d kinematic_jacobian(const Vector6d& eta);

// J(η)⁻¹ = diag(Rᵀ, T⁻¹).
Matrix6d kinematic_jacobian_inverse(const Vector6d& eta);

// dJ/dt evaluated at η with body velocity ν.
Matrix6d kinematic_jacobian_derivative(const Vector6d& eta, const Vector6d& nu);

// Unit quaternion (body to NED) from Euler angles and back.
Eigen::Quaterniond quaternion_from_euler(const Vector3d& euler);
Vector3d euler_from_quaternion(const Eigen::Quaterniond& q);

}  // namespace rovsim
