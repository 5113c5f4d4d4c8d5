// Tests of allocator/thruster_allocator.h: least-thrust allocation with asymmetric limits,
// failures, uncontrolled DOF and direction-keeping scaling of out-of-reach wrenches, on the
// paper layout and on random layouts of 4 to 16 thrusters (DESIGN.md §5).
//
// Reference quantities are computed here independently of the allocator's facet, polygon and
// LDP methods:
//   * the largest reachable scale α by a dense simplex (Bland's rule) on the LP
//     max α s.t. lo <= α f₀ + N w <= hi, α <= 1, with f₀ and N from a complete orthogonal
//     decomposition and an LU kernel (not the allocator's SVD and eigen-solver);
//   * least thrust by a first-order optimality certificate: f is the least-norm point of the
//     (convex) feasible set iff no direction d = N w keeping the active limits has fᵀd < 0, an LP
//     solved by the same simplex;
//   * for the paper layout also the zonotope facets (hyperplanes spanned by five columns) and the
//     separating normal they give beyond α.
#include "allocator/thruster_allocator.h"
#include "tests/support/sixteen_thrusters.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/allocation_counter.h"

namespace rovsim {
namespace {

constexpr double kWrenchTol = 1e-6;    // [N, N·m] B_eff f against the wrench it should meet
constexpr double kThrustTol = 1e-8;    // [N] thrust against an exact reference
constexpr double kScaleRelTol = 1e-9;  // relative error of α against the reference
constexpr double kBeyondReach = 1e-6;  // α·(1 + kBeyondReach)·τ must be unreachable
// A thruster within this of a limit counts as at the limit in the optimality certificate [N].
constexpr double kActiveTol = 1e-6;
// fᵀd >= −kDescentTol·‖f‖ for every admissible unit-box direction d: no descent left.
constexpr double kDescentTol = 1e-7;
constexpr double kSimplexEps = 1e-11;  // reduced costs and pivots below this are zero
constexpr double kMaxThrust = 5000.0;  // [N] DESIGN.md §5 default limit, both ways
constexpr int kRandomWrenches = 500;

using DynamicMatrix = Eigen::MatrixXd;
using DynamicVector = Eigen::VectorXd;

ThrusterLayout paper_layout() {
  return ThrusterLayout::paper_default();
}

// ---- Dense simplex (Bland's rule): max cᵀx s.t. A x <= b, x >= 0, with b >= 0 so that the
// slack basis is feasible. Returns the optimum (∞ if unbounded); x receives the point.
double simplex_max(const DynamicMatrix& a, const DynamicVector& b, const DynamicVector& c,
                   DynamicVector* x = nullptr) {
  const int m = static_cast<int>(a.rows());
  const int n = static_cast<int>(a.cols());
  DynamicMatrix t = DynamicMatrix::Zero(m + 1, n + m + 1);
  t.topLeftCorner(m, n) = a;
  t.block(0, n, m, m).setIdentity();
  t.col(n + m).head(m) = b;
  t.row(m).head(n) = -c.transpose();
  std::vector<int> basis(m);
  for (int i = 0; i < m; ++i) basis[i] = n + i;
  for (int iteration = 0; iteration < 100000; ++iteration) {
    int entering = -1;
    for (int j = 0; j < n + m; ++j) {
      if (t(m, j) < -kSimplexEps) {
        entering = j;  // Bland: the lowest index with a positive reduced gain
        break;
      }
    }
    if (entering < 0) break;
    int leaving = -1;
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < m; ++i) {
      if (t(i, entering) <= kSimplexEps) continue;
      const double ratio = t(i, n + m) / t(i, entering);
      if (ratio < best - 1e-15 ||
          (std::abs(ratio - best) <= 1e-15 && leaving >= 0 && basis[i] < basis[leaving])) {
        best = ratio;
        leaving = i;
      }
    }
    if (leaving < 0) return std::numeric_limits<double>::infinity();
    t.row(leaving) /= t(leaving, entering);
    for (int i = 0; i <= m; ++i) {
      if (i != leaving && t(i, entering) != 0.0) t.row(i) -= t(i, entering) * t.row(leaving);
    }
    basis[leaving] = entering;
  }
  if (x != nullptr) {
    *x = DynamicVector::Zero(n);
    for (int i = 0; i < m; ++i) {
      if (basis[i] < n) (*x)[basis[i]] = t(i, n + m);
    }
  }
  return t(m, n + m);
}

// The allocation problem over the active thrusters, rebuilt here from the effective matrix:
// rows in C only, f = α f₀ + N w with f₀ = B_C⁺ τ_C (COD) and N an orthonormal LU kernel.
struct Reference {
  std::vector<int> active;
  DynamicMatrix b_c;  // |C| × active
  DynamicMatrix pinv;
  DynamicMatrix n;  // active × k
  DynamicVector lo, hi;
  std::vector<int> rows;  // the controlled DOF
};

Reference make_reference(const ThrusterAllocator& allocator, const ThrusterLayout& layout) {
  Reference ref;
  const ConfigurationMatrix& b_eff = allocator.effective_configuration();
  for (int i = 0; i < layout.count(); ++i) {
    if (allocator.thruster_efficiency()[i] > 0.0) ref.active.push_back(i);
  }
  for (int row = 0; row < kDof; ++row) {
    if (layout.controlled[row]) ref.rows.push_back(row);
  }
  const int a = static_cast<int>(ref.active.size());
  ref.b_c = DynamicMatrix::Zero(ref.rows.size(), a);
  ref.lo.resize(a);
  ref.hi.resize(a);
  for (int p = 0; p < a; ++p) {
    for (std::size_t r = 0; r < ref.rows.size(); ++r) {
      ref.b_c(r, p) = b_eff(ref.rows[r], ref.active[p]);
    }
    ref.lo[p] = -layout.thrusters[ref.active[p]].max_reverse_n;
    ref.hi[p] = layout.thrusters[ref.active[p]].max_forward_n;
  }
  if (a == 0) return ref;
  Eigen::CompleteOrthogonalDecomposition<DynamicMatrix> cod(ref.b_c);
  cod.setThreshold(1e-9);
  ref.pinv = cod.pseudoInverse();
  Eigen::FullPivLU<DynamicMatrix> lu(ref.b_c);
  lu.setThreshold(1e-9);
  const DynamicMatrix kernel = lu.kernel();
  if (lu.rank() == a) {
    ref.n = DynamicMatrix::Zero(a, 0);
  } else {
    ref.n = Eigen::HouseholderQR<DynamicMatrix>(kernel).householderQ() *
            DynamicMatrix::Identity(a, kernel.cols());
  }
  return ref;
}

DynamicVector controlled_rows(const Reference& ref, const Vector6d& v) {
  DynamicVector out(ref.rows.size());
  for (std::size_t r = 0; r < ref.rows.size(); ++r) out[r] = v[ref.rows[r]];
  return out;
}

// Largest α in [0, 1] with α·Pτ_C reachable (simplex on the LP above; w scaled by kMaxThrust
// and each row by its limit, so that every entry is O(1)).
double reference_scale(const Reference& ref, const Vector6d& tau) {
  const int a = static_cast<int>(ref.active.size());
  if (a == 0) return 1.0;
  const int k = static_cast<int>(ref.n.cols());
  const DynamicVector f0 = ref.pinv * controlled_rows(ref, tau);
  DynamicMatrix lp = DynamicMatrix::Zero(2 * a + 1, 1 + 2 * k);
  DynamicVector rhs = DynamicVector::Ones(2 * a + 1);
  for (int p = 0; p < a; ++p) {
    for (const int side : {0, 1}) {
      const double sign = side == 0 ? 1.0 : -1.0;
      const double bound = side == 0 ? ref.hi[p] : -ref.lo[p];
      lp(2 * p + side, 0) = sign * f0[p] / bound;
      for (int c = 0; c < k; ++c) {
        lp(2 * p + side, 1 + c) = sign * kMaxThrust * ref.n(p, c) / bound;
        lp(2 * p + side, 1 + k + c) = -sign * kMaxThrust * ref.n(p, c) / bound;
      }
    }
  }
  lp(2 * a, 0) = 1.0;
  DynamicVector objective = DynamicVector::Zero(1 + 2 * k);
  objective[0] = 1.0;
  return std::min(1.0, simplex_max(lp, rhs, objective));
}

// Most negative fᵀd over directions d = N w with |d_i| <= 1 that keep every thruster at (within
// kActiveTol of) a limit from crossing it; 0 when f has least norm.
double steepest_descent(const Reference& ref, const ThrustVector& thrust) {
  const int a = static_cast<int>(ref.active.size());
  const int k = static_cast<int>(ref.n.cols());
  if (a == 0 || k == 0) return 0.0;
  DynamicVector f(a);
  for (int p = 0; p < a; ++p) f[p] = thrust[ref.active[p]];
  std::vector<std::pair<DynamicVector, double>> rows;
  for (int p = 0; p < a; ++p) {
    const DynamicVector np = ref.n.row(p).transpose();
    rows.push_back({np, 1.0});
    rows.push_back({-np, 1.0});
    if (f[p] >= ref.hi[p] - kActiveTol) rows.push_back({np, 0.0});
    if (f[p] <= ref.lo[p] + kActiveTol) rows.push_back({-np, 0.0});
  }
  DynamicMatrix lp(rows.size(), 2 * k);
  DynamicVector rhs(rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    lp.row(r).head(k) = rows[r].first.transpose();
    lp.row(r).tail(k) = -rows[r].first.transpose();
    rhs[r] = rows[r].second;
  }
  const DynamicVector gradient = ref.n.transpose() * f;  // fᵀN w = gradientᵀ w
  DynamicVector objective(2 * k);
  objective.head(k) = -gradient;
  objective.tail(k) = gradient;
  return -simplex_max(lp, rhs, objective);
}

// Checks one allocation against the reference: limits, failed thrusters at 0 N, the wrench
// B_eff f, the direction kept on the controlled rows (achieved_C = α·Pτ_C), α against the
// simplex, `reachable`, and least thrust (no descent direction).
void expect_optimal_allocation(const ThrusterAllocator& allocator, const ThrusterLayout& layout,
                               const Reference& ref, const Vector6d& tau, const std::string& what) {
  const AllocationResult r = allocator.allocate(tau);
  const int n = layout.count();
  ASSERT_EQ(r.thrust.size(), n) << what;
  ASSERT_EQ(r.saturated.size(), n) << what;
  for (int i = 0; i < n; ++i) {
    ASSERT_LE(r.thrust[i], layout.thrusters[i].max_forward_n) << what << " thruster " << i;
    ASSERT_GE(r.thrust[i], -layout.thrusters[i].max_reverse_n) << what << " thruster " << i;
    if (allocator.thruster_efficiency()[i] == 0.0) {
      ASSERT_EQ(r.thrust[i], 0.0) << what;
      ASSERT_FALSE(r.saturated[i]) << what;
    }
  }
  const Vector6d achieved = allocator.effective_configuration() * r.thrust;
  ASSERT_LT((achieved - r.achieved_wrench).cwiseAbs().maxCoeff(), kWrenchTol) << what;
  const double expected_scale = reference_scale(ref, tau);
  ASSERT_NEAR(r.scale, expected_scale, kScaleRelTol * std::max(expected_scale, 1e-3)) << what;
  DynamicVector target = DynamicVector::Zero(ref.rows.size());
  if (!ref.active.empty()) target = ref.b_c * (ref.pinv * controlled_rows(ref, tau));
  const double tolerance = kWrenchTol * std::max(1.0, tau.norm() / kMaxThrust);
  ASSERT_LT((controlled_rows(ref, r.achieved_wrench) - r.scale * target).cwiseAbs().maxCoeff(),
            tolerance)
      << what << "\n achieved " << r.achieved_wrench.transpose() << "\n alpha " << r.scale;
  const bool in_range =
      (target - controlled_rows(ref, tau)).norm() <= 1e-9 * std::max(1.0, tau.norm());
  if (expected_scale < 1.0 - 1e-6 || !in_range) {
    ASSERT_FALSE(r.reachable) << what;
  }
  if (expected_scale == 1.0 && in_range) {
    ASSERT_TRUE(r.reachable) << what;
  }
  if (r.scale < 1.0) {
    ASSERT_TRUE(r.saturated.any()) << what;
  }
  ASSERT_GE(steepest_descent(ref, r.thrust), -kDescentTol * std::max(1.0, r.thrust.norm()))
      << what << "\n thrust " << r.thrust.transpose();
}

// Random wrench direction with forces and moments of comparable size.
Vector6d random_wrench(std::mt19937& rng, double magnitude) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Vector6d tau;
  for (int i = 0; i < kDof; ++i) tau[i] = normal(rng);
  return magnitude * tau.normalized();
}

