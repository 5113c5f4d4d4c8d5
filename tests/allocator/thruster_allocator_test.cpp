// Tests of allocator/thruster_allocator.h: least-thrust allocation with limits, failures and
// direction-keeping scaling of out-of-reach wrenches (DESIGN.md §5).
//
// Reference quantities are computed here independently of the allocator's nullspace method:
// the reachable set {B_eff f : |f_i| <= f_max,i} is a zonotope, and its facets (hyperplanes
// spanned by five columns of B_eff) give the exact largest reachable scale of a wrench and, for
// anything beyond it, a separating normal λ that certifies unreachability.
#include "allocator/thruster_allocator.h"

#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/allocation_counter.h"

namespace rovsim {
namespace {

constexpr double kWrenchTol = 1e-6;    // [N, N·m] B_eff f against the wrench it should meet
constexpr double kThrustTol = 1e-8;    // [N] thrust against an exact reference
constexpr double kScaleRelTol = 1e-9;  // relative error of α against the zonotope reference
constexpr double kNormRelTol = 1e-12;  // relative slack when comparing thrust norms
constexpr double kBeyondReach = 1e-6;  // α·(1 + kBeyondReach)·τ must be unreachable
constexpr double kMaxThrust = 5000.0;  // [N] DESIGN.md §5 default f_max
constexpr int kRandomWrenches = 500;
constexpr double kPi = 3.14159265358979323846;

using DynamicMatrix = Eigen::MatrixXd;

ThrusterLayout paper_layout() {
  return ThrusterLayout::paper_default();
}

// Support function of the zonotope: max over reachable w of λᵀw.
double support(const ConfigurationMatrix& b, const ThrustVector& limit, const Vector6d& lambda) {
  double h = 0.0;
  for (int i = 0; i < kThrusterCount; ++i) h += limit[i] * std::abs(b.col(i).dot(lambda));
  return h;
}

// Largest α in [0, 1] with α·τ in the zonotope {B f : |f_i| <= limit_i} (B of rank 6), from
// its facets: for each 5 columns spanning a hyperplane with normal λ, every reachable wrench
// satisfies |λᵀw| <= h(λ) = Σ limit_i |b_iᵀλ|, and these inequalities describe the zonotope.
// `normal` receives the λ of the binding facet.
double reachable_scale(const ConfigurationMatrix& b, const ThrustVector& limit, const Vector6d& tau,
                       Vector6d* normal = nullptr) {
  double gauge = 0.0;
  for (int mask = 0; mask < (1 << kThrusterCount); ++mask) {
    if (__builtin_popcount(mask) != kDof - 1) continue;
    DynamicMatrix columns(kDof, kDof - 1);
    int k = 0;
    for (int i = 0; i < kThrusterCount; ++i) {
      if (mask & (1 << i)) columns.col(k++) = b.col(i);
    }
    Eigen::FullPivLU<DynamicMatrix> lu(columns.transpose());
    lu.setThreshold(1e-10);
    if (lu.rank() != kDof - 1) continue;
    const Vector6d lambda = lu.kernel().col(0).normalized();
    const double value = std::abs(lambda.dot(tau)) / support(b, limit, lambda);
    if (value > gauge) {
      gauge = value;
      if (normal != nullptr) *normal = lambda;
    }
  }
  return gauge > 1.0 ? 1.0 / gauge : 1.0;
}

// B⁺ = Bᵀ(BBᵀ)⁻¹ for a full-row-rank B.
Eigen::Matrix<double, kThrusterCount, kDof> pseudo_inverse(const ConfigurationMatrix& b) {
  return b.transpose() * (b * b.transpose()).inverse();
}

// Orthonormal basis of null(B) (8 × 2 for the default layout), independent of the allocator.
DynamicMatrix nullspace_basis(const ConfigurationMatrix& b) {
  Eigen::FullPivLU<DynamicMatrix> lu{DynamicMatrix(b)};
  const DynamicMatrix kernel = lu.kernel();
  Eigen::HouseholderQR<DynamicMatrix> qr(kernel);
  return qr.householderQ() * DynamicMatrix::Identity(kThrusterCount, kernel.cols());
}

bool within_limits(const ThrustVector& f, const ThrustVector& limit) {
  return (f.array().abs() <= limit.array()).all();
}

// Random wrench direction with forces and moments of comparable size.
Vector6d random_wrench(std::mt19937& rng, double magnitude) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Vector6d tau;
  for (int i = 0; i < kDof; ++i) tau[i] = normal(rng);
  return magnitude * tau.normalized();
}

// Checks that no feasible f* + N z (z on circles of radius 1 mN … 10 kN, 720 directions each)
// has a smaller norm than f*; N is an orthonormal basis of the wrench-free thrusts. Returns the
// number of feasible perturbations seen, so that callers can check the comparison was not empty.
int expect_no_smaller_feasible(const ThrustVector& best, const DynamicMatrix& n,
                               const ThrustVector& limit) {
  int feasible = 0;
  for (double radius = 1e-3; radius <= 1e4; radius *= 10.0) {
    for (int k = 0; k < 720; ++k) {
      const double angle = 2.0 * kPi * k / 720.0;
      ThrustVector step = std::cos(angle) * n.col(0);
      if (n.cols() > 1) step += std::sin(angle) * n.col(1);
      const ThrustVector other = best + radius * step;
      if (!within_limits(other, limit)) continue;
      ++feasible;
      EXPECT_GE(other.norm(), best.norm() * (1.0 - kNormRelTol))
          << "radius " << radius << " angle " << angle;
      if (other.norm() < best.norm() * (1.0 - kNormRelTol)) return feasible;
    }
  }
  return feasible;
}

// A random layout: positions in a 3 m × 2 m × 1 m box, random unit directions, limits
// 2000–6000 N. No symmetry, so none of the default layout's parallel constraints.
ThrusterLayout random_layout(std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> limit(2000.0, 6000.0);
  ThrusterLayout layout;
  for (int i = 0; i < kThrusterCount; ++i) {
    layout.position[i] = Vector3d(1.5 * unit(rng), unit(rng), 0.5 * unit(rng));
    layout.direction[i] = Vector3d(unit(rng), unit(rng), unit(rng)).normalized();
    layout.max_thrust[i] = limit(rng);
  }
  return layout;
}

// Proves a zero wrench gives zero thrust, nothing saturated, α = 1.
TEST(ThrusterAllocatorTest, ZeroWrenchGivesZeroThrust) {
  const ThrusterAllocator allocator(paper_layout());
  const AllocationResult r = allocator.allocate(Vector6d::Zero());
  EXPECT_TRUE(r.thrust.isZero(0.0)) << r.thrust.transpose();
  EXPECT_TRUE(r.achieved_wrench.isZero(0.0));
  EXPECT_EQ(r.scale, 1.0);
  EXPECT_TRUE(r.reachable);
  for (bool s : r.saturated) EXPECT_FALSE(s);
}

// Proves that a wrench whose pseudo-inverse thrust is inside the limits gets exactly B⁺τ, the
// least-norm solution of B f = τ (no limit active, so nothing else can do better).
TEST(ThrusterAllocatorTest, UnconstrainedWrenchGetsPseudoInverseThrust) {
  const ThrusterLayout layout = paper_layout();
  const ThrusterAllocator allocator(layout);
  const ConfigurationMatrix b = layout.configuration_matrix();
  Vector6d tau;
  tau << 3000.0, -1500.0, 2000.0, 400.0, -800.0, 1200.0;  // [N, N·m]
  const ThrustVector expected = pseudo_inverse(b) * tau;
  ASSERT_LT(expected.cwiseAbs().maxCoeff(), kMaxThrust);  // precondition: unconstrained
  const AllocationResult r = allocator.allocate(tau);
  EXPECT_LT((r.thrust - expected).cwiseAbs().maxCoeff(), kThrustTol) << r.thrust.transpose() << "\n"
                                                                     << expected.transpose();
  EXPECT_LT((r.achieved_wrench - tau).cwiseAbs().maxCoeff(), kWrenchTol);
  EXPECT_TRUE(r.reachable);
  EXPECT_EQ(r.scale, 1.0);
}

// Proves that every reachable wrench (random directions scaled to 0.1–0.9999 of the zonotope
// reference scale) is met exactly, with |f_i| <= f_max, scale 1 and reachable = true.
TEST(ThrusterAllocatorTest, ReachableRandomWrenchesAreMetWithinLimits) {
  const ThrusterLayout layout = paper_layout();
  const ThrusterAllocator allocator(layout);
  const ConfigurationMatrix b = layout.configuration_matrix();
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> fraction(0.1, 0.9999);
  for (int n = 0; n < kRandomWrenches; ++n) {
    const Vector6d direction = random_wrench(rng, 1.0);
    // 1e6 (N, N·m) is far beyond reach, so its reference scale is < 1.
    const Vector6d big = 1e6 * direction;
    const double max_scale = reachable_scale(b, layout.max_thrust, big);
    const Vector6d tau = fraction(rng) * max_scale * big;
    const AllocationResult r = allocator.allocate(tau);
    ASSERT_TRUE(within_limits(r.thrust, layout.max_thrust)) << r.thrust.transpose();
    ASSERT_LT((b * r.thrust - tau).cwiseAbs().maxCoeff(), kWrenchTol) << "wrench " << n;
    ASSERT_LT((r.achieved_wrench - tau).cwiseAbs().maxCoeff(), kWrenchTol);
    ASSERT_TRUE(r.reachable) << "wrench " << n;
    ASSERT_EQ(r.scale, 1.0);
  }
}

// Proves that when B⁺τ breaks a limit but τ is reachable, τ is still met exactly and no
// feasible f = f* + N z (z sampled on circles of radius 1 mN … 10 kN) has a smaller norm.
TEST(ThrusterAllocatorTest, SaturatingReachableWrenchHasLeastNorm) {
  const ThrusterLayout layout = paper_layout();
  const ThrusterAllocator allocator(layout);
  const ConfigurationMatrix b = layout.configuration_matrix();
  const auto b_pinv = pseudo_inverse(b);
  const DynamicMatrix n = nullspace_basis(b);
  ASSERT_EQ(n.cols(), 2);
  std::mt19937 rng(777);
  std::uniform_real_distribution<double> fraction(0.9, 0.999);
  int cases = 0;
  int feasible_perturbations = 0;
  for (int attempt = 0; attempt < 2000 && cases < 40; ++attempt) {
    const Vector6d big = random_wrench(rng, 1e6);
    const Vector6d tau = fraction(rng) * reachable_scale(b, layout.max_thrust, big) * big;
    if ((b_pinv * tau).cwiseAbs().maxCoeff() <= kMaxThrust) continue;  // want B⁺τ saturating
    ++cases;
    const AllocationResult r = allocator.allocate(tau);
    ASSERT_TRUE(r.reachable);
    ASSERT_TRUE(within_limits(r.thrust, layout.max_thrust));
    ASSERT_LT((b * r.thrust - tau).cwiseAbs().maxCoeff(), kWrenchTol);
    feasible_perturbations += expect_no_smaller_feasible(r.thrust, n, layout.max_thrust);
    if (HasFailure()) return;
  }
  EXPECT_EQ(cases, 40);
  EXPECT_GT(feasible_perturbations, 1000);  // the comparison was not vacuous
}

// Proves an out-of-reach wrench keeps its direction: achieved = α·τ with α < 1 equal to the
// zonotope reference, a thruster at its limit, and α·(1 + 1e-6)·τ provably unreachable
// (the binding facet normal λ has |λᵀ α(1 + 1e-6)τ| > h(λ) >= |λᵀ B f| for every feasible f).
TEST(ThrusterAllocatorTest, OutOfReachWrenchKeepsDirectionAtMaximalScale) {
  const ThrusterLayout layout = paper_layout();
  const ThrusterAllocator allocator(layout);
  const ConfigurationMatrix b = layout.configuration_matrix();
  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> excess(1.01, 5.0);
  for (int n = 0; n < kRandomWrenches; ++n) {
    const Vector6d big = random_wrench(rng, 1e6);
    Vector6d lambda = Vector6d::Zero();
    const Vector6d tau = excess(rng) * reachable_scale(b, layout.max_thrust, big) * big;
    const double expected_scale = reachable_scale(b, layout.max_thrust, tau, &lambda);
    const AllocationResult r = allocator.allocate(tau);
    ASSERT_FALSE(r.reachable);
    ASSERT_LT(r.scale, 1.0);
    ASSERT_NEAR(r.scale, expected_scale, kScaleRelTol * expected_scale) << "wrench " << n;
    ASSERT_TRUE(within_limits(r.thrust, layout.max_thrust));
    ASSERT_LT((r.achieved_wrench - r.scale * tau).cwiseAbs().maxCoeff(), kWrenchTol);
    ASSERT_LT((b * r.thrust - r.achieved_wrench).cwiseAbs().maxCoeff(), kWrenchTol);
    bool any_saturated = false;
    for (bool s : r.saturated) any_saturated = any_saturated || s;
    ASSERT_TRUE(any_saturated);
    const Vector6d beyond = r.scale * (1.0 + kBeyondReach) * tau;
    ASSERT_GT(std::abs(lambda.dot(beyond)), support(b, layout.max_thrust, lambda));
  }
}

// Proves the thrust for an out-of-reach τ is the least-norm allocation of α·τ itself: asking
// for α·τ directly gives the same thrust, met in full.
TEST(ThrusterAllocatorTest, OutOfReachThrustEqualsAllocationOfScaledWrench) {
  const ThrusterLayout layout = paper_layout();
  const ThrusterAllocator allocator(layout);
  std::mt19937 rng(99);
  for (int n = 0; n < 100; ++n) {
    const Vector6d tau = random_wrench(rng, 5e4);
    const AllocationResult r = allocator.allocate(tau);
    ASSERT_FALSE(r.reachable);
    const AllocationResult direct = allocator.allocate(r.scale * tau);
    EXPECT_LT((direct.thrust - r.thrust).cwiseAbs().maxCoeff(), kThrustTol * 100.0);
  }
}

// Proves pure surge of 20000 N scales to the four-thruster maximum: each horizontal thruster
// adds c·f_max of surge (c = √½), so α = 4·5000·c / 20000 = √½ ≈ 14142/20000, all four at
// +5000 N (their sway and yaw cancel), verticals at zero.
TEST(ThrusterAllocatorTest, PureSurgeBeyondReachScalesToFourHorizontalThrusters) {
  const ThrusterAllocator allocator(paper_layout());
  Vector6d tau = Vector6d::Zero();
  tau[0] = 20000.0;  // [N]
  const AllocationResult r = allocator.allocate(tau);
  EXPECT_NEAR(r.scale, 4.0 * kMaxThrust * std::sqrt(0.5) / 20000.0, kScaleRelTol);
  EXPECT_FALSE(r.reachable);
  ThrustVector expected;
  expected << kMaxThrust, kMaxThrust, kMaxThrust, kMaxThrust, 0.0, 0.0, 0.0, 0.0;
  EXPECT_LT((r.thrust - expected).cwiseAbs().maxCoeff(), kThrustTol) << r.thrust.transpose();
  EXPECT_LT((r.achieved_wrench - r.scale * tau).cwiseAbs().maxCoeff(), kWrenchTol);
  for (int i = 0; i < kThrusterCount; ++i) EXPECT_EQ(r.saturated[i], i < 4) << i;
}

// Proves a failed horizontal thruster (e_1 = 0) is commanded exactly 0 N and not flagged
// saturated, while a moderate wrench is still met exactly by the other seven; with one
// horizontal thruster left out, thrusters 2–4 are the unique solution of the X, Y, N rows.
TEST(ThrusterAllocatorTest, FailedHorizontalThrusterIsHeldAtZero) {
  const ThrusterLayout layout = paper_layout();
  ThrusterAllocator allocator(layout);
  ThrustVector efficiency = ThrustVector::Ones();
  efficiency[0] = 0.0;
  allocator.set_thruster_efficiency(efficiency);
  EXPECT_TRUE(allocator.effective_configuration().col(0).isZero(0.0));
  const ConfigurationMatrix b = layout.configuration_matrix();
  Vector6d tau;
  tau << 2000.0, 1000.0, 1500.0, 300.0, -200.0, 400.0;  // [N, N·m]
  const AllocationResult r = allocator.allocate(tau);
  EXPECT_EQ(r.thrust[0], 0.0);
  EXPECT_FALSE(r.saturated[0]);
  EXPECT_TRUE(r.reachable);
  EXPECT_LT((b * r.thrust - tau).cwiseAbs().maxCoeff(), kWrenchTol);
  EXPECT_TRUE(within_limits(r.thrust, layout.max_thrust));
  // Rows X (0), Y (1), N (5) of columns 2–4 (indices 1–3).
  Eigen::Matrix3d horizontal;
  horizontal << b(0, 1), b(0, 2), b(0, 3), b(1, 1), b(1, 2), b(1, 3), b(5, 1), b(5, 2), b(5, 3);
  const Eigen::Vector3d expected = horizontal.inverse() * Eigen::Vector3d(tau[0], tau[1], tau[5]);
  EXPECT_LT((r.thrust.segment<3>(1) - expected).cwiseAbs().maxCoeff(), kThrustTol);
}

// Proves that with a failed thruster an out-of-reach wrench still keeps thruster 1 at 0 N and
// reaches the reference scale of the seven-column zonotope.
TEST(ThrusterAllocatorTest, FailedThrusterOutOfReachMatchesReducedReach) {
  const ThrusterLayout layout = paper_layout();
  ThrusterAllocator allocator(layout);
  ThrustVector efficiency = ThrustVector::Ones();
  efficiency[0] = 0.0;
  allocator.set_thruster_efficiency(efficiency);
  const ConfigurationMatrix b_eff = allocator.effective_configuration();
  std::mt19937 rng(5);
  for (int n = 0; n < 200; ++n) {
    const Vector6d tau = random_wrench(rng, 4e4);
    const double expected_scale = reachable_scale(b_eff, layout.max_thrust, tau);
    const AllocationResult r = allocator.allocate(tau);
    ASSERT_EQ(r.thrust[0], 0.0);
    ASSERT_NEAR(r.scale, expected_scale, kScaleRelTol * expected_scale) << "wrench " << n;
    ASSERT_LT((b_eff * r.thrust - r.scale * tau).cwiseAbs().maxCoeff(), kWrenchTol);
    ASSERT_TRUE(within_limits(r.thrust, layout.max_thrust));
  }
}

// Proves a weakened thruster (e = 0.5, 0.8) is allocated through B_eff = B·diag(e): the wrench
// the plant would see, B·diag(e)·f, equals τ, and the scale matches the B_eff zonotope.
TEST(ThrusterAllocatorTest, WeakenedThrustersUseEffectiveMatrix) {
  const ThrusterLayout layout = paper_layout();
  ThrusterAllocator allocator(layout);
  ThrustVector efficiency = ThrustVector::Ones();
  efficiency[1] = 0.5;
  efficiency[6] = 0.8;
  allocator.set_thruster_efficiency(efficiency);
  const ConfigurationMatrix b_eff = layout.configuration_matrix() * efficiency.asDiagonal();
  EXPECT_TRUE(allocator.effective_configuration().isApprox(b_eff, 1e-15));
  std::mt19937 rng(8);
  for (int n = 0; n < 200; ++n) {
    const Vector6d tau = random_wrench(rng, n % 2 == 0 ? 3e3 : 3e4);
    const double expected_scale = reachable_scale(b_eff, layout.max_thrust, tau);
    const AllocationResult r = allocator.allocate(tau);
    ASSERT_NEAR(r.scale, expected_scale, kScaleRelTol * expected_scale);
    ASSERT_LT((b_eff * r.thrust - r.scale * tau).cwiseAbs().maxCoeff(), kWrenchTol);
    ASSERT_TRUE(within_limits(r.thrust, layout.max_thrust));
  }
}

// Proves the rank-deficient case (header comment): with thrusters 5 and 7 (y = +0.7 m) failed,
// only 6 and 8 (y = −0.7 m) lift, so roll K = −0.7·Z is tied to heave and rank(B_eff) = 5.
// Heave Z = 1000 N alone is replaced by its projection on range(B_eff) = {K = −0.7 Z}: the
// normal is (Z, K) ∝ (0.7, 1), so Pτ has Z = 1000 − 0.7·700/1.49 = 671.14 N,
// K = −700/1.49 = −469.80 N·m, split equally f6 = f8 = 335.57 N (pitch −(f6 − f8) = 0).
// scale stays 1 (Pτ is within limits) but reachable is false.
TEST(ThrusterAllocatorTest, TwoFailedVerticalsOnOneSideProjectOntoRange) {
  const ThrusterLayout layout = paper_layout();
  ThrusterAllocator allocator(layout);
  ThrustVector efficiency = ThrustVector::Ones();
  efficiency[4] = 0.0;
  efficiency[6] = 0.0;
  allocator.set_thruster_efficiency(efficiency);
  Vector6d tau = Vector6d::Zero();
  tau[2] = 1000.0;  // [N] heave
  const AllocationResult r = allocator.allocate(tau);
  Vector6d projected = Vector6d::Zero();
  projected[2] = 1000.0 - 0.7 * 700.0 / 1.49;
  projected[3] = -700.0 / 1.49;
  EXPECT_LT((r.achieved_wrench - projected).cwiseAbs().maxCoeff(), kWrenchTol)
      << r.achieved_wrench.transpose();
  EXPECT_FALSE(r.reachable);
  EXPECT_EQ(r.scale, 1.0);
  EXPECT_EQ(r.thrust[4], 0.0);
  EXPECT_EQ(r.thrust[6], 0.0);
  EXPECT_NEAR(r.thrust[5], projected[2] / 2.0, kThrustTol);
  EXPECT_NEAR(r.thrust[7], projected[2] / 2.0, kThrustTol);

  // A wrench inside the range, Z = 1000 N with K = −700 N·m, is met in full.
  Vector6d in_range = Vector6d::Zero();
  in_range << 500.0, -300.0, 1000.0, -700.0, 200.0, 100.0;
  const AllocationResult met = allocator.allocate(in_range);
  EXPECT_TRUE(met.reachable);
  EXPECT_LT((met.achieved_wrench - in_range).cwiseAbs().maxCoeff(), kWrenchTol);

  // In range but beyond reach: Z = 20000 N, K = −14000 N·m needs f6 + f8 = 20000 N while
  // 2·5000 N is available, so α = 10000/20000 = 0.5 with both at +5000 N.
  Vector6d far = Vector6d::Zero();
  far[2] = 20000.0;
  far[3] = -14000.0;
  const AllocationResult scaled = allocator.allocate(far);
  EXPECT_NEAR(scaled.scale, 0.5, kScaleRelTol);
  EXPECT_FALSE(scaled.reachable);
  EXPECT_NEAR(scaled.thrust[5], kMaxThrust, kThrustTol);
  EXPECT_NEAR(scaled.thrust[7], kMaxThrust, kThrustTol);
  EXPECT_TRUE(scaled.saturated[5] && scaled.saturated[7]);
  EXPECT_LT((scaled.achieved_wrench - 0.5 * far).cwiseAbs().maxCoeff(), kWrenchTol);
}

// Proves the same properties on random asymmetric layouts with unequal limits, healthy and with
// one failed thruster (nullity 2 and 1): scale equal to the zonotope reference, B_eff f = α·τ,
// limits kept, failed thruster at 0 N, and no feasible nullspace perturbation with less thrust.
TEST(ThrusterAllocatorTest, RandomLayoutsMatchReferenceAndHaveLeastNorm) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> log_magnitude(2.0, 5.0);
  int layouts = 0;
  int feasible_perturbations = 0;
  while (layouts < 30) {
    const ThrusterLayout layout = random_layout(rng);
    const ConfigurationMatrix b = layout.configuration_matrix();
    if (Eigen::JacobiSVD<ConfigurationMatrix>(b).singularValues()(kDof - 1) < 0.05) continue;
    ++layouts;
    ThrusterAllocator allocator(layout);
    const int failed = layouts % 2 == 0 ? -1 : layouts % kThrusterCount;
    if (failed >= 0) {
      ThrustVector efficiency = ThrustVector::Ones();
      efficiency[failed] = 0.0;
      allocator.set_thruster_efficiency(efficiency);
    }
    const ConfigurationMatrix b_eff = allocator.effective_configuration();
    // Wrench-free thrusts that keep the failed thruster at zero: null([B_eff; e_failedᵀ]).
    DynamicMatrix constraints = b_eff;
    if (failed >= 0) {
      constraints.conservativeResize(kDof + 1, kThrusterCount);
      constraints.row(kDof).setZero();
      constraints(kDof, failed) = 1.0;
    }
    Eigen::FullPivLU<DynamicMatrix> lu(constraints);
    const DynamicMatrix kernel = lu.kernel();
    const DynamicMatrix n = Eigen::HouseholderQR<DynamicMatrix>(kernel).householderQ() *
                            DynamicMatrix::Identity(kThrusterCount, kernel.cols());
    for (int k = 0; k < 40; ++k) {
      const Vector6d tau = random_wrench(rng, std::pow(10.0, log_magnitude(rng)));
      const double expected_scale = reachable_scale(b_eff, layout.max_thrust, tau);
      const AllocationResult r = allocator.allocate(tau);
      if (failed >= 0) {
        ASSERT_EQ(r.thrust[failed], 0.0);
      }
      ASSERT_NEAR(r.scale, expected_scale, kScaleRelTol * expected_scale)
          << "layout " << layouts << " wrench " << k;
      ASSERT_EQ(r.reachable, expected_scale == 1.0);
      ASSERT_TRUE(within_limits(r.thrust, layout.max_thrust));
      ASSERT_LT((b_eff * r.thrust - r.scale * tau).cwiseAbs().maxCoeff(), kWrenchTol);
      feasible_perturbations += expect_no_smaller_feasible(r.thrust, n, layout.max_thrust);
      if (HasFailure()) return;
    }
  }
  EXPECT_GT(feasible_perturbations, 10000);
}

