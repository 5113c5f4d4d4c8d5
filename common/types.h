// Fixed-size Eigen types shared by every library: nothing here allocates.
#pragma once

#include <Eigen/Dense>

namespace rovsim {

constexpr int kDof = 6;            // x y z φ θ ψ / u v w p q r
constexpr int kThrusterCount = 8;  // the paper's vehicle has eight thrusters

using Vector3d = Eigen::Vector3d;
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix3d = Eigen::Matrix3d;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
using ThrustVector = Eigen::Matrix<double, kThrusterCount, 1>;            // [N] per thruster
using ConfigurationMatrix = Eigen::Matrix<double, kDof, kThrusterCount>;  // τ = B f

}  // namespace rovsim