// Support function of the zonotope {B f : −r <= f <= F}: max over reachable w of λᵀw.
double support(const ConfigurationMatrix& b, const ThrusterLayout& layout, const Vector6d& lambda) {
  double h = 0.0;
  for (int i = 0; i < b.cols(); ++i) {
    const double d = b.col(i).dot(lambda);
    h += d > 0.0 ? d * layout.thrusters[i].max_forward_n : -d * layout.thrusters[i].max_reverse_n;
  }
  return h;
}

// Largest α in [0, 1] with α·τ in the zonotope (B of rank 6), from its facets: for each 5
// columns spanning a hyperplane with normal λ, every reachable wrench has λᵀw <= h(λ) and
// −λᵀw <= h(−λ), and these inequalities describe the zonotope. `normal` receives the λ (signed
// towards τ) of the binding facet.
double zonotope_scale(const ConfigurationMatrix& b, const ThrusterLayout& layout,
                      const Vector6d& tau, Vector6d* normal = nullptr) {
  const int n = static_cast<int>(b.cols());
  double gauge = 0.0;
  for (int mask = 0; mask < (1 << n); ++mask) {
    if (__builtin_popcount(mask) != kDof - 1) continue;
    DynamicMatrix columns(kDof, kDof - 1);
    int k = 0;
    for (int i = 0; i < n; ++i) {
      if (mask & (1 << i)) columns.col(k++) = b.col(i);
    }
    Eigen::FullPivLU<DynamicMatrix> lu(columns.transpose());
    lu.setThreshold(1e-10);
    if (lu.rank() != kDof - 1) continue;
    Vector6d lambda = lu.kernel().col(0).normalized();
    if (lambda.dot(tau) < 0.0) lambda = -lambda;
    const double value = lambda.dot(tau) / support(b, layout, lambda);
    if (value > gauge) {
      gauge = value;
      if (normal != nullptr) *normal = lambda;
    }
  }
  return gauge > 1.0 ? 1.0 / gauge : 1.0;
}

