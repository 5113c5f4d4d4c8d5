// When the tracking error entered the settle band for good, in memory bounded by the error's
// transient rather than by the length of the run (issue 8: a 10-minute run must not grow).
//
// The band is relative: axis i is inside while 100 · |e_i| / A_i <= band, and A_i (the run's
// max |η_d,i|, monitor/run_metrics.h) is only known at the end. A_i only grows, though, so a
// sample inside the band for the A_i known when it arrived is inside for the final A_i too and
// can never be the last exit from the band: it is not kept. Of the samples that are kept, one
// with a later (or equal) time and a larger (or equal) error makes another redundant, so what
// remains per axis is a staircase of decreasing errors at increasing times: the samples of the
// transient that are still above the band, a handful once the error has settled. An axis with
// no path yet (A_i = 0) can drop nothing as inside; it keeps the samples larger than every
// later one: a few dozen for noise, all of a steady decay while it lasts.
//
//   settle_time(A): the earliest sample time t_k such that every sample at or after t_k (in time
//     order, whatever the arrival order) is inside the band on x, y and z; empty if the newest
//     sample is outside it, or there is none. A NaN error counts as outside; a NaN A_i means the
//     run never settles.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "common/types.h"

namespace rovsim {

class SettleTracker {
 public:
  explicit SettleTracker(double band_pct) : band_pct_(band_pct) {}

  // |e| per axis at sim time t; amplitude: the A_i known so far (a lower bound of the final).
  void add(double t, const Vector3d& abs_error, const Vector3d& amplitude);
  // See the header comment; amplitude: the run's final A_i.
  std::optional<double> settle_time(const Vector3d& amplitude) const;
  // Samples held now (all axes): the memory in use.
  std::size_t kept() const;

  // public for the helpers of settle_tracker.cpp
  struct Exit {
    double t;                      // [s] sim time of the sample
    double error;                  // [m] its |e_i| (NaN: outside any band)
    std::optional<double> next_t;  // [s] the earliest sample time after t seen so far
  };

 private:
  bool outside(double error, double amplitude) const;
  void add_in_order(std::vector<Exit>& axis, double t, double previous_latest_t, double error,
                    double amplitude) const;
  void add_late(std::vector<Exit>& axis, double t, double error, double amplitude,
                std::optional<double> successor) const;

  double band_pct_;
  std::array<std::vector<Exit>, 3> exits_;  // per axis, by time; errors strictly decreasing
  std::optional<double> first_t_;           // [s] earliest sample time
  double latest_t_ = 0.0;                   // [s] latest sample time (valid with first_t_)
  bool never_settles_ = false;              // an amplitude was NaN
};

}  // namespace rovsim
