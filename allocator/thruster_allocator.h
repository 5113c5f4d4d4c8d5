// Least-thrust allocation of a body wrench over the eight thrusters (DESIGN.md §5).
//
// Given τ (6), find thrusts f (8) with B_eff f = τ, |f_i| <= f_max,i and ‖f‖₂ least, where
// B_eff = B · diag(efficiency) (a weakened thruster delivers e_i per newton commanded; a failed
// one, e_i = 0, is held at zero). When τ is out of reach the allocator keeps its direction: it
// returns the largest reachable α·τ (0 <= α < 1), again with least thrust, never a clipped
// thrust vector whose wrench points elsewhere.
//
// Rank-deficient B_eff (failures that remove a degree of freedom, e.g. both vertical thrusters
// on one side gone, which ties roll to heave): τ is first replaced by its least-squares
// projection P·τ onto range(B_eff), P = B_eff B_eff⁺ (Euclidean in the mixed N / N·m units of
// the wrench), and the allocation above is applied to P·τ. Then `scale` refers to P·τ
// (achieved = α·P·τ) and `reachable` is false whenever P·τ ≠ τ, even if α = 1.
//
// Method (exact, non-iterative; the thruster count is fixed at eight):
//   f = α f₀ + N z with f₀ = B_eff⁺ τ and N (8×k, orthonormal) spanning the thrust vectors
//   that produce no wrench and leave failed thrusters at zero. The layout has rank 6, so
//   k = (active thrusters) − rank(B_eff) <= 2. f₀ ⟂ N, hence ‖f‖² = α²‖f₀‖² + ‖z‖².
//   * Largest α: the LP max α s.t. |α f₀,i + n_iᵀz| <= f_max,i. By LP duality its value is the
//     minimum over the (k+1)-subsets of thrusters of Σ_j f_max,j |(M⁻¹)₀ⱼ|, M the subset's rows
//     [f₀,i n_iᵀ]; the cofactors of M do not depend on τ, so 1/α is a maximum of |w_Tᵀ f₀|
//     over precomputed weight vectors w_T (56 three-term dot products for k = 2).
//   * Least norm at that α: the minimum-norm point of the polygon {z : |α f₀,i + n_iᵀz| <=
//     f_max,i}, found among z = 0, the feet of the perpendiculars onto each constraint line and
//     the pairwise intersections of constraint lines (precomputed 2×2 inverses).
// Worst case ~2000 flops (129 polygon candidates, 8 checks each); nothing allocates, nothing
// throws in allocate().
// A non-finite wrench yields zero thrust, scale 0, reachable = false.
#pragma once

#include <array>

#include "common/thruster_layout.h"
#include "common/types.h"

namespace rovsim {

struct AllocationResult {
  ThrustVector thrust = ThrustVector::Zero();   // [N] commands, |f_i| <= f_max,i always
  Vector6d achieved_wrench = Vector6d::Zero();  // [N, N·m] B_eff · thrust
  double scale = 1.0;  // α: achieved = α · requested (α·P·τ if rank < 6)
  std::array<bool, kThrusterCount> saturated{};  // thruster at its limit
  bool reachable = true;                         // the requested wrench was met in full
};

class ThrusterAllocator {
 public:
  // Throws std::invalid_argument if a max_thrust is not positive and finite or if the layout's
  // configuration matrix has rank < 6.
  explicit ThrusterAllocator(const ThrusterLayout& layout);

  // Thruster health: e_i in [0, 1]. Called when health changes, not per step.
  // Throws std::invalid_argument (naming the thruster and value) if some e_i is outside [0, 1]
  // or not finite; the previous efficiency is then kept.
  void set_thruster_efficiency(const ThrustVector& efficiency);
  const ThrustVector& thruster_efficiency() const { return efficiency_; }

  // Allocation-free; safe to call at the control rate.
  AllocationResult allocate(const Vector6d& wrench) const;

  const ConfigurationMatrix& effective_configuration() const { return effective_; }

 private:
  static constexpr int kMaxNullity = 2;  // 8 thrusters − rank 6, whatever fails
  // Subsets of k+1 thrusters (k <= 2) that bound the scale: C(8, 3) = 56.
  static constexpr int kMaxScaleBounds = 56;
  static constexpr int kMaxVertexPairs = kThrusterCount * (kThrusterCount - 1) / 2;  // 28

  using NullspaceBasis = Eigen::Matrix<double, kThrusterCount, kMaxNullity>;

  // One dual bound of the scale LP: α <= 1 / |Σ_j weight_j f₀[thruster_j]|.
  struct ScaleBound {
    std::array<int, 3> thruster{};
    Eigen::Vector3d weight = Eigen::Vector3d::Zero();
  };
  // The constraint line n_iᵀz = b has its foot of perpendicular at z = b · foot.
  struct LineFoot {
    int thruster = 0;
    Eigen::Vector2d foot = Eigen::Vector2d::Zero();
  };
  // The lines n_iᵀz = b_i, n_jᵀz = b_j meet at z = inverse · (b_i, b_j).
  struct LinePair {
    int first = 0;
    int second = 0;
    Eigen::Matrix2d inverse = Eigen::Matrix2d::Zero();
  };

  // Rebuilds every member below `effective_` from layout_ and efficiency_.
  void precompute();
  // Least-norm z with |α f₀,i + n_iᵀz| <= f_max,i for the active thrusters. If rounding leaves
  // no candidate feasible it scales α and z down by the worst violation ratio (stays on the ray).
  void least_norm_nullspace_step(const ThrustVector& f0, double* alpha, Eigen::Vector2d* z) const;
  // Largest |α f₀,i + n_iᵀz| / f_max,i over the active thrusters.
  double violation_ratio(const ThrustVector& scaled_f0, const Eigen::Vector2d& z) const;

  ThrusterLayout layout_;
  ThrustVector efficiency_ = ThrustVector::Ones();
  ConfigurationMatrix effective_;

  double rank_tolerance_ = 0.0;  // singular values below this count as zero (from B, not B_eff)
  int rank_ = kDof;              // rank of B_eff
  int nullity_ = 0;              // k: columns of nullspace_ in use (the rest are zero)
  Eigen::Matrix<double, kThrusterCount, kDof> pseudo_inverse_;  // B_eff⁺, failed rows zero
  NullspaceBasis nullspace_ = NullspaceBasis::Zero();           // N, failed rows zero
  std::array<int, kThrusterCount> active_{};                    // indices with e_i > 0
  int active_count_ = 0;

  std::array<ScaleBound, kMaxScaleBounds> scale_bounds_{};
  int scale_bound_count_ = 0;
  std::array<LineFoot, kThrusterCount> line_feet_{};
  int line_foot_count_ = 0;
  std::array<LinePair, kMaxVertexPairs> line_pairs_{};
  int line_pair_count_ = 0;
};

}  // namespace rovsim
