// Tests of common/frames.h: rotation, Euler-rate transform, J and J̇, angle wrapping, quaternions.
#include "common/frames.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace rovsim {
namespace {

constexpr double kMatrixTol = 1e-12;           // round-off on products of a few unit-size terms
constexpr double kFiniteDifferenceTol = 1e-7;  // central difference, h = 1e-5: O(h²) + O(ε/h)
constexpr int kRandomSamples = 200;

// Random Euler angles with |θ| ≤ 1.4 rad, away from the T(Θ) singularity at ±π/2.
Vector3d random_euler(std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::uniform_real_distribution<double> pitch(-1.4, 1.4);
  return Vector3d(angle(rng), pitch(rng), angle(rng));
}

Vector6d random_vector6(std::mt19937& rng) {
  std::uniform_real_distribution<double> value(-2.0, 2.0);
  Vector6d v;
  for (int i = 0; i < 6; ++i) v[i] = value(rng);
  return v;
}

// Proves R(Θ) is a proper rotation: RᵀR = I and det R = +1, for random angles.
TEST(FramesTest, RotationIsOrthonormalWithUnitDeterminant) {
  std::mt19937 rng(1);
  for (int k = 0; k < kRandomSamples; ++k) {
    const Matrix3d r = rotation_from_euler(random_euler(rng));
    EXPECT_TRUE((r.transpose() * r).isApprox(Matrix3d::Identity(), kMatrixTol));
    EXPECT_NEAR(r.determinant(), 1.0, kMatrixTol);
  }
}

// Proves R(Θ) ν₁ gives the standard (corrected) eq. 1 rows, written out element by element,
// including ẏ = u sψcθ + v(sψsθsφ + cψcφ) + w(sψsθcφ − cψsφ) (the paper prints two wrong signs).
TEST(FramesTest, RotationMatchesCorrectedEquationOne) {
  std::mt19937 rng(2);
  for (int k = 0; k < kRandomSamples; ++k) {
    const Vector3d euler = random_euler(rng);
    const Vector3d nu1 = random_vector6(rng).head<3>();
    const double u = nu1.x(), v = nu1.y(), w = nu1.z();
    const double sphi = std::sin(euler.x()), cphi = std::cos(euler.x());
    const double sth = std::sin(euler.y()), cth = std::cos(euler.y());
    const double spsi = std::sin(euler.z()), cpsi = std::cos(euler.z());
    const double x_dot = u * cpsi * cth + v * (cpsi * sth * sphi - spsi * cphi) +
                         w * (cpsi * sth * cphi + spsi * sphi);
    const double y_dot = u * spsi * cth + v * (spsi * sth * sphi + cpsi * cphi) +
                         w * (spsi * sth * cphi - cpsi * sphi);
    const double z_dot = -u * sth + v * cth * sphi + w * cth * cphi;
    const Vector3d p_dot = rotation_from_euler(euler) * nu1;
    EXPECT_NEAR(p_dot.x(), x_dot, kMatrixTol);
    EXPECT_NEAR(p_dot.y(), y_dot, kMatrixTol);
    EXPECT_NEAR(p_dot.z(), z_dot, kMatrixTol);
  }
}

// Proves the zyx convention with a case worked by hand: yaw of +90° turns body x (forward) to
// NED y (east), so a surge of 1 m/s moves the vehicle east.
TEST(FramesTest, YawNinetyDegreesPointsForwardEast) {
  const Vector3d p_dot = rotation_from_euler(Vector3d(0.0, 0.0, M_PI / 2)) * Vector3d::UnitX();
  EXPECT_TRUE(p_dot.isApprox(Vector3d::UnitY(), kMatrixTol)) << p_dot.transpose();
}

// Proves T(Θ) T(Θ)⁻¹ = I and that J⁻¹ inverts J, for random angles away from θ = ±90°.
TEST(FramesTest, EulerRateTransformTimesInverseIsIdentity) {
  std::mt19937 rng(3);
  for (int k = 0; k < kRandomSamples; ++k) {
    const Vector3d euler = random_euler(rng);
    const Matrix3d product = euler_rate_transform(euler) * euler_rate_transform_inverse(euler);
    EXPECT_TRUE(product.isApprox(Matrix3d::Identity(), 1e-10)) << product;  // 1/cθ up to 6
    Vector6d eta;
    eta << 1.0, 2.0, 3.0, euler;
    const Matrix6d j_product = kinematic_jacobian(eta) * kinematic_jacobian_inverse(eta);
    EXPECT_TRUE(j_product.isApprox(Matrix6d::Identity(), 1e-10)) << j_product;
  }
}

// Proves skew(a) b = a × b.
TEST(FramesTest, SkewMatrixIsCrossProduct) {
  const Vector3d a(1.0, -2.0, 0.5), b(0.3, 4.0, -1.0);
  EXPECT_TRUE((skew(a) * b).isApprox(a.cross(b), kMatrixTol));
  EXPECT_TRUE((skew(a) + skew(a).transpose()).isZero(kMatrixTol));
}

// Proves kinematic_jacobian_derivative(η, ν) is dJ/dt along a trajectory η̇ = J(η) ν: it matches a
// central difference (J(η(t+h)) − J(η(t−h))) / 2h, with η(t±h) = η ± h J(η) ν to first order,
// which is all a first derivative needs.
TEST(FramesTest, JacobianDerivativeMatchesFiniteDifference) {
  std::mt19937 rng(4);
  constexpr double kStep = 1e-5;  // [s]
  for (int k = 0; k < kRandomSamples; ++k) {
    Vector6d eta;
    eta << random_vector6(rng).head<3>(), random_euler(rng);
    const Vector6d nu = random_vector6(rng);
    const Vector6d eta_dot = kinematic_jacobian(eta) * nu;
    const Matrix6d numeric =
        (kinematic_jacobian(eta + kStep * eta_dot) - kinematic_jacobian(eta - kStep * eta_dot)) /
        (2.0 * kStep);
    const Matrix6d analytic = kinematic_jacobian_derivative(eta, nu);
    // |θ| ≤ 1.4 makes 1/cos²θ up to ~35 and its derivative larger: compare relative to scale.
    EXPECT_LE((numeric - analytic).norm(), kFiniteDifferenceTol * (1.0 + analytic.norm()))
        << "eta = " << eta.transpose() << "\nnu = " << nu.transpose();
  }
}

// Proves J̇ along a trajectory whose ν changes too: J̇ depends only on η and ν at the instant.
// Trajectory: Θ(t) = Θ₀ + a t + b t²; ν₂ = T(Θ)⁻¹ Θ̇ recovers the body rates at t = t₀.
TEST(FramesTest, JacobianDerivativeAlongCurvedTrajectory) {
  const Vector3d theta0(0.2, -0.4, 1.0), a(0.3, 0.1, -0.5), b(-0.2, 0.4, 0.3);
  constexpr double kStep = 1e-5;  // [s]
  auto eta_at = [&](double t) {
    Vector6d eta;
    eta << 0.0, 0.0, 0.0, theta0 + a * t + b * t * t;
    return eta;
  };
  for (double t : {0.0, 0.5, 1.3}) {
    const Vector6d eta = eta_at(t);
    const Vector3d euler_rate = a + 2.0 * b * t;
    Vector6d nu;
    nu << 0.7, -0.2, 0.4, euler_rate_transform_inverse(eta.tail<3>()) * euler_rate;
    const Matrix6d numeric =
        (kinematic_jacobian(eta_at(t + kStep)) - kinematic_jacobian(eta_at(t - kStep))) /
        (2.0 * kStep);
    EXPECT_LE((numeric - kinematic_jacobian_derivative(eta, nu)).norm(), kFiniteDifferenceTol)
        << "t = " << t;
  }
}

// Proves wrap_angle maps onto (−π, π]: π + 0.1 → −π + 0.1, −π → π, π stays, multiples of 2π vanish.
TEST(FramesTest, WrapAngleWrapsAcrossPi) {
  constexpr double kTol = 1e-12;
  EXPECT_NEAR(wrap_angle(M_PI + 0.1), -M_PI + 0.1, kTol);
  EXPECT_NEAR(wrap_angle(-M_PI - 0.1), M_PI - 0.1, kTol);
  EXPECT_DOUBLE_EQ(wrap_angle(-M_PI), M_PI);
  EXPECT_DOUBLE_EQ(wrap_angle(M_PI), M_PI);
  EXPECT_NEAR(wrap_angle(0.3 + 6.0 * M_PI), 0.3, kTol);
  EXPECT_NEAR(wrap_angle(-0.3 - 4.0 * M_PI), -0.3, kTol);
  EXPECT_DOUBLE_EQ(wrap_angle(0.0), 0.0);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> any(-50.0, 50.0);
  for (int k = 0; k < kRandomSamples; ++k) {
    const double angle = any(rng);
    const double wrapped = wrap_angle(angle);
    EXPECT_GT(wrapped, -M_PI);
    EXPECT_LE(wrapped, M_PI);
    // Same direction: the difference is a whole number of turns.
    const double turns = (angle - wrapped) / (2.0 * M_PI);
    EXPECT_NEAR(turns, std::round(turns), 1e-9);
  }
}

// Proves Euler → quaternion → Euler returns the angles (|θ| < π/2) and that the quaternion's
// rotation matrix is R(Θ).
TEST(FramesTest, QuaternionEulerRoundTrip) {
  std::mt19937 rng(6);
  for (int k = 0; k < kRandomSamples; ++k) {
    const Vector3d euler = random_euler(rng);
    const Eigen::Quaterniond q = quaternion_from_euler(euler);
    EXPECT_NEAR(q.norm(), 1.0, kMatrixTol);
    EXPECT_TRUE(q.toRotationMatrix().isApprox(rotation_from_euler(euler), kMatrixTol));
    const Vector3d back = euler_from_quaternion(q);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(wrap_angle(back[i] - euler[i]), 0.0, 1e-9) << "angle " << i;
    }
  }
}

// Proves euler_from_quaternion accepts a non-unit quaternion (it normalises) and −q ≡ q.
TEST(FramesTest, EulerFromQuaternionIgnoresScaleAndSign) {
  const Vector3d euler(0.3, -0.2, 2.5);
  const Eigen::Quaterniond q = quaternion_from_euler(euler);
  Eigen::Quaterniond scaled;
  scaled.coeffs() = -3.0 * q.coeffs();
  EXPECT_TRUE(euler_from_quaternion(scaled).isApprox(euler, 1e-12));
}

}  // namespace
}  // namespace rovsim
