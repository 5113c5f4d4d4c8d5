#include "monitor/navigation_error.h"

#include <algorithm>
#include <cmath>

#include "common/frames.h"

namespace rovsim {

namespace {
constexpr double kSameTimeS = 1e-9;          // the estimate carries its state's own sim time
constexpr double kZ975 = 1.959963984540054;  // the standard normal's 0.975 quantile
constexpr double kNeesDof = 12.0;

// χ²_k's quantile at the standard normal quantile z (Wilson–Hilferty).
double chi_square_quantile(double k, double z) {
  const double a = 2.0 / (9.0 * k);
  const double c = 1.0 - a + z * std::sqrt(a);
  return k * c * c * c;
}
}  // namespace

void NavigationError::add_truth(double t, const Vector6d& eta, const Vector6d& nu) {
  if (!truths_.empty() && t <= truths_.back().t + kSameTimeS) {
    if (std::abs(t - truths_.back().t) <= kSameTimeS) return;  // a repeat
    truths_.clear();                                           // sim time began again
  }
  truths_.push_back({t, eta, nu});
  if (truths_.size() > kKeep) truths_.pop_front();
  // Estimates that came first, matched now (older ones have no truth left: dropped).
  while (!waiting_.empty() && waiting_.front().t <= t + kSameTimeS) {
    const Estimate e = waiting_.front();
    waiting_.pop_front();
    match(e);
  }
}

bool NavigationError::add_estimate(double t, const Vector6d& eta, const Vector6d& nu,
                                   const Eigen::Matrix<double, 12, 12>& covariance) {
  const Estimate e{t, eta, nu, covariance};
  if (match(e)) return true;
  if (truths_.empty() || t > truths_.back().t + kSameTimeS) {
    waiting_.push_back(e);
    if (waiting_.size() > kKeep) waiting_.pop_front();
  }
  return false;
}

bool NavigationError::match(const Estimate& est) {
  const double t = est.t;
  const Vector6d& eta = est.eta;
  const Vector6d& nu = est.nu;
  const Eigen::Matrix<double, 12, 12>& covariance = est.covariance;
  while (!truths_.empty() && truths_.front().t < t - kSameTimeS) truths_.pop_front();
  if (truths_.empty() || std::abs(truths_.front().t - t) > kSameTimeS) return false;
  const Truth& truth = truths_.front();
  Vector12d e;
  for (int i = 0; i < 6; ++i) {
    e[i] = eta[i] - truth.eta[i];
    e[6 + i] = nu[i] - truth.nu[i];
  }
  for (int i = 3; i < 6; ++i) e[i] = wrap_angle(e[i]);
  const Vector12d sigma = covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  const double nees = e.dot(covariance.ldlt().solve(e));
  nees_sum_ += nees;
  nees_sum_sq_ += nees * nees;
  batch_sum_ += nees;
  if (++batch_count_ == kNeesBatch) {
    const double mean = batch_sum_ / kNeesBatch;
    batch_means_sum_ += mean;
    batch_means_sum_sq_ += mean * mean;
    ++batches_;
    batch_sum_ = 0.0;
    batch_count_ = 0;
  }
  if (nees >= kNees12Low && nees <= kNees12High) ++nees_inside_;
  if (nees > kNees12High) ++nees_above_;
  ++count_;
  for (int i = 0; i < 12; ++i) {
    sum_sq_[i] += e[i] * e[i];
    max_abs_[i] = std::max(max_abs_[i], std::abs(e[i]));
    if (std::abs(e[i]) <= 3.0 * sigma[i]) inside_[i] += 1.0;
  }
  latest_error_ = e;
  latest_three_sigma_ = 3.0 * sigma;
  latest_time_ = t;
  return true;
}

NavigationErrorSummary NavigationError::summary() const {
  NavigationErrorSummary s;
  s.samples = count_;
  if (count_ == 0) return s;
  const double n = static_cast<double>(count_);
  s.rms = (sum_sq_ / n).cwiseSqrt();
  s.max_abs = max_abs_;
  s.within_3sigma = inside_ / n;
  s.position_rms_m = s.rms.head<3>().norm();
  s.mean_nees = nees_sum_ / n;
  s.nees_inside_95 = static_cast<double>(nees_inside_) / n;
  s.nees_above_95 = static_cast<double>(nees_above_) / n;
  s.nees_batches = batches_;
  double tau = 1.0;
  const double variance = nees_sum_sq_ / n - s.mean_nees * s.mean_nees;
  if (batches_ >= 2 && variance > 0.0) {
    const double b = static_cast<double>(batches_);
    const double mean_of_means = batch_means_sum_ / b;
    const double variance_of_means =
        (batch_means_sum_sq_ / b - mean_of_means * mean_of_means) * b / (b - 1.0);
    tau = std::max(1.0, kNeesBatch * variance_of_means / variance);
  }
  s.nees_correlation_samples = tau;
  s.nees_effective_samples = n / tau;
  const double k = kNeesDof * s.nees_effective_samples;
  s.mean_nees_low_95 = chi_square_quantile(k, -kZ975) / s.nees_effective_samples;
  s.mean_nees_high_95 = chi_square_quantile(k, kZ975) / s.nees_effective_samples;
  return s;
}

}  // namespace rovsim