// A random layout of n thrusters: positions in a 3 m × 2 m × 1 m box, random unit directions,
// forward limits 2000–6000 N, reverse 1000–6000 N; `controlled` = the DOF it reaches.
ThrusterLayout random_layout(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> forward(2000.0, 6000.0);
  std::uniform_real_distribution<double> reverse(1000.0, 6000.0);
  ThrusterLayout layout;
  for (int i = 0; i < n; ++i) {
    layout.thrusters.push_back({Vector3d(1.5 * unit(rng), unit(rng), 0.5 * unit(rng)),
                                Vector3d(unit(rng), unit(rng), unit(rng)).normalized(),
                                forward(rng), reverse(rng)});
  }
  layout.controlled = ThrusterLayout::reachable_dof(layout.configuration_matrix());
  return layout;
}

// BlueROV2 (standard): four vectored horizontal thrusters in the plane of the CG, two vertical
// ones on the centreline abeam. Nothing makes pitch torque: rank 5, pitch uncontrolled.
ThrusterLayout bluerov2_layout() {
  const double c = std::sqrt(0.5);
  ThrusterLayout layout;
  layout.thrusters = {{Vector3d(0.156, 0.111, 0.0), Vector3d(c, -c, 0.0), 40.0, 30.0},
                      {Vector3d(0.156, -0.111, 0.0), Vector3d(c, c, 0.0), 40.0, 30.0},
                      {Vector3d(-0.156, 0.111, 0.0), Vector3d(c, c, 0.0), 40.0, 30.0},
                      {Vector3d(-0.156, -0.111, 0.0), Vector3d(c, -c, 0.0), 40.0, 30.0},
                      {Vector3d(0.0, 0.218, 0.0), Vector3d(0.0, 0.0, 1.0), 40.0, 30.0},
                      {Vector3d(0.0, -0.218, 0.0), Vector3d(0.0, 0.0, 1.0), 40.0, 30.0}};
  layout.controlled = all_dof();
  layout.controlled[4] = false;  // pitch
  return layout;
}

