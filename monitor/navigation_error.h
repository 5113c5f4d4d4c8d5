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
//   The time-averaged NEES n̄ = Σ NEES / n is held to a bound on the mean that accounts for that
//   correlation: for a consistent filter n̄ has mean 12 and variance 2·12·τ/n, τ the integrated
//   autocorrelation time of the NEES series in samples, estimated by batch means (batches of
//   kNeesBatch samples, much longer than the filter's correlation: τ = b · Var(batch means) /
//   Var(samples)); n_eff = n / τ; n̄'s two-sided 95 % interval is
//   [χ²_{12 n_eff}(0.025), χ²_{12 n_eff}(0.975)] / n_eff (Wilson–Hilferty's approximation of the
//   quantiles).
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
  std::uint64_t nees_batches = 0;               // full batches of kNeesBatch samples
  double nees_correlation_samples = 0.0;        // τ (batch means; 1 if fewer than 2 batches)
  double nees_effective_samples = 0.0;          // n_eff = n / τ
  double mean_nees_low_95 = 0.0;                // n̄'s 95 % interval, correlation accounted for
  double mean_nees_high_95 = 0.0;
};

constexpr int kNeesBatch = 200;  // samples per batch mean: 1 s of the paper's 200 Hz estimates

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
  double nees_sum_sq_ = 0.0;
  double batch_sum_ = 0.0;  // of the batch being filled
  int batch_count_ = 0;
  double batch_means_sum_ = 0.0;  // Σ of the full batches' means, and of their squares
  double batch_means_sum_sq_ = 0.0;
  std::uint64_t batches_ = 0;
  std::uint64_t nees_inside_ = 0;
  std::uint64_t nees_above_ = 0;
  Vector12d latest_error_ = Vector12d::Zero();
  Vector12d latest_three_sigma_ = Vector12d::Zero();
  double latest_time_ = 0.0;
};

}  // namespace rovsim
