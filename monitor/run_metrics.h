// Run metrics of DESIGN.md §6, accumulated from the controller status and thrust samples.
//
//   relative error of axis i in {x, y, z}: 100 · e_i(t) / A_i %,  A_i = max_t |η_d,i(t)|
//   max_rel_error_pct, rms_error_m, max_yaw_error_rad: over t >= settle_after_s
//   settle_time_s: first time after which |relative error| stays <= 2 % on x, y and z
//   peak_thrust_n: max |f_i| over the run
//   chattering_n_per_s: Σ_i Σ_k |f_i,k − f_i,k−1| over thrust samples / run duration
#pragma once

#include <optional>
#include <vector>

#include "common/types.h"

namespace rovsim {

struct MetricsSummary {
  Vector3d max_rel_error_pct = Vector3d::Zero();  // x, y, z
  Vector3d rms_error_m = Vector3d::Zero();        // x, y, z
  double max_yaw_error_rad = 0.0;
  std::optional<double> settle_time_s;            // empty: never settled
  double peak_thrust_n = 0.0;
  double chattering_n_per_s = 0.0;
  double duration_s = 0.0;                        // sim time covered by the samples
  double settle_after_s = 10.0;
};

class RunMetrics {
 public:
  explicit RunMetrics(double settle_after_s = 10.0, double settle_band_pct = 2.0);

  // e = η − η_d at sim time t (yaw already wrapped), from the controller's status.
  void add_tracking(double t, const Vector6d& eta_desired, const Vector6d& error);
  // The eight thrust commands at sim time t.
  void add_thrust(double t, const ThrustVector& thrust);

  MetricsSummary summary() const;

 private:
  struct TrackingPoint {
    double t;
    Vector3d position_error;
    double yaw_error;
  };
  double settle_after_s_;
  double settle_band_pct_;
  std::vector<TrackingPoint> tracking_;
  Vector3d max_abs_desired_ = Vector3d::Zero();
  double peak_thrust_ = 0.0;
  double chattering_sum_ = 0.0;
  std::optional<ThrustVector> last_thrust_;
  std::optional<double> first_time_;
  double last_time_ = 0.0;
};

}  // namespace rovsim
