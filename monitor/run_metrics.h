// Run metrics of DESIGN.md §6, accumulated from the controller status and thrust samples.
//
//   relative error of axis i in {x, y, z}: 100 · e_i(t) / A_i %,  A_i = max_t |η_d,i(t)|
//   max_rel_error_pct, rms_error_m, max_yaw_error_rad: over t >= settle_after_s
//   settle_time_s: first time after which |relative error| stays <= 2 % on x, y and z
//   peak_thrust_n: max |f_i| over the run
//   chattering_n_per_s: Σ_i Σ_k |f_i,k − f_i,k−1| over thrust samples / run duration
//
// Definitions in detail:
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
//
// Memory does not grow with the run (issue 8): A_i is only known at the end, but the window's
// max |e_i| divided by it is the max relative error, the RMS needs only sums, and the settle
// time needs only the samples still outside the band (monitor/settle_tracker.h). Samples are
// put in time order through the last kReorderSamples of them; one later than that (over 5 s of
// the loop at 200 Hz) takes the newest time before it as its successor, which can only make the
// settle time later.
#pragma once

#include <cstddef>
#include <optional>
#include <queue>
#include <vector>

#include "common/types.h"
#include "monitor/settle_tracker.h"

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

 public:
  static constexpr std::size_t kReorderSamples = 1024;

  // Tracking samples held now (reorder window and settle tracker): the memory in use.
  std::size_t kept_samples() const { return reorder_.size() + settle_.kept(); }

 private:
  struct TrackingPoint {
    double t;            // [s] sim time
    Vector3d abs_error;  // [m] |e_x|, |e_y|, |e_z|
  };
  struct LaterFirst {
    bool operator()(const TrackingPoint& a, const TrackingPoint& b) const { return a.t > b.t; }
  };
  void note_time(double t);
  Vector3d amplitude() const;

  double settle_after_s_;  // [s]
  std::priority_queue<TrackingPoint, std::vector<TrackingPoint>, LaterFirst> reorder_;
  SettleTracker settle_;
  Vector3d max_abs_desired_ = Vector3d::Zero();     // [m] running A_x, A_y, A_z
  Vector3d window_max_error_ = Vector3d::Zero();    // [m] max |e_i| over the window
  Vector3d window_sum_squared_ = Vector3d::Zero();  // [m²] Σ e_i² over the window
  std::size_t window_count_ = 0;
  double window_max_yaw_error_ = 0.0;  // [rad]
  double peak_thrust_ = 0.0;           // [N]
  double chattering_sum_ = 0.0;        // [N] Σ_i Σ_k |f_i,k − f_i,k−1|
  std::optional<ThrustVector> last_thrust_;
  std::optional<double> first_time_;  // [s] earliest t of any sample
  double last_time_ = 0.0;            // [s] latest t of any sample
};

}  // namespace rovsim