// Proves the invariants for all 256 failure patterns (including all thrusters failed): failed
// thrusters at exactly 0 N, |f_i| <= f_max, achieved = B_eff f = α·Pτ with Pτ the projection of
// τ onto range(B_eff) (P = B_eff B_eff⁺), a saturated thruster whenever α < 1, and for the
// patterns that keep rank 6 the zonotope reference scale.
TEST(ThrusterAllocatorTest, EveryFailurePatternKeepsInvariants) {
  const ThrusterLayout layout = paper_layout();
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> log_magnitude(2.0, 4.7);
  for (int mask = 0; mask < (1 << kThrusterCount); ++mask) {
    ThrusterAllocator allocator(layout);
    ThrustVector efficiency = ThrustVector::Ones();
    for (int i = 0; i < kThrusterCount; ++i) {
      if (mask & (1 << i)) efficiency[i] = 0.0;
    }
    allocator.set_thruster_efficiency(efficiency);
    const ConfigurationMatrix b_eff = allocator.effective_configuration();
    const Eigen::CompleteOrthogonalDecomposition<DynamicMatrix> cod{DynamicMatrix(b_eff)};
    const DynamicMatrix projector = b_eff * cod.pseudoInverse();
    const bool full_rank = cod.rank() == kDof;
    for (int k = 0; k < 20; ++k) {
      const Vector6d tau = random_wrench(rng, std::pow(10.0, log_magnitude(rng)));
      const Vector6d projected = projector * tau;
      const AllocationResult r = allocator.allocate(tau);
      for (int i = 0; i < kThrusterCount; ++i) {
        if (efficiency[i] == 0.0) {
          ASSERT_EQ(r.thrust[i], 0.0) << "mask " << mask;
          ASSERT_FALSE(r.saturated[i]);
        }
      }
      ASSERT_TRUE(within_limits(r.thrust, layout.max_thrust)) << "mask " << mask;
      ASSERT_LT((b_eff * r.thrust - r.achieved_wrench).cwiseAbs().maxCoeff(), kWrenchTol);
      ASSERT_LT((r.achieved_wrench - r.scale * projected).cwiseAbs().maxCoeff(), kWrenchTol)
          << "mask " << mask << " wrench " << k;
      ASSERT_GT(r.scale, 0.0);
      ASSERT_LE(r.scale, 1.0);
      if (r.scale < 1.0) {
        ASSERT_FALSE(r.reachable);
        bool any_saturated = false;
        for (bool s : r.saturated) any_saturated = any_saturated || s;
        ASSERT_TRUE(any_saturated) << "mask " << mask;
      }
      if (full_rank) {
        const double expected_scale = reachable_scale(b_eff, layout.max_thrust, tau);
        ASSERT_NEAR(r.scale, expected_scale, kScaleRelTol * expected_scale) << "mask " << mask;
        ASSERT_EQ(r.reachable, expected_scale == 1.0);
      } else {
        ASSERT_FALSE(r.reachable) << "mask " << mask;  // a random τ is never inside the range
      }
    }
  }
}

