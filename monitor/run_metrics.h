// Run metrics of DESIGN.md §6, accumulated from the controller status and thrust samples.
//
//   relative error of axis i in {x, y, z}: 100 · e_i(t) / A_i %,  A_i = max_t |η_d,i(t)|
//   max_rel_error_pct, rms_error_m, max_yaw_error_rad: over t >= settle_after_s
//   settle_time_s: first time after which |relative error| stays <= 2 % on x, y and z
//   peak_thrust_n: max |f_i| over the run
//   chattering_n_per_s: Σ_i Σ_k |f_i,k − f_i,k−1| over thrust samples / run duration
//
// Definitions in detail (A_i is only known at the end, so summary() computes everything that
// depends on it from the stored tracking samples):
// - A_i < 1e-9 m (an axis whose desired path stays at 0) is taken as 1 m, so that axis's
//   "relative error" is 100 · |e_i| / 1 m: finite, and 0 only when the error is 0.
// - The window is every tracking sample with t >= settle_after_s; max_rel_error_pct,
//   rms_error_m (sqrt of the mean of e_i²) and max_yaw_error_rad (max |e_ψ|, index 5) use it and
//   are 0 when the window is empty.
// - settle_time_s is the earliest tracking sample time t_k such that every sample at or after
//   t_k (in time order, over the whole run) has |relative error| <= the band on x, y and z. It is
//   empty if the last sample is outside the band or there are no tracking samples.
// - peak_thrust_n is over every thrust sample; chattering sums over consecutive thrust samples in
//   arrival order.
// - duration_s = latest − earliest sim time over all samples of both kinds; chattering is 0 when
//   the duration is 0.
// - Non-finite inputs propagate (a NaN error gives NaN metrics) rather than being hidden.
#pragma once

#include <optional>
#include <vector>

#include "common/types.h"

namespace rovsim {

struct MetricsSummary {
  Vector3d max_rel_error_pct = Vector3d::Zero();  // x, y, z
  Vector3d rms_error_m = Vector3d::Zero();        // x, y, z
  double max_yaw_error_rad = 0.0;
  std::optional<double> settle_time_s;  // empty: never settled
  double peak_thrust_n = 0.0;
  double chattering_n_per_s = 0.0;
  double duration_s = 0.0;  // sim time covered by the samples
  double settle_after_s = 10.0;
};

class RunMetrics {
 public:
  // settle_after_s must be finite, settle_band_pct > 0 (std::invalid_argument otherwise).
  explicit RunMetrics(double settle_after_s = 10.0, double settle_band_pct = 2.0);

  // e = η − η_d at sim time t (yaw already wrapped), from the controller's status.
  void add_tracking(double t, const Vector6d& eta_desired, const Vector6d& error);
  // The eight thrust commands at sim time t.
  void add_thrust(double t, const ThrustVector& thrust);

  MetricsSummary summary() const;

 private:
  struct TrackingPoint {
    double t;                 // [s] sim time
    Vector3d position_error;  // [m] e_x, e_y, e_z
    double yaw_error;         // [rad] e_ψ
  };
  void note_time(double t);

  double settle_after_s_;   // [s]
  double settle_band_pct_;  // [%]
  std::vector<TrackingPoint> tracking_;
  Vector3d max_abs_desired_ = Vector3d::Zero();  // [m] running A_x, A_y, A_z
  double peak_thrust_ = 0.0;                     // [N]
  double chattering_sum_ = 0.0;                  // [N] Σ_i Σ_k |f_i,k − f_i,k−1|
  std::optional<ThrustVector> last_thrust_;
  std::optional<double> first_time_;  // [s] earliest t of any sample
  double last_time_ = 0.0;            // [s] latest t of any sample
};

}  // namespace rovsim