// Proves a zero wrench gives zero thrust, nothing saturated, α = 1.
TEST(ThrusterAllocatorTest, ZeroWrenchGivesZeroThrust) {
  const ThrusterAllocator allocator(paper_layout());
  const AllocationResult r = allocator.allocate(Vector6d::Zero());
  EXPECT_EQ(r.thrust.size(), 8);
  EXPECT_TRUE(r.thrust.isZero(0.0)) << r.thrust.transpose();
  EXPECT_TRUE(r.achieved_wrench.isZero(0.0));
  EXPECT_EQ(r.scale, 1.0);
  EXPECT_TRUE(r.reachable);
  EXPECT_FALSE(r.saturated.any());
}

// Proves that a wrench whose pseudo-inverse thrust is inside the limits gets exactly B⁺τ, the
// least-norm solution of B f = τ (no limit active, so nothing else can do better).
TEST(ThrusterAllocatorTest, UnconstrainedWrenchGetsPseudoInverseThrust) {
  const ThrusterLayout layout = paper_layout();
  const ThrusterAllocator allocator(layout);
  const DynamicMatrix b = layout.configuration_matrix();
  Vector6d tau;
  tau << 3000.0, -1500.0, 2000.0, 400.0, -800.0, 1200.0;                               // [N, N·m]
  const DynamicVector expected = b.transpose() * (b * b.transpose()).inverse() * tau;  // B⁺τ
  ASSERT_LT(expected.cwiseAbs().maxCoeff(), kMaxThrust);  // precondition: unconstrained
  const AllocationResult r = allocator.allocate(tau);
  EXPECT_LT((DynamicVector(r.thrust) - expected).cwiseAbs().maxCoeff(), kThrustTol);
  EXPECT_LT((r.achieved_wrench - tau).cwiseAbs().maxCoeff(), kWrenchTol);
  EXPECT_TRUE(r.reachable);
  EXPECT_EQ(r.scale, 1.0);
}