// Proves efficiencies outside [0, 1] (or NaN) are rejected and leave the previous health intact.
TEST(ThrusterAllocatorTest, InvalidEfficiencyIsRejected) {
  ThrusterAllocator allocator(paper_layout());
  ThrustVector weak = ThrustVector::Ones();
  weak[3] = 0.5;
  allocator.set_thruster_efficiency(weak);
  for (double bad : {-0.1, 1.1, std::nan("")}) {
    ThrustVector efficiency = ThrustVector::Ones();
    efficiency[2] = bad;
    EXPECT_THROW(allocator.set_thruster_efficiency(efficiency), std::invalid_argument) << bad;
    EXPECT_EQ(allocator.thruster_efficiency(), weak);
  }
  try {
    ThrustVector efficiency = ThrustVector::Ones();
    efficiency[2] = 1.5;
    allocator.set_thruster_efficiency(efficiency);
    ADD_FAILURE() << "efficiency 1.5 was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("thruster 3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("1.5"), std::string::npos) << e.what();
  }
}

// Proves a layout that cannot reach all six degrees of freedom, or has a non-positive limit, is
// rejected at construction (all thrusters vertical: no surge, sway or yaw).
TEST(ThrusterAllocatorTest, InvalidLayoutIsRejected) {
  ThrusterLayout flat = paper_layout();
  for (auto& d : flat.direction) d = Vector3d(0.0, 0.0, 1.0);
  EXPECT_THROW(ThrusterAllocator{flat}, std::invalid_argument);
  ThrusterLayout no_limit = paper_layout();
  no_limit.max_thrust[5] = 0.0;
  EXPECT_THROW(ThrusterAllocator{no_limit}, std::invalid_argument);
}

