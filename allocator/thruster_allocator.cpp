#include "allocator/thruster_allocator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace rovsim {
namespace {

using Matrix8d = Eigen::Matrix<double, kThrusterCount, kThrusterCount>;

// Singular values of B below kRankTolerance·σ₁(B) count as zero. B has O(1) entries (unit
// directions, lever arms of about a metre), so this only flags a layout that is singular.
constexpr double kRankTolerance = 1e-9;
// Nullspace rows have norm <= 1 (orthonormal columns); cofactors and cross products below this
// are rounding noise of an exactly parallel configuration (e.g. the four horizontal thrusters).
constexpr double kDegenerate = 1e-9;
// A candidate may exceed f_max by this fraction (rounding at the vertex of a degenerate polygon);
// the final thrust is clamped to the limit, which moves the wrench by at most ~1e-10·f_max.
constexpr double kFeasibilityTolerance = 1e-10;
// A wrench whose scale bound exceeds 1 by no more than this counts as reachable (α = 1).
constexpr double kScaleTolerance = 1e-12;
// |f_i| >= (1 − kSaturationTolerance)·f_max,i reports thruster i as saturated.
constexpr double kSaturationTolerance = 1e-9;
// Rank-deficient B_eff: τ is in range if ‖τ − Pτ‖ <= kRangeTolerance·max(‖τ‖, 1 N).
constexpr double kRangeTolerance = 1e-9;

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

std::string describe(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

}  // namespace

ThrusterAllocator::ThrusterAllocator(const ThrusterLayout& layout) : layout_(layout) {
  for (int i = 0; i < kThrusterCount; ++i) {
    const double max_thrust = layout_.max_thrust[i];
    if (!(std::isfinite(max_thrust) && max_thrust > 0.0)) {
      throw std::invalid_argument("ThrusterAllocator: max_thrust[" + std::to_string(i) +
                                  "] (thruster " + std::to_string(i + 1) +
                                  ") = " + describe(max_thrust) + " N must be positive and finite");
    }
  }
  const ConfigurationMatrix b = layout_.configuration_matrix();
  if (!b.allFinite()) {
    throw std::invalid_argument("ThrusterAllocator: configuration matrix is not finite");
  }
  const Eigen::JacobiSVD<ConfigurationMatrix> svd(b);
  const Vector6d& sigma = svd.singularValues();
  rank_tolerance_ = kRankTolerance * sigma(0);
  if (!(sigma(kDof - 1) > rank_tolerance_)) {
    throw std::invalid_argument("ThrusterAllocator: configuration matrix has rank < 6 (sigma_6 = " +
                                describe(sigma(kDof - 1)) + ", sigma_1 = " + describe(sigma(0)) +
                                "); every degree of freedom must be reachable");
  }
  precompute();
}

void ThrusterAllocator::set_thruster_efficiency(const ThrustVector& efficiency) {
  for (int i = 0; i < kThrusterCount; ++i) {
    const double e = efficiency[i];
    if (!(e >= 0.0 && e <= 1.0)) {  // also rejects NaN
      throw std::invalid_argument("ThrusterAllocator: efficiency[" + std::to_string(i) +
                                  "] (thruster " + std::to_string(i + 1) + ") = " + describe(e) +
                                  " must be in [0, 1]");
    }
  }
  efficiency_ = efficiency;
  precompute();
}

void ThrusterAllocator::precompute() {
  const ConfigurationMatrix b = layout_.configuration_matrix();
  effective_ = b * efficiency_.asDiagonal();

  ThrustVector is_active = ThrustVector::Zero();
  active_count_ = 0;
  for (int i = 0; i < kThrusterCount; ++i) {
    if (efficiency_[i] > 0.0) {
      active_[active_count_++] = i;
      is_active[i] = 1.0;
    }
  }

  // The rank comes from the unscaled active columns, so that a weak (small e_i) thruster is not
  // mistaken for a failed one; σ of column subsets of B interlace with σ(B), so at most one
  // degree of freedom is lost per failure and the nullity stays <= 2.
  const Eigen::JacobiSVD<ConfigurationMatrix> structure(b * is_active.asDiagonal());
  rank_ = 0;
  for (int k = 0; k < kDof; ++k) {
    if (structure.singularValues()(k) > rank_tolerance_) ++rank_;
  }

  const Eigen::JacobiSVD<ConfigurationMatrix> svd(effective_,
                                                  Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Vector6d& sigma = svd.singularValues();
  const Matrix6d& u = svd.matrixU();
  const Matrix8d& v = svd.matrixV();
  pseudo_inverse_.setZero();
  Matrix8d row_space = Matrix8d::Zero();  // projector onto range(B_effᵀ)
  for (int k = 0; k < rank_; ++k) {
    if (!(sigma(k) > 0.0)) continue;
    pseudo_inverse_ += v.col(k) * u.col(k).transpose() / sigma(k);
    row_space += v.col(k) * v.col(k).transpose();
  }
  for (int i = 0; i < kThrusterCount; ++i) {
    if (is_active[i] == 0.0) pseudo_inverse_.row(i).setZero();
  }

  // null(B_eff) = span{e_i : i failed} ⊕ W with W inside the active coordinates, so the active
  // part of the nullspace projector, D (I − VᵣVᵣᵀ) D, is the projector onto W: its eigenvalues
  // are exactly 0 or 1 and the unit ones give an orthonormal basis of W.
  const Matrix8d projector =
      is_active.asDiagonal() * (Matrix8d::Identity() - row_space) * is_active.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Matrix8d> eigen(projector);
  nullspace_.setZero();
  nullity_ = 0;
  for (int k = kThrusterCount - 1; k >= 0 && nullity_ < kMaxNullity; --k) {
    if (eigen.eigenvalues()(k) < 0.5) break;
    nullspace_.col(nullity_++) = eigen.eigenvectors().col(k);
  }
  for (int i = 0; i < kThrusterCount; ++i) {
    if (is_active[i] == 0.0) nullspace_.row(i).setZero();
  }

  auto row = [this](int i) { return Eigen::Vector2d(nullspace_(i, 0), nullspace_(i, 1)); };
  const ThrustVector& limit = layout_.max_thrust;

  // Scale bounds. For a subset T of k+1 thrusters with rows [f₀,i n_iᵀ] forming M, LP duality
  // gives α <= Σ_j f_max,j |(M⁻¹)₀ⱼ| = Σ_j f_max,j |C_j| / |Σ_j f₀,j C_j| with C the first-column
  // cofactors of M, which involve only N. Hence 1/α_max = max_T |w_Tᵀ f₀,T|, w_T = C / Σ f_max|C|.
  // Subsets whose nullspace rows are all parallel (C = 0) never form a basis and are skipped.
  scale_bound_count_ = 0;
  auto add_bound = [&](const std::array<int, 3>& t, const Eigen::Vector3d& c, int size) {
    double max_c = 0.0;
    double denominator = 0.0;
    for (int j = 0; j < size; ++j) {
      max_c = std::max(max_c, std::abs(c[j]));
      denominator += limit[t[j]] * std::abs(c[j]);
    }
    if (nullity_ > 0 && max_c <= kDegenerate) return;
    scale_bounds_[scale_bound_count_].thruster = t;
    scale_bounds_[scale_bound_count_].weight = c / denominator;
    ++scale_bound_count_;
  };
  for (int p = 0; p < active_count_; ++p) {
    const int i = active_[p];
    if (nullity_ == 0) {
      add_bound({i, i, i}, Eigen::Vector3d(1.0, 0.0, 0.0), 1);
      continue;
    }
    for (int q = p + 1; q < active_count_; ++q) {
      const int j = active_[q];
      if (nullity_ == 1) {
        add_bound({i, j, j}, Eigen::Vector3d(nullspace_(j, 0), -nullspace_(i, 0), 0.0), 2);
        continue;
      }
      for (int s = q + 1; s < active_count_; ++s) {
        const int l = active_[s];
        add_bound(
            {i, j, l},
            Eigen::Vector3d(cross(row(j), row(l)), -cross(row(i), row(l)), cross(row(i), row(j))),
            3);
      }
    }
  }

  // Least-norm candidates: feet of perpendiculars and intersections of constraint lines.
  line_foot_count_ = 0;
  line_pair_count_ = 0;
  for (int p = 0; p < active_count_; ++p) {
    const int i = active_[p];
    const Eigen::Vector2d ni = row(i);
    if (ni.norm() <= kDegenerate) continue;
    line_feet_[line_foot_count_++] = {i, ni / ni.squaredNorm()};
    for (int q = p + 1; q < active_count_; ++q) {
      const int j = active_[q];
      const Eigen::Vector2d nj = row(j);
      const double det = cross(ni, nj);
      if (std::abs(det) <= kDegenerate * ni.norm() * nj.norm()) continue;
      Eigen::Matrix2d inverse;
      inverse << nj.y(), -ni.y(), -nj.x(), ni.x();
      line_pairs_[line_pair_count_++] = {i, j, inverse / det};
    }
  }
}

double ThrusterAllocator::violation_ratio(const ThrustVector& scaled_f0,
                                          const Eigen::Vector2d& z) const {
  double worst = 0.0;
  for (int p = 0; p < active_count_; ++p) {
    const int i = active_[p];
    const double f = scaled_f0[i] + nullspace_(i, 0) * z.x() + nullspace_(i, 1) * z.y();
    worst = std::max(worst, std::abs(f) / layout_.max_thrust[i]);
  }
  return worst;
}

void ThrusterAllocator::least_norm_nullspace_step(const ThrustVector& f0, double* alpha,
                                                  Eigen::Vector2d* z) const {
  const ThrustVector t = *alpha * f0;
  const ThrustVector& limit = layout_.max_thrust;
  const double slack = 1.0 + kFeasibilityTolerance;
  auto feasible = [&](const Eigen::Vector2d& candidate) {
    for (int p = 0; p < active_count_; ++p) {
      const int i = active_[p];
      const double f = t[i] + nullspace_(i, 0) * candidate.x() + nullspace_(i, 1) * candidate.y();
      if (std::abs(f) > slack * limit[i]) return false;
    }
    return true;
  };
  // Calls visit(z) for every candidate minimum-norm point of the polygon, z = 0 excluded.
  auto for_each_candidate = [&](auto&& visit) {
    for (int c = 0; c < line_foot_count_; ++c) {
      const LineFoot& line = line_feet_[c];
      const int i = line.thruster;
      visit(Eigen::Vector2d((limit[i] - t[i]) * line.foot));
      visit(Eigen::Vector2d((-limit[i] - t[i]) * line.foot));
    }
    for (int c = 0; c < line_pair_count_; ++c) {
      const LinePair& pair = line_pairs_[c];
      const int i = pair.first;
      const int j = pair.second;
      for (const double si : {1.0, -1.0}) {
        for (const double sj : {1.0, -1.0}) {
          visit(Eigen::Vector2d(pair.inverse *
                                Eigen::Vector2d(si * limit[i] - t[i], sj * limit[j] - t[j])));
        }
      }
    }
  };

  const Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  if (feasible(origin)) {
    *z = origin;
    return;
  }
  double best_norm = std::numeric_limits<double>::infinity();
  Eigen::Vector2d best = origin;
  for_each_candidate([&](const Eigen::Vector2d& candidate) {
    const double norm = candidate.squaredNorm();
    if (norm < best_norm && feasible(candidate)) {
      best_norm = norm;
      best = candidate;
    }
  });
  if (best_norm < std::numeric_limits<double>::infinity()) {
    *z = best;
    return;
  }

  // Rounding left the polygon empty at this α (it is at most a point there). The constraints
  // are symmetric, so dividing (α, z) by the least violation ratio lands inside, on the same ray.
  double best_ratio = violation_ratio(t, origin);
  for_each_candidate([&](const Eigen::Vector2d& candidate) {
    const double ratio = violation_ratio(t, candidate);
    if (ratio < best_ratio) {
      best_ratio = ratio;
      best = candidate;
    }
  });
  *alpha /= best_ratio;
  *z = best / best_ratio;
}

AllocationResult ThrusterAllocator::allocate(const Vector6d& wrench) const {
  AllocationResult result;
  if (!wrench.allFinite()) {
    result.scale = 0.0;
    result.reachable = false;
    return result;
  }
  const ThrustVector f0 = pseudo_inverse_ * wrench;

  double gauge = 0.0;  // 1/α_max; <= 1 when the (projected) wrench is reachable
  for (int c = 0; c < scale_bound_count_; ++c) {
    const ScaleBound& bound = scale_bounds_[c];
    const double value = bound.weight[0] * f0[bound.thruster[0]] +
                         bound.weight[1] * f0[bound.thruster[1]] +
                         bound.weight[2] * f0[bound.thruster[2]];
    gauge = std::max(gauge, std::abs(value));
  }
  double alpha = gauge > 1.0 + kScaleTolerance ? 1.0 / gauge : 1.0;
  if (!std::isfinite(gauge)) alpha = 0.0;

  Eigen::Vector2d z = Eigen::Vector2d::Zero();
  if (alpha > 0.0) least_norm_nullspace_step(f0, &alpha, &z);

  ThrustVector thrust = alpha * f0 + nullspace_ * z;
  for (int i = 0; i < kThrusterCount; ++i) {
    const double limit = layout_.max_thrust[i];
    if (efficiency_[i] == 0.0) {
      thrust[i] = 0.0;
      result.saturated[i] = false;
      continue;
    }
    thrust[i] = std::clamp(thrust[i], -limit, limit);
    result.saturated[i] = std::abs(thrust[i]) >= (1.0 - kSaturationTolerance) * limit;
  }
  result.thrust = thrust;
  result.achieved_wrench = effective_ * thrust;
  result.scale = alpha;
  bool in_range = true;
  if (rank_ < kDof) {
    const double residual = (effective_ * f0 - wrench).norm();
    in_range = residual <= kRangeTolerance * std::max(wrench.norm(), 1.0);
  }
  result.reachable = alpha == 1.0 && in_range;
  return result;
}

}  // namespace rovsim
