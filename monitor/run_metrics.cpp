#include "monitor/run_metrics.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace rovsim {

namespace {

constexpr double kMinReferenceAmplitudeM = 1e-9;  // below this A_i counts as "no path on i"
constexpr double kFallbackAmplitudeM = 1.0;       // A_i used then (see run_metrics.h)

// max that keeps a NaN (from either side) instead of dropping it.
double max_keep_nan(double current, double value) {
  return std::isnan(current) || value <= current ? current : value;
}

}  // namespace

RunMetrics::RunMetrics(double settle_after_s, double settle_band_pct)
    : settle_after_s_(settle_after_s), settle_(settle_band_pct) {
  if (!std::isfinite(settle_after_s) || !(settle_band_pct > 0.0) ||
      !std::isfinite(settle_band_pct)) {
    std::ostringstream msg;
    msg << "RunMetrics: settle_after_s must be finite and settle_band_pct > 0, got "
        << "settle_after_s = " << settle_after_s << ", settle_band_pct = " << settle_band_pct;
    throw std::invalid_argument(msg.str());
  }
}

void RunMetrics::note_time(double t) {
  if (!first_time_) {
    first_time_ = t;
    last_time_ = t;
    return;
  }
  first_time_ = std::min(*first_time_, t);
  last_time_ = std::max(last_time_, t);
}

void RunMetrics::add_tracking(double t, const Vector6d& eta_desired, const Vector6d& error) {
  note_time(t);
  for (int i = 0; i < 3; ++i) {
    max_abs_desired_[i] = max_keep_nan(max_abs_desired_[i], std::abs(eta_desired[i]));
  }
  const Vector3d abs_error = error.head<3>().cwiseAbs();
  if (t >= settle_after_s_) {
    for (int i = 0; i < 3; ++i) {
      window_max_error_[i] = max_keep_nan(window_max_error_[i], abs_error[i]);
    }
    window_sum_squared_ += abs_error.cwiseAbs2();
    window_max_yaw_error_ = max_keep_nan(window_max_yaw_error_, std::abs(error[5]));
    ++window_count_;
  }
  reorder_.push(TrackingPoint{t, abs_error});
  if (reorder_.size() > kReorderSamples) {
    // The running A_i is a lower bound of the final one, as SettleTracker::add needs.
    settle_.add(reorder_.top().t, reorder_.top().abs_error, max_abs_desired_);
    reorder_.pop();
  }
}

void RunMetrics::add_thrust(double t, const ThrustVector& thrust) {
  note_time(t);
  peak_thrust_ = max_keep_nan(peak_thrust_, thrust.cwiseAbs().maxCoeff());
  if (last_thrust_) chattering_sum_ += (thrust - *last_thrust_).cwiseAbs().sum();
  last_thrust_ = thrust;
}

Vector3d RunMetrics::amplitude() const {
  Vector3d a;
  for (int i = 0; i < 3; ++i) {
    a[i] =
        max_abs_desired_[i] < kMinReferenceAmplitudeM ? kFallbackAmplitudeM : max_abs_desired_[i];
  }
  return a;
}

MetricsSummary RunMetrics::summary() const {
  MetricsSummary s;
  s.settle_after_s = settle_after_s_;
  s.peak_thrust_n = peak_thrust_;
  s.duration_s = first_time_ ? last_time_ - *first_time_ : 0.0;
  s.chattering_n_per_s = s.duration_s > 0.0 ? chattering_sum_ / s.duration_s : 0.0;

  const Vector3d a = amplitude();
  if (window_count_ > 0) {
    s.max_rel_error_pct = 100.0 * window_max_error_.cwiseQuotient(a);
    s.rms_error_m = (window_sum_squared_ / static_cast<double>(window_count_)).cwiseSqrt();
    s.max_yaw_error_rad = window_max_yaw_error_;
  }

  // The samples still in the reorder window go to a copy of the tracker, in time order.
  SettleTracker settle = settle_;
  auto pending = reorder_;
  for (; !pending.empty(); pending.pop()) {
    settle.add(pending.top().t, pending.top().abs_error, max_abs_desired_);
  }
  s.settle_time_s = settle.settle_time(a);
  return s;
}

}  // namespace rovsim
