// Tests of controller/sliding_mode_controller.h: eq. 8–10, the NED form of the ASM law (DESIGN.md
// §4), the d̂ adaptation with its bound and anti-windup, the SMC baseline and the bumpless switch.
//
// The expected wrenches come from a reference written here from DESIGN.md §2 and §4 and Fossen
// (2011), sharing no code with the library: R(Θ) as a product of elementary rotations, T(Θ) by
// inverting ω = φ̇ e_x + Rx(φ)ᵀ θ̇ e_y + (Ry(θ) Rx(φ))ᵀ ψ̇ e_z, J̇ν by a central difference of that
// J along η̇ = Jν, Coriolis terms in their Newton–Euler cross-product form, g(η) in Fossen's closed
// form (eq. 4.6), and the angle wrap by atan2.
#include "controller/sliding_mode_controller.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "common/frames.h"

namespace rovsim {
namespace {

constexpr double kTol = 1e-9;
// [N, N·m] the reference's J̇ν is a central difference (step 1e-6 s): its O(h²) and round-off
// errors, times M ≈ 1e4 kg, stay below 1e-5 N; the library's wrench is exact to round-off.
constexpr double kReferenceWrenchTol = 1e-5;

// --- Independent reference of the law ---

Matrix3d elementary_rotation(int axis, double angle) {
  return Eigen::AngleAxisd(angle, Vector3d::Unit(axis)).toRotationMatrix();
}

// J(η) = diag(R, T): R = Rz(ψ) Ry(θ) Rx(φ); T from ω = T⁻¹ Θ̇ built column by column.
Matrix6d reference_jacobian(const Vector6d& eta) {
  const double phi = eta[3], theta = eta[4], psi = eta[5];
  const Matrix3d rx = elementary_rotation(0, phi), ry = elementary_rotation(1, theta);
  Matrix3d rates_to_omega;  // body rates from Euler rates
  rates_to_omega.col(0) = Vector3d::UnitX();
  rates_to_omega.col(1) = rx.transpose() * Vector3d::UnitY();
  rates_to_omega.col(2) = (ry * rx).transpose() * Vector3d::UnitZ();
  Matrix6d j = Matrix6d::Zero();
  j.topLeftCorner<3, 3>() = elementary_rotation(2, psi) * ry * rx;
  j.bottomRightCorner<3, 3>() = rates_to_omega.inverse();
  return j;
}

// J̇ ν by a central difference of J along the motion η̇ = J(η) ν.
Vector6d reference_jacobian_rate_times(const Vector6d& eta, const Vector6d& nu) {
  constexpr double kH = 1e-6;  // [s]
  const Vector6d eta_dot = reference_jacobian(eta) * nu;
  return (reference_jacobian(eta + kH * eta_dot) - reference_jacobian(eta - kH * eta_dot)) * nu /
         (2.0 * kH);
}

// C_RB(ν)ν + C_A(ν)ν + D(ν)ν + g(η) with diagonal M_A (the controller sees ν_r = ν):
// rigid body (CG at the origin) m ω × v and ω × I ω; added mass A = −diag(X_u̇, …) gives
// ω × A₁v on the force and v × A₁v + ω × A₂ω on the moment; g is Fossen's eq. 4.6 with r_g = 0,
// r_b = (0, 0, z_b): (W−B) sθ, −(W−B) cθ sφ, −(W−B) cθ cφ, −z_b B cθ sφ, −z_b B sθ, 0.
Vector6d reference_passive_forces(const VehicleParams& p, const Vector6d& eta, const Vector6d& nu) {
  const Vector3d v = nu.head<3>(), w = nu.tail<3>();
  const Vector3d added_linear = -p.added_mass.head<3>().cwiseProduct(v);
  const Vector3d added_angular = -p.added_mass.tail<3>().cwiseProduct(w);
  Vector6d n;
  n.head<3>() = p.mass * w.cross(v) + w.cross(added_linear);
  n.tail<3>() = w.cross(p.inertia.cwiseProduct(w)) + v.cross(added_linear) + w.cross(added_angular);
  for (int i = 0; i < kDof; ++i) {
    n[i] += (-p.linear_damping[i] - p.quadratic_damping[i] * std::abs(nu[i])) * nu[i];
  }
  const double phi = eta[3], theta = eta[4];
  const double heavy = p.weight - p.buoyancy, z_b = p.center_of_buoyancy.z();
  Vector6d g;
  g << heavy * std::sin(theta), -heavy * std::cos(theta) * std::sin(phi),
      -heavy * std::cos(theta) * std::cos(phi), -z_b * p.buoyancy * std::cos(theta) * std::sin(phi),
      -z_b * p.buoyancy * std::sin(theta), 0.0;
  return n + g;
}

// M̂ = diag(m, m, m, I) − diag(X_u̇, …).
Matrix6d reference_mass(const VehicleParams& p) {
  Vector6d diagonal;
  diagonal << p.mass, p.mass, p.mass, p.inertia;
  return Vector6d(diagonal - p.added_mass).asDiagonal();
}

// One ASM step of DESIGN.md §4 (no transfer, allocator not saturated): updates d_hat by σ s dt
// (clamped to ±d̂_max) before the wrench uses it, as ControllerOutput::d_hat documents.
struct ReferenceStep {
  Vector6d error, surface, tau;
};
ReferenceStep reference_asm_step(const VehicleParams& p, const SlidingModeGains& gains,
                                 const Vector6d& eta, const Vector6d& nu, const ReferencePoint& ref,
                                 double dt, Vector6d& d_hat) {
  ReferenceStep out;
  out.error = eta - ref.eta;
  for (int i = 3; i < 6; ++i)
    out.error[i] = std::atan2(std::sin(out.error[i]), std::cos(out.error[i]));
  const Matrix6d j = reference_jacobian(eta);
  const Vector6d error_dot = j * nu - ref.eta_dot;
  out.surface = error_dot + gains.lambda.cwiseProduct(out.error);
  Vector6d eta_ddot_cmd;
  for (int i = 0; i < kDof; ++i) {
    const double s = out.surface[i];
    const double h = gains.gamma0 + (1.0 - gains.gamma0) * std::exp(-gains.alpha * std::abs(s));
    const double sat = std::abs(s) > gains.epsilon[i] ? (s > 0 ? 1.0 : -1.0) : s / gains.epsilon[i];
    d_hat[i] = std::min(gains.d_hat_max[i],
                        std::max(-gains.d_hat_max[i], d_hat[i] + gains.sigma[i] * s * dt));
    eta_ddot_cmd[i] = ref.eta_ddot[i] - gains.lambda[i] * error_dot[i] - gains.g[i] / h * sat -
                      gains.r[i] * s - d_hat[i];
  }
  const Vector6d nu_dot_cmd =
      j.partialPivLu().solve(eta_ddot_cmd - reference_jacobian_rate_times(eta, nu));
  out.tau = reference_mass(p) * nu_dot_cmd + reference_passive_forces(p, eta, nu);
  return out;
}

// A nominal model unlike the plant's (every mass and damping term changed), so that a controller
// that ignored its own model, or used a default one, would not match.
VehicleParams nominal_params() {
  VehicleParams p;
  p.mass = 2100.0;
  p.inertia << 400.0, 1100.0, 1400.0;
  p.added_mass << -1500, -2300, -2800, -9000, -18000, -8000;
  p.linear_damping << -3300, -4900, -11000, -1500, -2100, -1400;
  p.quadratic_damping << -900, -1400, -3300, -950, -1700, -800;
  p.weight = 24600.0;
  p.buoyancy = 24400.0;
  p.center_of_buoyancy << 0.0, 0.0, -0.45;
  return p;
}

// A state far from any special case: rolled, pitched and yawed (J ≠ I, J̇ ≠ 0), moving on every
// axis, against a reference moving and accelerating on every axis.
struct GeneralState {
  Vector6d eta = (Vector6d() << 0.8, -1.3, 2.1, 0.25, -0.18, 2.4).finished();
  Vector6d nu = (Vector6d() << 0.45, -0.22, 0.15, 0.12, -0.09, 0.2).finished();
  ReferencePoint ref;
  GeneralState() {
    ref.eta << 0.7, -1.25, 2.2, 0.2, -0.1, 2.45;
    ref.eta_dot << 0.3, 0.35, 0.25, 0.01, -0.02, 0.157;
    ref.eta_ddot << -0.05, 0.04, 0.02, 0.003, -0.002, 0.001;
  }
};

SlidingModeGains test_gains() {
  SlidingModeGains g;
  g.lambda << 1, 2, 3, 4, 5, 6;
  g.g = Vector6d::Constant(0.4);
  g.r = Vector6d::Constant(2.0);
  g.epsilon = Vector6d::Constant(0.1);
  g.sigma = Vector6d::Constant(5.0);
  g.d_hat_max = Vector6d::Constant(1.0);
  g.smc_k = Vector6d::Constant(0.7);
  return g;
}

// Eq. 8: sgn outside the boundary layer, linear s/ε inside, continuous at |s| = ε.
TEST(SlidingModeControllerTest, SaturationFollowsEquation8) {
  EXPECT_DOUBLE_EQ(saturation(0.5, 0.1), 1.0);
  EXPECT_DOUBLE_EQ(saturation(-0.5, 0.1), -1.0);
  EXPECT_DOUBLE_EQ(saturation(0.05, 0.1), 0.5);
  EXPECT_DOUBLE_EQ(saturation(-0.02, 0.1), -0.2);
  EXPECT_DOUBLE_EQ(saturation(0.1, 0.1), 1.0);
  EXPECT_DOUBLE_EQ(saturation(0.0, 0.1), 0.0);
}

// Eq. 10: h(0) = 1, h → γ0 as |s| → ∞, even in s; so K1 = g/h runs from g up to g/γ0 (eq. 9).
TEST(SlidingModeControllerTest, ReachingShapeFollowsEquation10) {
  constexpr double kAlpha = 2.0, kGamma0 = 0.1;
  EXPECT_DOUBLE_EQ(reaching_shape(0.0, kAlpha, kGamma0), 1.0);
  // h(0.5) = 0.1 + 0.9 e^(−1)
  EXPECT_NEAR(reaching_shape(0.5, kAlpha, kGamma0), 0.1 + 0.9 * std::exp(-1.0), 1e-15);
  EXPECT_DOUBLE_EQ(reaching_shape(-0.5, kAlpha, kGamma0), reaching_shape(0.5, kAlpha, kGamma0));
  EXPECT_NEAR(reaching_shape(50.0, kAlpha, kGamma0), kGamma0, 1e-15);
  double previous = 1.0;
  for (double s = 0.1; s < 5.0; s += 0.1) {
    const double h = reaching_shape(s, kAlpha, kGamma0);
    EXPECT_LT(h, previous);  // h falls as |s| grows, so K1 rises
    previous = h;
  }
}

// With J = I (level, ψ = 0, no angular rate) the law is eq. (14): τ = M[η̈_d − Λė − K1 sat(s/ε) −
// R s − d̂] + n, here against the independent reference (n still has v × A₁v and damping).
TEST(SlidingModeControllerTest, ReducesToEquation14WhenJIsIdentity) {
  const VehicleModel model{VehicleParams{}};
  const SlidingModeGains gains = test_gains();
  SlidingModeController controller(model, gains, ControlLaw::kAsm);
  Vector6d eta = Vector6d::Zero();
  eta.head<3>() << 0.3, -0.2, 0.1;  // attitude zero: J = I
  Vector6d nu;
  nu << 0.1, 0.05, -0.02, 0.0, 0.0, 0.0;  // no angular rate: J̇ = 0
  ReferencePoint ref;
  ref.eta_dot << 0.2, 0.0, 0.1, 0, 0, 0;
  ref.eta_ddot << 0.01, -0.02, 0.0, 0, 0, 0;
  const ControllerOutput out = controller.compute(eta, nu, ref, 0.0, false);
  Vector6d d_hat = Vector6d::Zero();
  const ReferenceStep expected =
      reference_asm_step(VehicleParams{}, gains, eta, nu, ref, 0.0, d_hat);
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(out.tau[i], expected.tau[i], kReferenceWrenchTol) << "i=" << i;
  EXPECT_TRUE(out.surface.isApprox(expected.surface, kTol));
  // s_x = ė_x + λ_x e_x = (0.1 − 0.2) + 1 · 0.3 = 0.2, written out once.
  EXPECT_NEAR(out.surface[0], 0.2, kTol);
}

// The whole NED law for a rolled, pitched and yawed vehicle with body rates (J ≠ I, J̇ν ≠ 0) and
// a nominal model unlike the plant's: e, s and τ match the independent reference.
TEST(SlidingModeControllerTest, GeneralAttitudeAndRatesMatchReference) {
  const VehicleParams params = nominal_params();
  const SlidingModeGains gains = test_gains();
  SlidingModeController controller(VehicleModel{params}, gains, ControlLaw::kAsm);
  const GeneralState x;
  const ControllerOutput out = controller.compute(x.eta, x.nu, x.ref, 0.0, false);
  Vector6d d_hat = Vector6d::Zero();
  const ReferenceStep expected = reference_asm_step(params, gains, x.eta, x.nu, x.ref, 0.0, d_hat);
  EXPECT_TRUE(out.error.isApprox(expected.error, kTol)) << out.error.transpose();
  EXPECT_TRUE(out.surface.isApprox(expected.surface, kTol)) << out.surface.transpose() << "\n"
                                                            << expected.surface.transpose();
  for (int i = 0; i < kDof; ++i) {
    EXPECT_NEAR(out.tau[i], expected.tau[i], kReferenceWrenchTol) << "i=" << i;
  }
  // The premise: this state is not a J = I case in disguise, and the rate terms matter.
  EXPECT_GT((reference_jacobian(x.eta) - Matrix6d::Identity()).norm(), 1.0);
  EXPECT_GT(reference_jacobian_rate_times(x.eta, x.nu).norm(), 0.05);
  // Some axes are inside the boundary layer (|s| < ε = 0.1), some outside.
  EXPECT_LT(out.surface.cwiseAbs().minCoeff(), gains.epsilon[0]);
  EXPECT_GT(out.surface.cwiseAbs().maxCoeff(), gains.epsilon[0]);
}

// Adaptation in the wrench: over eight steps of a moving state, d̂ integrates σ s dt (the surge
// axis hits the ±d̂_max bound on the way) and every step's τ matches the reference that carries
// its own d̂.
TEST(SlidingModeControllerTest, AdaptedWrenchOverSeveralStepsMatchesReference) {
  const VehicleParams params = nominal_params();
  const SlidingModeGains gains = test_gains();
  SlidingModeController controller(VehicleModel{params}, gains, ControlLaw::kAsm);
  GeneralState x;
  x.eta[0] += 3.0;  // e_x ≈ 3.1 m: s_x ≈ 3.3, σ s dt ≈ 0.33 per step, past d̂_max = 1 in 4 steps
  constexpr double kDt = 0.02;  // [s]
  Vector6d d_hat = Vector6d::Zero();
  ControllerOutput out;
  for (int k = 0; k < 8; ++k) {
    out = controller.compute(x.eta, x.nu, x.ref, kDt, false);
    const ReferenceStep expected =
        reference_asm_step(params, gains, x.eta, x.nu, x.ref, kDt, d_hat);
    ASSERT_TRUE(out.d_hat.isApprox(d_hat, kTol))
        << "step " << k << ": " << out.d_hat.transpose() << "\n"
        << d_hat.transpose();
    for (int i = 0; i < kDof; ++i) {
      ASSERT_NEAR(out.tau[i], expected.tau[i], kReferenceWrenchTol) << "step " << k << " i=" << i;
    }
    // The vehicle and the reference move on: the next step sees a new state.
    x.eta += kDt * reference_jacobian(x.eta) * x.nu;
    x.ref.eta += kDt * x.ref.eta_dot;
    x.nu *= 0.97;
  }
  EXPECT_DOUBLE_EQ(out.d_hat[0], gains.d_hat_max[0]);  // the bound was reached …
  EXPECT_GT(std::abs(out.d_hat[2]), 0.0);              // … and the other axes adapted freely
  EXPECT_LT(out.d_hat.tail<5>().cwiseAbs().maxCoeff(), gains.d_hat_max[0]);
}

// The yaw error wraps: ψ = π − 0.1 against ψ_d = −π + 0.1 is an error of −0.2 rad, not 2π − 0.2,
// and everything built on it (s_ψ, the adapted d̂ and the wrench) equals the same case written
// with ψ = −π − 0.1, the same heading 2π lower, where no wrap is needed.
TEST(SlidingModeControllerTest, YawErrorWrapsAcrossPi) {
  const SlidingModeGains gains = test_gains();
  SlidingModeController wrapped(VehicleModel{VehicleParams{}}, gains, ControlLaw::kAsm);
  SlidingModeController plain = wrapped;
  Vector6d eta;
  eta << 1.0, 2.0, 0.5, 0.1, -0.05, M_PI - 0.1;
  Vector6d nu;
  nu << 0.2, 0.1, 0.0, 0.02, 0.01, 0.05;
  ReferencePoint ref;
  ref.eta << 1.1, 1.9, 0.5, 0.0, 0.0, -M_PI + 0.1;
  ref.eta_dot[5] = 0.157;
  Vector6d eta_shifted = eta;
  eta_shifted[5] -= 2.0 * M_PI;
  constexpr double kDt = 0.01;
  ControllerOutput a, b;
  for (int k = 0; k < 5; ++k) {  // five steps, so d̂_ψ integrates the wrapped s_ψ
    a = wrapped.compute(eta, nu, ref, kDt, false);
    b = plain.compute(eta_shifted, nu, ref, kDt, false);
  }
  EXPECT_NEAR(a.error[5], -0.2, kTol);
  // s_ψ = ė_ψ + λ_ψ e_ψ with ė_ψ = ψ̇ − ψ̇_d, ψ̇ = (sφ q + cφ r) / cθ.
  const double psi_dot = (std::sin(0.1) * 0.01 + std::cos(0.1) * 0.05) / std::cos(-0.05);
  EXPECT_NEAR(a.surface[5], psi_dot - 0.157 + gains.lambda[5] * -0.2, kTol);
  constexpr double kShiftTol = 1e-9;  // [N, N·m] sin/cos of ψ and ψ − 2π differ by round-off
  EXPECT_TRUE(a.error.isApprox(b.error, kTol)) << a.error.transpose() << "\n"
                                               << b.error.transpose();
  EXPECT_TRUE(a.surface.isApprox(b.surface, kTol));
  EXPECT_TRUE(a.d_hat.isApprox(b.d_hat, kTol)) << a.d_hat.transpose() << "\n"
                                               << b.d_hat.transpose();
  for (int i = 0; i < kDof; ++i) EXPECT_NEAR(a.tau[i], b.tau[i], kShiftTol) << "i=" << i;
}

// Eq. 18: d̂ integrates σ s dt, is bounded by d̂_max and is held when the allocator saturates.
TEST(SlidingModeControllerTest, AdaptiveEstimateIntegratesIsBoundedAndDoesNotWindUp) {
  const SlidingModeGains gains = test_gains();
  SlidingModeController controller(VehicleModel{VehicleParams{}}, gains, ControlLaw::kAsm);
  Vector6d eta = Vector6d::Zero();
  eta[0] = 0.05;  // s_x = λ_x e_x = 0.05 (ν = 0, η̇_d = 0)
  const ReferencePoint ref;
  constexpr double kDt = 0.01;
  ControllerOutput out = controller.compute(eta, Vector6d::Zero(), ref, kDt, false);
  // d̂_x = σ s dt = 5 · 0.05 · 0.01 = 0.0025
  EXPECT_NEAR(out.d_hat[0], 0.0025, kTol);
  EXPECT_NEAR(out.d_hat[1], 0.0, kTol);

  out = controller.compute(eta, Vector6d::Zero(), ref, kDt, true);
  EXPECT_NEAR(out.d_hat[0], 0.0025, kTol) << "must not grow while the thrusters saturate";
  EXPECT_TRUE(out.adaptation_frozen);

  eta[0] = -0.05;  // the opposite sign shrinks |d̂|: allowed even while saturated
  out = controller.compute(eta, Vector6d::Zero(), ref, kDt, true);
  EXPECT_NEAR(out.d_hat[0], 0.0, kTol);

  eta[0] = 100.0;
  for (int k = 0; k < 1000; ++k) out = controller.compute(eta, Vector6d::Zero(), ref, kDt, false);
  EXPECT_NEAR(out.d_hat[0], gains.d_hat_max[0], kTol);
}

// The SMC baseline: constant K sgn(s), no boundary layer, no adaptation.
TEST(SlidingModeControllerTest, TraditionalSmcUsesSignAndConstantGain) {
  const SlidingModeGains gains = test_gains();
  const VehicleModel model{VehicleParams{}};
  SlidingModeController smc(model, gains, ControlLaw::kSmc);
  Vector6d eta = Vector6d::Zero();
  eta[0] = 1e-4;  // tiny s: inside any boundary layer, yet sgn gives the full gain
  const ControllerOutput out = smc.compute(eta, Vector6d::Zero(), ReferencePoint{}, 0.01, false);
  EXPECT_EQ(out.d_hat, Vector6d::Zero());
  EXPECT_DOUBLE_EQ(out.k1[0], gains.smc_k[0]);
  const double s = gains.lambda[0] * 1e-4;
  // τ_x = M_11 (−λ ė − K − R s) + n_x with ė = 0 and n_x = 0 at rest, level.
  const double expected = model.mass_matrix()(0, 0) * (-gains.smc_k[0] - gains.r[0] * s);
  EXPECT_NEAR(out.tau[0], expected, 1e-6);
}

// In the NED formulation a level vehicle yawed by 90° asked to accelerate north gets a
// body sway command (J⁻¹ rotates the NED acceleration into body axes).
TEST(SlidingModeControllerTest, WorksInNedFrameWhenYawed) {
  SlidingModeGains gains = test_gains();
  gains.lambda.setZero();
  gains.g.setZero();
  gains.r.setZero();
  const VehicleModel model{VehicleParams{}};
  SlidingModeController controller(model, gains, ControlLaw::kAsm);
  Vector6d eta = Vector6d::Zero();
  eta[5] = M_PI / 2;  // facing east: north is to port (−y body)
  ReferencePoint ref;
  ref.eta = eta;
  ref.eta_ddot[0] = 0.1;  // 0.1 m/s² north
  const ControllerOutput out = controller.compute(eta, Vector6d::Zero(), ref, 0.0, false);
  const Vector6d restoring = model.restoring(rotation_from_euler(eta.tail<3>()));
  EXPECT_NEAR(out.tau[0] - restoring[0], 0.0, 1e-6);
  EXPECT_NEAR(out.tau[1] - restoring[1], -model.mass_matrix()(1, 1) * 0.1, 1e-6);
}

// --- Bumpless ASM ↔ SMC transfer (switch_law) ---

constexpr double kStepDt = 0.005;   // [s] the controller's step
constexpr double kTransferS = 2.0;  // [s] as config/paper/controller.yaml
// 1.875 = max of w'(τ) for w = 10τ³ − 15τ⁴ + 6τ⁵ (at τ = ½).
constexpr double kPeakBlendRate = 1.875;

// A state with a small surface inside the boundary layer and a d̂ built up by 2 s of ASM
// against a constant error: where ASM and SMC differ most (sat(s/ε) ≈ 0 vs K sgn(s), plus d̂).
struct TransferFixture {
  VehicleModel model{VehicleParams{}};
  SlidingModeGains gains = test_gains();
  SlidingModeController controller{model, gains, ControlLaw::kAsm};
  Vector6d eta = Vector6d::Zero();
  Vector6d nu = Vector6d::Zero();
  ReferencePoint ref;
  TransferFixture() {
    eta.head<3>() << 0.004, -0.003, 0.002;  // s = Λ e: 4, −6, 6 mm/s, |s| < ε = 0.1
    for (int k = 0; k < 400; ++k) controller.compute(eta, nu, ref, kStepDt, false);
  }
  Vector6d tau(SlidingModeController& c) { return c.compute(eta, nu, ref, kStepDt, false).tau; }
};

// At the switch the command is still the old law's: the blended step differs from staying in
// ASM by w(dt/T)·|u_ASM − u_SMC| (w ≈ 1.6e−7) plus the one d̂ increment it no longer takes,
// while an abrupt switch jumps by M̂ (K sgn(s) − K1 sat(s/ε) − d̂), over 2 kN on x and y.
TEST(SlidingModeControllerTest, SwitchToSmcIsBumpless) {
  TransferFixture f;
  SlidingModeController stay = f.controller, blend = f.controller, abrupt = f.controller;
  blend.switch_law(ControlLaw::kSmc, kTransferS);
  abrupt.set_law(ControlLaw::kSmc);
  EXPECT_EQ(blend.law(), ControlLaw::kSmc);
  EXPECT_EQ(blend.law_transfer(), 0.0);
  const Vector6d asm_tau = f.tau(stay), blend_tau = f.tau(blend), abrupt_tau = f.tau(abrupt);
  const double abrupt_jump = (abrupt_tau - asm_tau).head<3>().cwiseAbs().maxCoeff();
  const double blend_jump = (blend_tau - asm_tau).head<3>().cwiseAbs().maxCoeff();
  // x: M̂_x (K − d̂_x − K1 s/ε) = 4136 kg · (0.7 − 0.04 − 0.016) m/s² ≈ 2.7 kN.
  EXPECT_GT(abrupt_jump, 2000.0);
  EXPECT_LT(blend_jump, 1e-3 * abrupt_jump);
  EXPECT_NEAR(blend.law_transfer(), kStepDt / kTransferS, 1e-12);
}

// During the transfer each step moves the command by at most 1.875 dt/T of the difference
// between the two laws (at a fixed state, where that difference is fixed), and the transfer
// ends in pure SMC with d̂ = 0.
TEST(SlidingModeControllerTest, TransferMovesAtMostTheBlendRateAndEndsInSmc) {
  TransferFixture f;
  SlidingModeController pure_smc = f.controller, pure_asm = f.controller;
  pure_smc.set_law(ControlLaw::kSmc);
  const Vector6d smc_tau = f.tau(pure_smc);
  SlidingModeController frozen = f.controller;
  const Vector6d held_d_hat = frozen.d_hat();
  SlidingModeController blend = f.controller;
  blend.switch_law(ControlLaw::kSmc, kTransferS);
  // ASM with the d̂ the blend holds (no adaptation): the other end of the blend.
  Vector6d previous = f.tau(pure_asm);
  const double bound = kPeakBlendRate * kStepDt / kTransferS;
  const int steps = static_cast<int>(kTransferS / kStepDt + 0.5);  // 400
  double largest = 0.0;
  int taken = 0;
  while (blend.law_transfer() < 1.0 && taken <= steps) {
    const Vector6d tau = f.tau(blend);
    ++taken;
    if (blend.law_transfer() < 1.0) {
      EXPECT_EQ(blend.d_hat(), held_d_hat) << taken;
    }
    largest = std::max(largest, (tau - previous).cwiseAbs().maxCoeff());
    previous = tau;
  }
  EXPECT_NEAR(taken, steps, 1);  // T / dt steps, give or take the rounding of the sum
  const double difference = (f.tau(pure_asm) - smc_tau).cwiseAbs().maxCoeff();
  // Slack: the first step's comparison is against an ASM step that also adapted once.
  EXPECT_LE(largest, bound * difference * 1.01 + 1.0);
  EXPECT_EQ(blend.law_transfer(), 1.0);
  EXPECT_EQ(blend.d_hat(), Vector6d::Zero());
  const Vector6d after = f.tau(blend);
  EXPECT_NEAR((after - f.tau(pure_smc)).cwiseAbs().maxCoeff(), 0.0, 1e-9);
}

// SMC → ASM starts from SMC's command (d̂ from 0) and, switched back half way, the blend turns
// round from where it is: no step either time.
TEST(SlidingModeControllerTest, SwitchBackMidTransferIsBumpless) {
  TransferFixture f;
  f.controller.set_law(ControlLaw::kSmc);
  EXPECT_EQ(f.controller.d_hat(), Vector6d::Zero());
  SlidingModeController stay = f.controller, blend = f.controller;
  blend.switch_law(ControlLaw::kAsm, kTransferS);
  const double start_jump = (f.tau(blend) - f.tau(stay)).cwiseAbs().maxCoeff();
  EXPECT_LT(start_jump, 1.0);                  // [N] w(dt/T) ≈ 1.6e−7 of a ~3 kN difference
  for (int k = 0; k < 199; ++k) f.tau(blend);  // to τ = 0.5
  SlidingModeController keep = blend;
  const Vector6d on = f.tau(keep);
  blend.switch_law(ControlLaw::kSmc, kTransferS);
  const Vector6d back = f.tau(blend);
  // Both steps are one dt from the same blend; they differ by the two directions' one-step
  // progress: at most 2 · 1.875 dt/T of the law difference (≈ 3 kN) = 28 N.
  EXPECT_LT((back - on).cwiseAbs().maxCoeff(), 2.0 * kPeakBlendRate * kStepDt / kTransferS * 4000);
  EXPECT_THROW(blend.switch_law(ControlLaw::kAsm, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace rovsim
