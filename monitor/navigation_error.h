// The navigation error of a run: the navigator's estimate (rovsim/nav_state) against the true
// state (rovsim/state) at the same sim time, and the filter's own 3σ beside it. No DDS.
//
//   e_η = η̂ − η (angles wrapped to (−π, π]),  e_ν = ν̂ − ν,  per axis
//   RMS_i = √(Σ e_i² / n) over the estimates of the run (initialized ones, 0 < t), and the
//   fraction of them with |e_i| <= 3 σ_i (a consistent filter: about 99.7 % per axis if the
//   errors were Gaussian).
//   NEES = eᵀ P⁻¹ e over the 12 components (P: the estimate's covariance of [η, ν]): for a
//   consistent filter χ²(12)-distributed, mean 12, inside its two-sided 95 % interval
//   [4.404, 23.337] in 95 % of the samples (successive samples are correlated, so this is a
//   per-sample bound, not one on the mean).
#pragma once

#include <array>
#include <cstdint>
#include <deque>

#include "common/types.h"

namespace rovsim {

using Vector12d = Eigen::Matrix<double, 12, 1>;

struct NavigationErrorSummary {
  std::uint64_t samples = 0;
  Vector12d rms = Vector12d::Zero();            // [m, rad, m/s, rad/s] per component of η, ν
  Vector12d max_abs = Vector12d::Zero();        // largest |e_i|
  Vector12d within_3sigma = Vector12d::Zero();  // fraction with |e_i| <= 3 σ_i
  double position_rms_m = 0.0;                  // √(RMS_x² + RMS_y² + RMS_z²)
  double mean_nees = 0.0;                       // mean of eᵀ P⁻¹ e
  double nees_inside_95 = 0.0;                  // fraction of samples with NEES in [4.404, 23.337]
  double nees_above_95 = 0.0;                   // fraction above 23.337 (overconfident)
};

// The two-sided 95 % interval of χ² with 12 degrees of freedom (tables: 0.025 and 0.975
// quantiles).
constexpr double kNees12Low = 4.404;
constexpr double kNees12High = 23.337;

class NavigationError {
 public:
  // A true state (in sim-time order; kept until the estimate for it arrives).
  void add_truth(double t, const Vector6d& eta, const Vector6d& nu);
  // An estimate at sim time t with its covariance of [η, ν]. Either may arrive first (in
  // rov_sim the estimate answering a state can reach the monitor before the state does): an
  // estimate with no true state at t yet waits for it (false until matched).
  bool add_estimate(double t, const Vector6d& eta, const Vector6d& nu,
                    const Eigen::Matrix<double, 12, 12>& covariance);

  // The last matched estimate's error and 3σ.
  const Vector12d& latest_error() const { return latest_error_; }
  const Vector12d& latest_three_sigma() const { return latest_three_sigma_; }
  double latest_time() const { return latest_time_; }
  bool known() const { return count_ > 0; }
  NavigationErrorSummary summary() const;

 private:
  struct Truth {
    double t;
    Vector6d eta;
    Vector6d nu;
  };
  struct Estimate {
    double t;
    Vector6d eta;
    Vector6d nu;
    Eigen::Matrix<double, 12, 12> covariance;
  };
  bool match(const Estimate& e);
  static constexpr std::size_t kKeep = 4096;  // true states / estimates waiting for the other
  std::deque<Truth> truths_;
  std::deque<Estimate> waiting_;
  std::uint64_t count_ = 0;
  Vector12d sum_sq_ = Vector12d::Zero();
  Vector12d max_abs_ = Vector12d::Zero();
  Vector12d inside_ = Vector12d::Zero();
  double nees_sum_ = 0.0;
  std::uint64_t nees_inside_ = 0;
  std::uint64_t nees_above_ = 0;
  Vector12d latest_error_ = Vector12d::Zero();
  Vector12d latest_three_sigma_ = Vector12d::Zero();
  double latest_time_ = 0.0;
};

}  // namespace rovsim
