#include "plant/loop_timeliness.h"

#include <cmath>

namespace rovsim {

namespace {
// Sim times are sums of RK4 steps; a nanosecond absorbs their rounding.
constexpr double kTimeEps = 1e-9;
}  // namespace

void LoopTimeliness::restart() {
  published_.fill(Published{});
  steps_ = 0;
  on_time_ = 0;
}

void LoopTimeliness::published(std::uint64_t seq, double sim_time) {
  published_[seq % kRemembered] = {true, seq, sim_time};
}

bool LoopTimeliness::step(double t, const ThrustAnswer& thrust) {
  ++steps_;
  if (!on_time(t, thrust)) return false;
  ++on_time_;
  return true;
}

bool LoopTimeliness::answers_run_state(const ThrustAnswer& thrust) const {
  if (!thrust.present) return false;
  const Published& p = published_[thrust.state_seq % kRemembered];
  return p.valid && p.seq == thrust.state_seq && std::abs(p.sim_time - thrust.sim_time) < kTimeEps;
}

bool LoopTimeliness::on_time(double t, const ThrustAnswer& thrust) const {
  const bool answers_published = answers_run_state(thrust);
  const bool meant_for_t = thrust.sim_time <= t + kTimeEps && thrust.valid_until > t + kTimeEps;
  return answers_published && meant_for_t;
}

double LoopTimeliness::fraction() const {
  return steps_ == 0 ? 1.0 : static_cast<double>(on_time_) / static_cast<double>(steps_);
}

}  // namespace rovsim