// Proves that reachable wrenches (random directions at 0.1–0.9999 of the simplex reference
// scale) are met exactly, within limits, with scale 1, reachable = true and least thrust.
TEST(ThrusterAllocatorTest, ReachableRandomWrenchesAreMetWithLeastThrust) {
  const ThrusterLayout layout = paper_layout();
  const ThrusterAllocator allocator(layout);
  const Reference ref = make_reference(allocator, layout);
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> fraction(0.1, 0.9999);
  for (int n = 0; n < kRandomWrenches; ++n) {
    const Vector6d big = random_wrench(rng, 1e6);  // far beyond reach: its scale is < 1
    const Vector6d tau = fraction(rng) * reference_scale(ref, big) * big;
    expect_optimal_allocation(allocator, layout, ref, tau, "wrench " + std::to_string(n));
    const AllocationResult r = allocator.allocate(tau);
    ASSERT_TRUE(r.reachable);
    ASSERT_EQ(r.scale, 1.0);
    ASSERT_LT((r.achieved_wrench - tau).cwiseAbs().maxCoeff(), kWrenchTol);
    if (HasFatalFailure()) return;
  }
}

// Proves an out-of-reach wrench keeps its direction at the zonotope-facet scale, and that
// α·(1 + 1e-6)·τ is provably unreachable (the binding facet normal λ has λᵀ α(1 + 1e-6)τ > h(λ)
// >= λᵀ B f for every feasible f).
TEST(ThrusterAllocatorTest, OutOfReachWrenchKeepsDirectionAtMaximalScale) {
  const ThrusterLayout layout = paper_layout();
  const ThrusterAllocator allocator(layout);
  const ConfigurationMatrix b = layout.configuration_matrix();
  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> excess(1.01, 5.0);
  for (int n = 0; n < kRandomWrenches; ++n) {
    const Vector6d big = random_wrench(rng, 1e6);
    Vector6d lambda = Vector6d::Zero();
    const Vector6d tau = excess(rng) * zonotope_scale(b, layout, big) * big;
    const double expected_scale = zonotope_scale(b, layout, tau, &lambda);
    const AllocationResult r = allocator.allocate(tau);
    ASSERT_FALSE(r.reachable);
    ASSERT_LT(r.scale, 1.0);
    ASSERT_NEAR(r.scale, expected_scale, kScaleRelTol * expected_scale) << "wrench " << n;
    ASSERT_LT((r.achieved_wrench - r.scale * tau).cwiseAbs().maxCoeff(), kWrenchTol);
    ASSERT_TRUE(r.saturated.any());
    const Vector6d beyond = r.scale * (1.0 + kBeyondReach) * tau;
    ASSERT_GT(lambda.dot(beyond), support(b, layout, lambda));
  }
}