// Proves restoring full health after a failure restores the nominal allocation bit for bit.
TEST(ThrusterAllocatorTest, RestoringHealthRestoresNominalAllocation) {
  ThrusterAllocator allocator(paper_layout());
  Vector6d tau;
  tau << 9000.0, 4000.0, -6000.0, 2000.0, 3000.0, -5000.0;
  const AllocationResult nominal = allocator.allocate(tau);
  ThrustVector efficiency = ThrustVector::Ones();
  efficiency[2] = 0.0;
  allocator.set_thruster_efficiency(efficiency);
  allocator.set_thruster_efficiency(ThrustVector::Ones());
  const AllocationResult restored = allocator.allocate(tau);
  EXPECT_EQ(restored.thrust, nominal.thrust);
  EXPECT_EQ(restored.scale, nominal.scale);
}

// Proves allocate() is deterministic: repeated calls give bit-identical results.
TEST(ThrusterAllocatorTest, AllocationIsDeterministic) {
  const ThrusterAllocator allocator(paper_layout());
  std::mt19937 rng(3);
  for (int n = 0; n < 50; ++n) {
    const Vector6d tau = random_wrench(rng, n * 1000.0);
    const AllocationResult a = allocator.allocate(tau);
    const AllocationResult b = allocator.allocate(tau);
    EXPECT_EQ(std::memcmp(a.thrust.data(), b.thrust.data(), sizeof(double) * kThrusterCount), 0);
    EXPECT_EQ(a.scale, b.scale);
    EXPECT_EQ(a.saturated, b.saturated);
  }
}

