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
    : settle_after_s_(settle_after_s), settle_band_pct_(settle_band_pct) {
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
  tracking_.push_back(TrackingPoint{t, error.head<3>(), error[5]});
}

void RunMetrics::add_thrust(double t, const ThrustVector& thrust) {
  note_time(t);
  peak_thrust_ = max_keep_nan(peak_thrust_, thrust.cwiseAbs().maxCoeff());
  if (last_thrust_) chattering_sum_ += (thrust - *last_thrust_).cwiseAbs().sum();
  last_thrust_ = thrust;
}

MetricsSummary RunMetrics::summary() const {
  MetricsSummary s;
  s.settle_after_s = settle_after_s_;
  s.peak_thrust_n = peak_thrust_;
  s.duration_s = first_time_ ? last_time_ - *first_time_ : 0.0;
  s.chattering_n_per_s = s.duration_s > 0.0 ? chattering_sum_ / s.duration_s : 0.0;

  Vector3d amplitude;
  for (int i = 0; i < 3; ++i) {
    amplitude[i] =
        max_abs_desired_[i] < kMinReferenceAmplitudeM ? kFallbackAmplitudeM : max_abs_desired_[i];
  }
  auto relative_error_pct = [&amplitude](const TrackingPoint& p) -> Vector3d {
    return 100.0 * p.position_error.cwiseAbs().cwiseQuotient(amplitude);
  };

  // Time order, so the settle scan does not depend on arrival order.
  std::vector<TrackingPoint> points = tracking_;
  std::stable_sort(points.begin(), points.end(),
                   [](const TrackingPoint& a, const TrackingPoint& b) { return a.t < b.t; });

  Vector3d sum_squared = Vector3d::Zero();
  int window_count = 0;
  for (const auto& p : points) {
    if (!(p.t >= settle_after_s_)) continue;
    const Vector3d rel = relative_error_pct(p);
    for (int i = 0; i < 3; ++i)
      s.max_rel_error_pct[i] = max_keep_nan(s.max_rel_error_pct[i], rel[i]);
    sum_squared += p.position_error.cwiseAbs2();
    s.max_yaw_error_rad = max_keep_nan(s.max_yaw_error_rad, std::abs(p.yaw_error));
    ++window_count;
  }
  if (window_count > 0) s.rms_error_m = (sum_squared / window_count).cwiseSqrt();

  // Walk back from the end while every axis is inside the band; the last sample that stayed
  // inside is the settle time.
  for (auto it = points.rbegin(); it != points.rend(); ++it) {
    const Vector3d rel = relative_error_pct(*it);
    if (rel.hasNaN() || !(rel.maxCoeff() <= settle_band_pct_)) break;
    s.settle_time_s = it->t;
  }
  return s;
}

}  // namespace rovsim
