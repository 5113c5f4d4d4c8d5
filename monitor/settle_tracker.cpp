#include "monitor/settle_tracker.h"

#include <algorithm>
#include <cmath>

namespace rovsim {

namespace {

// a >= b with NaN as the largest value.
bool at_least(double a, double b) {
  return std::isnan(a) || (!std::isnan(b) && a >= b);
}

template <typename Predicate>
void erase_where(std::vector<SettleTracker::Exit>& exits, Predicate predicate) {
  exits.erase(std::remove_if(exits.begin(), exits.end(), predicate), exits.end());
}

}  // namespace

bool SettleTracker::outside(double error, double amplitude) const {
  return std::isnan(error) || 100.0 * (error / amplitude) > band_pct_;
}

void SettleTracker::add(double t, const Vector3d& abs_error, const Vector3d& amplitude) {
  if (never_settles_) return;
  if (amplitude.hasNaN()) {
    never_settles_ = true;
    for (auto& axis : exits_) axis.clear();
    return;
  }
  // Arrival order is time order but for late samples (monitor/run_metrics.h reorders a window
  // of them); a late sample's true successor may not be kept, so the newest time stands in.
  const bool in_order = !first_t_ || t >= latest_t_;
  const double previous_latest_t = latest_t_;
  const std::optional<double> successor = in_order ? std::nullopt : std::optional(latest_t_);
  first_t_ = first_t_ ? std::min(*first_t_, t) : t;
  latest_t_ = std::max(latest_t_, t);
  for (int i = 0; i < 3; ++i) {
    std::vector<Exit>& axis = exits_[i];
    // Errors decrease along the staircase, so what is inside the band (for the amplitude known
    // now, hence for the final one: never the last exit) is a tail.
    while (!axis.empty() && !outside(axis.back().error, amplitude[i])) axis.pop_back();
    const double error = abs_error[i];
    if (in_order) {
      add_in_order(axis, t, previous_latest_t, error, amplitude[i]);
    } else {
      add_late(axis, t, error, amplitude[i], successor);
    }
  }
}

// The usual case, t at or after every sample so far: only the tail of the staircase is touched.
// The kept samples without a successor are those at the previous latest time, a tail too.
void SettleTracker::add_in_order(std::vector<Exit>& axis, double t, double previous_latest_t,
                                 double error, double amplitude) const {
  for (auto e = axis.rbegin(); e != axis.rend() && e->t == previous_latest_t && !e->next_t; ++e) {
    if (e->t < t) e->next_t = t;
  }
  if (!outside(error, amplitude)) return;
  for (auto e = axis.rbegin(); e != axis.rend() && e->t >= t; ++e) {
    if (at_least(e->error, error)) return;  // a sample as late and as large makes it redundant
  }
  while (!axis.empty() && axis.back().t <= t && at_least(error, axis.back().error)) {
    axis.pop_back();
  }
  axis.push_back(Exit{t, error, std::nullopt});
}

// A late sample: anywhere in the staircase.
void SettleTracker::add_late(std::vector<Exit>& axis, double t, double error, double amplitude,
                             std::optional<double> successor) const {
  for (Exit& e : axis) {
    if (e.t < t && (!e.next_t || t < *e.next_t)) e.next_t = t;
  }
  if (!outside(error, amplitude)) return;
  const bool redundant = std::any_of(axis.begin(), axis.end(), [&](const Exit& e) {
    return e.t >= t && at_least(e.error, error);
  });
  if (redundant) return;
  erase_where(axis, [&](const Exit& e) { return e.t <= t && at_least(error, e.error); });
  const auto position = std::upper_bound(axis.begin(), axis.end(), t,
                                         [](double time, const Exit& e) { return time < e.t; });
  axis.insert(position, Exit{t, error, successor});
}

std::optional<double> SettleTracker::settle_time(const Vector3d& amplitude) const {
  if (never_settles_ || amplitude.hasNaN() || !first_t_) return std::nullopt;
  const Exit* last_exit = nullptr;
  for (int i = 0; i < 3; ++i) {
    for (const Exit& e : exits_[i]) {
      if (outside(e.error, amplitude[i]) && (last_exit == nullptr || e.t > last_exit->t)) {
        last_exit = &e;
      }
    }
  }
  if (last_exit == nullptr) return first_t_;
  return last_exit->next_t;  // empty: the newest sample is the exit
}

std::size_t SettleTracker::kept() const {
  std::size_t n = 0;
  for (const auto& axis : exits_) n += axis.size();
  return n;
}

}  // namespace rovsim