// Proves allocate() never touches the heap (counting every malloc-family call, which operator
// new and Eigen's dynamic storage both reach) on reachable, saturating, out-of-reach and
// failed-thruster cases, and that the counter does see a new, a std::vector and a VectorXd.
TEST(ThrusterAllocatorTest, AllocateDoesNotAllocate) {
  if (!test_support::counts_allocations()) GTEST_SKIP() << "allocation counting needs glibc";
  ThrusterAllocator allocator(paper_layout());
  ThrusterAllocator failed(paper_layout());
  ThrustVector efficiency = ThrustVector::Ones();
  efficiency[4] = 0.0;
  efficiency[6] = 0.0;
  failed.set_thruster_efficiency(efficiency);
  std::mt19937 rng(11);
  std::array<Vector6d, 64> wrenches;
  for (int n = 0; n < 64; ++n) wrenches[n] = random_wrench(rng, 500.0 * n);
  double sink = 0.0;
  const long before = test_support::allocation_count();
  for (const Vector6d& tau : wrenches) {
    sink += allocator.allocate(tau).thrust.sum();
    sink += failed.allocate(tau).thrust.sum();
  }
  const long after = test_support::allocation_count();
  EXPECT_EQ(after - before, 0);
  EXPECT_TRUE(std::isfinite(sink));
  test_support::expect_counter_sees_new_vector_and_eigen();
}

// Proves a non-finite wrench is answered with zero thrust, scale 0 and reachable = false.
TEST(ThrusterAllocatorTest, NonFiniteWrenchGivesZeroThrust) {
  const ThrusterAllocator allocator(paper_layout());
  Vector6d tau = Vector6d::Zero();
  tau[1] = std::numeric_limits<double>::quiet_NaN();
  const AllocationResult r = allocator.allocate(tau);
  EXPECT_TRUE(r.thrust.isZero(0.0));
  EXPECT_EQ(r.scale, 0.0);
  EXPECT_FALSE(r.reachable);
}

}  // namespace
}  // namespace rovsim
