#include "vehicle/thruster_dynamics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace rovsim {
namespace {

constexpr double kMaxTimeConstantS = 10.0;  // as plant.yaml's thruster_time_constant_s
constexpr double kMaxSlewRateNS = 1e7;      // [N/s] 1e6 N (the largest limit) in 0.1 s

std::string text(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

}  // namespace

ThrusterDynamicsParams ThrusterDynamicsParams::from_config(const ConfigNode& block,
                                                           const ThrusterDynamicsParams& defaults,
                                                           double max_forward_n,
                                                           double max_reverse_n) {
  ThrusterDynamicsParams p = defaults;
  p.time_constant_s =
      block.get_in_range("time_constant_s", p.time_constant_s, 0.0, kMaxTimeConstantS);
  p.slew_rate_n_s = block.get_in_range("slew_rate_n_s", p.slew_rate_n_s, 0.0, kMaxSlewRateNS);
  const double smaller_limit = std::min(max_forward_n, max_reverse_n);
  p.dead_band_n = block.get_non_negative("dead_band_n", p.dead_band_n);
  if (!(p.dead_band_n < smaller_limit)) {
    block.fail("dead_band_n", "must be below the thruster's smaller limit " + text(smaller_limit) +
                                  " N (max_forward_n, max_reverse_n), got " + text(p.dead_band_n));
  }
  if (block.has("forward")) p.forward = ThrustCurve::from_config(block, "forward", max_forward_n);
  if (block.has("reverse")) p.reverse = ThrustCurve::from_config(block, "reverse", max_reverse_n);
  return p;
}

ThrusterDynamics::ThrusterDynamics(const ThrusterDynamicsParams& params) : params_(params) {
  const auto fail = [](const std::string& what) { throw std::invalid_argument(what); };
  if (!(params.time_constant_s >= 0.0 && params.time_constant_s <= kMaxTimeConstantS)) {
    fail("ThrusterDynamics: time constant must be in [0, " + text(kMaxTimeConstantS) + "] s, got " +
         text(params.time_constant_s));
  }
  if (!(params.slew_rate_n_s >= 0.0 && params.slew_rate_n_s <= kMaxSlewRateNS)) {
    fail("ThrusterDynamics: slew rate must be in [0, " + text(kMaxSlewRateNS) + "] N/s, got " +
         text(params.slew_rate_n_s));
  }
  if (!(params.dead_band_n >= 0.0 && std::isfinite(params.dead_band_n))) {
    fail("ThrusterDynamics: dead band must be >= 0 N, got " + text(params.dead_band_n));
  }
  slew_ =
      params.slew_rate_n_s > 0.0 ? params.slew_rate_n_s : std::numeric_limits<double>::infinity();
}

double ThrusterDynamics::target(double command_n) const {
  const double magnitude = std::abs(command_n);
  if (params_.dead_band_n > 0.0 && magnitude <= params_.dead_band_n) return 0.0;
  if (command_n >= 0.0) {
    return params_.forward.identity() ? command_n : params_.forward.thrust(magnitude);
  }
  return params_.reverse.identity() ? command_n : -params_.reverse.thrust(magnitude);
}

double ThrusterDynamics::command_for(double thrust_n) const {
  if (thrust_n == 0.0) return 0.0;
  const ThrustCurve& curve = thrust_n > 0.0 ? params_.forward : params_.reverse;
  double magnitude = curve.command(std::abs(thrust_n));
  // target() gives 0 at or below the dead band: the smallest command past it.
  const double past_band = std::nextafter(params_.dead_band_n, INFINITY);
  if (params_.dead_band_n > 0.0 && magnitude < past_band) magnitude = past_band;
  return thrust_n > 0.0 ? magnitude : -magnitude;
}

double ThrusterDynamics::output_at(double command_n, double t) const {
  const double r = target(command_n);
  const double tau = params_.time_constant_s;
  const bool limited = std::isfinite(slew_);
  if (tau == 0.0 && !limited) return r;  // ideal: the target at once
  const double e = r - output_;
  if (e == 0.0) return r;
  const double sign = e > 0.0 ? 1.0 : -1.0;
  const double distance = std::abs(e);
  if (tau == 0.0) return distance <= slew_ * t ? r : output_ + sign * slew_ * t;  // pure ramp
  const double band = limited ? slew_ * tau : std::numeric_limits<double>::infinity();
  if (distance <= band) return r - e * std::exp(-t / tau);
  const double ramp_end = (distance - band) / slew_;  // t₁ [s]
  if (t <= ramp_end) return output_ + sign * slew_ * t;
  return r - sign * band * std::exp(-(t - ramp_end) / tau);
}

}  // namespace rovsim