// Proves the thrust for an out-of-reach τ is the least-norm allocation of α·τ itself: asking
// for α·τ directly gives the same thrust, and no admissible direction reduces it.
TEST(ThrusterAllocatorTest, OutOfReachThrustHasLeastNorm) {
  const ThrusterLayout layout = paper_layout();
  const ThrusterAllocator allocator(layout);
  const Reference ref = make_reference(allocator, layout);
  std::mt19937 rng(99);
  for (int n = 0; n < 100; ++n) {
    const Vector6d tau = random_wrench(rng, 5e4);
    const AllocationResult r = allocator.allocate(tau);
    ASSERT_FALSE(r.reachable);
    expect_optimal_allocation(allocator, layout, ref, tau, "wrench " + std::to_string(n));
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
  ThrustVector expected(8);
  expected << kMaxThrust, kMaxThrust, kMaxThrust, kMaxThrust, 0.0, 0.0, 0.0, 0.0;
  EXPECT_LT((r.thrust - expected).cwiseAbs().maxCoeff(), kThrustTol) << r.thrust.transpose();
  EXPECT_LT((r.achieved_wrench - r.scale * tau).cwiseAbs().maxCoeff(), kWrenchTol);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(r.saturated[i], i < 4) << i;
}

// Proves a failed horizontal thruster (e_1 = 0) is commanded exactly 0 N and not flagged
// saturated, while a moderate wrench is still met exactly by the other seven; with one
// horizontal thruster left out, thrusters 2–4 are the unique solution of the X, Y, N rows.
TEST(ThrusterAllocatorTest, FailedHorizontalThrusterIsHeldAtZero) {
  const ThrusterLayout layout = paper_layout();
  ThrusterAllocator allocator(layout);
  ThrustVector efficiency = ThrustVector::Ones(8);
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
  // Rows X (0), Y (1), N (5) of columns 2–4 (indices 1–3).
  Eigen::Matrix3d horizontal;
  horizontal << b(0, 1), b(0, 2), b(0, 3), b(1, 1), b(1, 2), b(1, 3), b(5, 1), b(5, 2), b(5, 3);
  const Eigen::Vector3d expected = horizontal.inverse() * Eigen::Vector3d(tau[0], tau[1], tau[5]);
  EXPECT_LT((r.thrust.segment<3>(1) - expected).cwiseAbs().maxCoeff(), kThrustTol);
}

// Proves that with a failed thruster, or weakened ones (e = 0.5, 0.8: B_eff = B·diag(e)), random
// wrenches in and out of reach keep every invariant against the simplex reference.
TEST(ThrusterAllocatorTest, FailedAndWeakenedThrustersMatchReference) {
  const ThrusterLayout layout = paper_layout();
  std::mt19937 rng(5);
  for (int pattern = 0; pattern < 2; ++pattern) {
    ThrusterAllocator allocator(layout);
    ThrustVector efficiency = ThrustVector::Ones(8);
    if (pattern == 0) {
      efficiency[0] = 0.0;
    } else {
      efficiency[1] = 0.5;
      efficiency[6] = 0.8;
    }
    allocator.set_thruster_efficiency(efficiency);
    const ConfigurationMatrix b_eff = layout.configuration_matrix() * efficiency.asDiagonal();
    EXPECT_TRUE(allocator.effective_configuration().isApprox(b_eff, 1e-15));
    const Reference ref = make_reference(allocator, layout);
    for (int n = 0; n < 200; ++n) {
      const Vector6d tau = random_wrench(rng, n % 2 == 0 ? 3e3 : 4e4);
      expect_optimal_allocation(
          allocator, layout, ref, tau,
          "pattern " + std::to_string(pattern) + " wrench " + std::to_string(n));
      if (HasFatalFailure()) return;
    }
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
  ThrustVector efficiency = ThrustVector::Ones(8);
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

// Proves the invariants for all 256 failure patterns of the paper layout (including all
// thrusters failed), with projection onto range(B_eff) where failures lose rank, against the
// simplex reference: limits, failed at 0 N, achieved = α·Pτ, α, reachable, least thrust.
TEST(ThrusterAllocatorTest, EveryFailurePatternMatchesReference) {
  const ThrusterLayout layout = paper_layout();
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> log_magnitude(2.0, 4.7);
  for (int mask = 0; mask < 256; ++mask) {
    ThrusterAllocator allocator(layout);
    ThrustVector efficiency = ThrustVector::Ones(8);
    for (int i = 0; i < 8; ++i) {
      if (mask & (1 << i)) efficiency[i] = 0.0;
    }
    allocator.set_thruster_efficiency(efficiency);
    const Reference ref = make_reference(allocator, layout);
    for (int k = 0; k < 10; ++k) {
      const Vector6d tau = random_wrench(rng, std::pow(10.0, log_magnitude(rng)));
      expect_optimal_allocation(allocator, layout, ref, tau,
                                "mask " + std::to_string(mask) + " wrench " + std::to_string(k));
      if (HasFatalFailure()) return;
    }
  }
}

// Proves random layouts of 4 to 12 thrusters (random positions and directions, asymmetric
// limits; nullity 0 to 8, so both the polygon search and LDP), healthy and with a failed
// thruster, match the simplex reference in α and have least thrust, in and out of reach.
TEST(ThrusterAllocatorTest, RandomLayoutsMatchReference) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> log_magnitude(2.0, 5.0);
  int layouts = 0;
  for (int attempt = 0; layouts < 60 && attempt < 10000; ++attempt) {
    const int n = kMinThrusters + attempt % 9;  // 4 … 12
    const ThrusterLayout layout = random_layout(rng, n);
    ASSERT_NO_THROW(layout.validate());
    ++layouts;
    ThrusterAllocator allocator(layout);
    if (layouts % 3 == 0) {
      ThrustVector efficiency = ThrustVector::Ones(n);
      efficiency[layouts % n] = 0.0;
      allocator.set_thruster_efficiency(efficiency);
    }
    const Reference ref = make_reference(allocator, layout);
    for (int k = 0; k < 25; ++k) {
      const Vector6d tau = random_wrench(rng, std::pow(10.0, log_magnitude(rng)));
      expect_optimal_allocation(allocator, layout, ref, tau,
                                "layout " + std::to_string(layouts) + " (" + std::to_string(n) +
                                    " thrusters) wrench " + std::to_string(k));
      if (HasFatalFailure()) return;
    }
  }
  EXPECT_EQ(layouts, 60);
}

// Proves rank-deficient layouts are handled: parallel columns (a thruster duplicated along its
// own axis, so two identical columns of B), a planar layout (all thrusters horizontal at the
// CG's depth: rank 3, only surge, sway and yaw controlled) and planar-plus-parallel, against the
// simplex reference.
TEST(ThrusterAllocatorTest, RankDeficientLayoutsMatchReference) {
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> log_magnitude(1.5, 4.5);
  for (int trial = 0; trial < 24; ++trial) {
    const int n = 5 + trial % 6;
    ThrusterLayout layout = random_layout(rng, n);
    if (trial % 3 != 1) {  // parallel columns: thruster 2 is thruster 1 moved along d_1
      layout.thrusters[1] = layout.thrusters[0];
      layout.thrusters[1].position += 0.3 * layout.thrusters[0].direction;
      layout.thrusters[1].max_reverse_n = 1500.0;
    }
    if (trial % 3 != 0) {  // planar: directions in the xy plane, positions at z = 0
      for (Thruster& t : layout.thrusters) {
        t.direction.z() = 0.0;
        t.direction.normalize();
        t.position.z() = 0.0;
      }
    }
    layout.controlled = ThrusterLayout::reachable_dof(layout.configuration_matrix());
    ASSERT_NO_THROW(layout.validate()) << "trial " << trial;
    const ThrusterAllocator allocator(layout);
    const Reference ref = make_reference(allocator, layout);
    for (int k = 0; k < 25; ++k) {
      const Vector6d tau = random_wrench(rng, std::pow(10.0, log_magnitude(rng)));
      expect_optimal_allocation(allocator, layout, ref, tau,
                                "trial " + std::to_string(trial) + " wrench " + std::to_string(k));
      if (HasFatalFailure()) return;
    }
  }
}

// Proves a layout lacking pitch (BlueROV2) ignores the pitch row of the request: the same
// thrust with or without a pitch moment, the other five rows met in full (reachable), the
// achieved pitch reported as B_eff f gives it (0 here), and the reference matched.
TEST(ThrusterAllocatorTest, UncontrolledPitchIsIgnored) {
  const ThrusterLayout layout = bluerov2_layout();
  ASSERT_NO_THROW(layout.validate());
  const ThrusterAllocator allocator(layout);
  Vector6d tau;
  tau << 20.0, -10.0, 15.0, 2.0, 0.0, -3.0;  // [N, N·m]
  const AllocationResult without = allocator.allocate(tau);
  tau[4] = 7.0;  // pitch moment the layout cannot make
  const AllocationResult with = allocator.allocate(tau);
  EXPECT_EQ(with.thrust, without.thrust);
  EXPECT_TRUE(with.reachable);
  EXPECT_EQ(with.scale, 1.0);
  for (int row : {0, 1, 2, 3, 5}) EXPECT_NEAR(with.achieved_wrench[row], tau[row], kWrenchTol);
  EXPECT_NEAR(with.achieved_wrench[4], 0.0, kWrenchTol);
  const Reference ref = make_reference(allocator, layout);
  std::mt19937 rng(6);
  for (int k = 0; k < 200; ++k) {
    expect_optimal_allocation(allocator, layout, ref, random_wrench(rng, k % 2 ? 30.0 : 300.0),
                              "wrench " + std::to_string(k));
    if (HasFatalFailure()) return;
  }
}

// Proves the 16-thruster layout (nullity 10: wrench-side facets and LDP), healthy and with two
// failed thrusters, matches the simplex reference in and out of reach.
TEST(ThrusterAllocatorTest, SixteenThrustersMatchReference) {
  const ThrusterLayout layout = sixteen_thruster_layout();
  std::mt19937 rng(16);
  std::uniform_real_distribution<double> log_magnitude(3.0, 5.0);
  for (int pattern = 0; pattern < 2; ++pattern) {
    ThrusterAllocator allocator(layout);
    if (pattern == 1) {
      ThrustVector efficiency = ThrustVector::Ones(16);
      efficiency[2] = 0.0;
      efficiency[11] = 0.3;
      efficiency[12] = 0.0;
      allocator.set_thruster_efficiency(efficiency);
    }
    const Reference ref = make_reference(allocator, layout);
    for (int k = 0; k < 60; ++k) {
      expect_optimal_allocation(
          allocator, layout, ref, random_wrench(rng, std::pow(10.0, log_magnitude(rng))),
          "pattern " + std::to_string(pattern) + " wrench " + std::to_string(k));
      if (HasFatalFailure()) return;
    }
  }
}

// Proves efficiencies outside [0, 1], NaN or of the wrong size are rejected with a message
// naming the thruster and value (or the sizes), and leave the previous health intact.
TEST(ThrusterAllocatorTest, InvalidEfficiencyIsRejected) {
  ThrusterAllocator allocator(paper_layout());
  ThrustVector weak = ThrustVector::Ones(8);
  weak[3] = 0.5;
  allocator.set_thruster_efficiency(weak);
  for (double bad : {-0.1, 1.1, std::nan("")}) {
    ThrustVector efficiency = ThrustVector::Ones(8);
    efficiency[2] = bad;
    EXPECT_THROW(allocator.set_thruster_efficiency(efficiency), std::invalid_argument) << bad;
    EXPECT_EQ(allocator.thruster_efficiency(), weak);
  }
  try {
    ThrustVector efficiency = ThrustVector::Ones(8);
    efficiency[2] = 1.5;
    allocator.set_thruster_efficiency(efficiency);
    ADD_FAILURE() << "efficiency 1.5 was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("thruster 3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("1.5"), std::string::npos) << e.what();
  }
  try {
    allocator.set_thruster_efficiency(ThrustVector::Ones(7));
    ADD_FAILURE() << "seven efficiencies for eight thrusters were accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("7 entries"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("8 thrusters"), std::string::npos) << e.what();
  }
  EXPECT_EQ(allocator.thruster_efficiency(), weak);
}

// Proves layouts that ThrusterLayout::validate() refuses are rejected at construction: all
// thrusters vertical (no surge, sway or yaw, none listed uncontrolled), a zero limit, three
// thrusters.
TEST(ThrusterAllocatorTest, InvalidLayoutIsRejected) {
  ThrusterLayout flat = paper_layout();
  for (Thruster& t : flat.thrusters) t.direction = Vector3d(0.0, 0.0, 1.0);
  EXPECT_THROW(ThrusterAllocator{flat}, std::invalid_argument);
  ThrusterLayout no_limit = paper_layout();
  no_limit.thrusters[5].max_reverse_n = 0.0;
  EXPECT_THROW(ThrusterAllocator{no_limit}, std::invalid_argument);
  ThrusterLayout three = paper_layout();
  three.thrusters.resize(3);
  EXPECT_THROW(ThrusterAllocator{three}, std::invalid_argument);
}

// Proves restoring full health after a failure restores the nominal allocation bit for bit.
TEST(ThrusterAllocatorTest, RestoringHealthRestoresNominalAllocation) {
  for (const ThrusterLayout& layout : {paper_layout(), sixteen_thruster_layout()}) {
    ThrusterAllocator allocator(layout);
    Vector6d tau;
    tau << 9000.0, 4000.0, -6000.0, 2000.0, 3000.0, -5000.0;
    const AllocationResult nominal = allocator.allocate(tau);
    ThrustVector efficiency = ThrustVector::Ones(layout.count());
    efficiency[2] = 0.0;
    allocator.set_thruster_efficiency(efficiency);
    allocator.set_thruster_efficiency(ThrustVector::Ones(layout.count()));
    const AllocationResult restored = allocator.allocate(tau);
    EXPECT_EQ(restored.thrust, nominal.thrust);
    EXPECT_EQ(restored.scale, nominal.scale);
  }
}

// Proves allocate() is deterministic: repeated calls give bit-identical results.
TEST(ThrusterAllocatorTest, AllocationIsDeterministic) {
  const ThrusterAllocator allocator(paper_layout());
  std::mt19937 rng(3);
  for (int n = 0; n < 50; ++n) {
    const Vector6d tau = random_wrench(rng, n * 1000.0);
    const AllocationResult a = allocator.allocate(tau);
    const AllocationResult b = allocator.allocate(tau);
    EXPECT_EQ(std::memcmp(a.thrust.data(), b.thrust.data(), sizeof(double) * 8), 0);
    EXPECT_EQ(a.scale, b.scale);
    EXPECT_EQ(a.saturated, b.saturated);
  }
}

// Proves allocate() never touches the heap (counting every malloc-family call, which operator
// new and Eigen's dynamic storage both reach) for 8 and 16 thrusters on reachable, saturating,
// out-of-reach and failed-thruster cases, and that the counter does see a new, a std::vector and
// a VectorXd.
TEST(ThrusterAllocatorTest, AllocateDoesNotAllocate) {
  if (!test_support::counts_allocations()) GTEST_SKIP() << "allocation counting needs glibc";
  for (const ThrusterLayout& layout : {paper_layout(), sixteen_thruster_layout()}) {
    ThrusterAllocator allocator(layout);
    ThrusterAllocator failed(layout);
    ThrustVector efficiency = ThrustVector::Ones(layout.count());
    efficiency[4] = 0.0;
    efficiency[6] = 0.0;
    failed.set_thruster_efficiency(efficiency);
    std::mt19937 rng(11);
    std::array<Vector6d, 64> wrenches;
    for (int n = 0; n < 64; ++n) wrenches[n] = random_wrench(rng, 800.0 * n);
    double sink = 0.0;
    const long before = test_support::allocation_count();
    for (const Vector6d& tau : wrenches) {
      sink += allocator.allocate(tau).thrust.sum();
      sink += failed.allocate(tau).thrust.sum();
    }
    const long after = test_support::allocation_count();
    EXPECT_EQ(after - before, 0) << layout.count() << " thrusters";
    EXPECT_TRUE(std::isfinite(sink));
  }
  test_support::expect_counter_sees_new_vector_and_eigen();
}

// Proves a non-finite wrench is answered with zero thrust (of the layout's size), scale 0 and
// reachable = false.
TEST(ThrusterAllocatorTest, NonFiniteWrenchGivesZeroThrust) {
  const ThrusterAllocator allocator(paper_layout());
  for (const double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    Vector6d tau = Vector6d::Zero();
    tau[1] = bad;
    const AllocationResult r = allocator.allocate(tau);
    EXPECT_EQ(r.thrust.size(), 8);
    EXPECT_TRUE(r.thrust.isZero(0.0));
    EXPECT_EQ(r.scale, 0.0);
    EXPECT_FALSE(r.reachable);
    EXPECT_FALSE(r.saturated.any());
  }
}

}  // namespace
}  // namespace rovsim
