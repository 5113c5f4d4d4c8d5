#include "common/topics.h"

#include <chrono>
#include <cmath>

namespace rovsim {

namespace {

template <std::size_t N>
bool all_finite(const std::array<double, N>& values) {
  for (double v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

template <std::size_t N>
bool all_within(const std::array<double, N>& values, double bound) {
  for (double v : values) {
    if (std::abs(v) > bound) return false;
  }
  return true;
}

bool valid_time(double sim_time) {
  return std::isfinite(sim_time) && sim_time >= 0.0;
}

}  // namespace

const char* invalid_reason(const msg::VehicleState& s) {
  if (!valid_time(s.sim_time())) return "sim_time is not a finite time >= 0";
  if (!all_finite(s.eta()) || !all_finite(s.nu()) || !all_finite(s.nu_dot())) {
    return "pose or velocity is NaN/Inf";
  }
  if (!all_finite(s.thrust())) return "thrust is NaN/Inf";
  return nullptr;
}

const char* invalid_reason(const msg::WrenchCommand& s) {
  if (!valid_time(s.sim_time())) return "sim_time is not a finite time >= 0";
  // Any finite wrench is a valid request: the allocator scales what it cannot reach.
  if (!all_finite(s.tau())) return "wrench is NaN/Inf";
  return nullptr;
}

const char* invalid_reason(const msg::ThrusterCommand& s) {
  if (!valid_time(s.sim_time())) return "sim_time is not a finite time >= 0";
  if (!all_finite(s.thrust())) return "thrust is NaN/Inf";
  if (!all_within(s.thrust(), kMaxThrustSampleN)) return "thrust beyond 1e5 N";
  if (!all_finite(s.requested_wrench()) || !all_finite(s.achieved_wrench())) {
    return "wrench is NaN/Inf";
  }
  if (!std::isfinite(s.scale())) return "scale is NaN/Inf";
  return nullptr;
}

const char* invalid_reason(const msg::Disturbance& s) {
  if (!valid_time(s.sim_time())) return "sim_time is not a finite time >= 0";
  if (!all_finite(s.current_ned()) || !all_finite(s.wrench_body())) {
    return "current or wrench is NaN/Inf";
  }
  if (!all_within(s.current_ned(), kMaxCurrentSampleMS)) return "current beyond 10 m/s";
  if (!all_within(s.wrench_body(), kMaxWrenchSampleN)) return "wrench component beyond 1e6";
  return nullptr;
}

const char* invalid_reason(const msg::ControllerStatus& s) {
  if (!valid_time(s.sim_time())) return "sim_time is not a finite time >= 0";
  if (!all_finite(s.eta_d()) || !all_finite(s.error()) || !all_finite(s.d_hat())) {
    return "status is NaN/Inf";
  }
  return nullptr;
}

std::int64_t wall_time_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace rovsim
