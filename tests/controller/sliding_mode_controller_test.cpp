#include "controller/sliding_mode_controller.h"

#include <cmath>

#include <gtest/gtest.h>

#include "common/frames.h"

namespace rovsim {
namespace {

constexpr double kTol = 1e-9;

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

// With J = I (level, ψ = 0) the law is eq. (14): τ = M[η̈_d − Λė − K1 sat(s/ε) − R s − d̂] + n.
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

  const Vector6d e = eta - ref.eta;
  const Vector6d e_dot = nu - ref.eta_dot;
  const Vector6d s = e_dot + gains.lambda.cwiseProduct(e);
  Vector6d reaching;
  for (int i = 0; i < 6; ++i) {
    const double k1 = gains.g[i] / reaching_shape(s[i], gains.alpha, gains.gamma0);
    reaching[i] = k1 * saturation(s[i], gains.epsilon[i]) + gains.r[i] * s[i];
  }
  const Vector6d accel = ref.eta_ddot - gains.lambda.cwiseProduct(e_dot) - reaching;
  const Vector6d expected =
      model.mass_matrix() * accel + model.passive_forces(nu, nu, Matrix3d::Identity());
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(out.tau[i], expected[i], 1e-6) << "i=" << i;
  EXPECT_TRUE(out.surface.isApprox(s, kTol));
}

// The yaw error wraps: ψ = π − 0.1 against ψ_d = −π + 0.1 is an error of −0.2 rad, not 2π − 0.2.
TEST(SlidingModeControllerTest, YawErrorWrapsAcrossPi) {
  SlidingModeController controller(VehicleModel{VehicleParams{}}, test_gains(), ControlLaw::kAsm);
  Vector6d eta = Vector6d::Zero();
  eta[5] = M_PI - 0.1;
  ReferencePoint ref;
  ref.eta[5] = -M_PI + 0.1;
  const ControllerOutput out = controller.compute(eta, Vector6d::Zero(), ref, 0.0, false);
  EXPECT_NEAR(out.error[5], -0.2, kTol);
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
