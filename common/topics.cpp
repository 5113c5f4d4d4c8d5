#include "common/topics.h"

#include <chrono>
#include <cmath>

namespace rovsim {

namespace {

// Fixed arrays (std::array) and the per-thruster sequences (std::vector) alike.
template <typename Values>
bool all_finite(const Values& values) {
  for (double v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

// A per-thruster sequence may be of any length kMinThrusters..kMaxThrusters; which one is the
// vehicle's is for thruster_count_mismatch() (the reader knows its vehicle).
template <typename Values>
bool thruster_sized(const Values& values) {
  return values.size() >= static_cast<std::size_t>(kMinThrusters) &&
         values.size() <= static_cast<std::size_t>(kMaxThrusters);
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
  if (!thruster_sized(s.thrust())) return "thrust has not 4..16 thrusters";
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
  // Magnitude: beyond_bounds() and the plant's clamp, from the layout.
  if (!thruster_sized(s.thrust())) return "thrust has not 4..16 thrusters";
  if (s.saturated().size() != s.thrust().size()) return "saturated and thrust differ in length";
  if (!all_finite(s.thrust())) return "thrust is NaN/Inf";
  if (!all_finite(s.requested_wrench()) || !all_finite(s.achieved_wrench())) {
    return "wrench is NaN/Inf";
  }
  if (!std::isfinite(s.scale())) return "scale is NaN/Inf";
  return nullptr;
}

const char* invalid_reason(const msg::Disturbance& s) {
  if (!valid_time(s.sim_time())) return "sim_time is not a finite time >= 0";
  // Magnitude: beyond_bounds(), from the plant's input_bounds.
  if (!all_finite(s.current_ned()) || !all_finite(s.wrench_body())) {
    return "current or wrench is NaN/Inf";
  }
  if (!all_finite(s.wave_velocity_ned()) || !all_finite(s.wave_acceleration_ned()) ||
      !std::isfinite(s.wave_elevation())) {
    return "wave kinematics are NaN/Inf";
  }
  // The plant and the allocator apply these: anything outside [0, 1] must not reach them.
  if (!s.thruster_efficiency().empty() && !thruster_sized(s.thruster_efficiency())) {
    return "thruster efficiency has not 4..16 thrusters (nor none)";
  }
  for (double e : s.thruster_efficiency()) {
    if (!(e >= 0.0 && e <= 1.0)) return "thruster efficiency is not in [0, 1]";
  }
  // The sea's own numbers (height, period, …) are checked where it is rebuilt (the plant).
  return nullptr;
}

const char* thruster_count_mismatch(const msg::VehicleState& s, int count) {
  if (s.thrust().size() != static_cast<std::size_t>(count)) return "thrust is not one per thruster";
  return nullptr;
}

const char* thruster_count_mismatch(const msg::ThrusterCommand& s, int count) {
  if (s.thrust().size() != static_cast<std::size_t>(count)) return "thrust is not one per thruster";
  return nullptr;
}

const char* thruster_count_mismatch(const msg::Disturbance& s, int count) {
  if (!s.thruster_efficiency().empty() &&
      s.thruster_efficiency().size() != static_cast<std::size_t>(count)) {
    return "thruster efficiency is not one per thruster";
  }
  return nullptr;
}

const char* thruster_count_mismatch(const msg::DisturbanceActive& s, int count) {
  if (s.thruster_efficiency().size() != static_cast<std::size_t>(count)) {
    return "thruster efficiency is not one per thruster";
  }
  return nullptr;
}

const char* beyond_bounds(const msg::ThrusterCommand& s, const ThrustVector& forward_limit,
                          const ThrustVector& reverse_limit) {
  if (const char* why = thruster_count_mismatch(s, static_cast<int>(forward_limit.size()))) {
    return why;
  }
  for (int i = 0; i < forward_limit.size(); ++i) {
    if (s.thrust()[i] > forward_limit[i] || s.thrust()[i] < -reverse_limit[i]) {
      return "thrust beyond thrust_reject_factor × the thruster's limit";
    }
  }
  return nullptr;
}

const char* beyond_bounds(const msg::WrenchCommand& s, const Vector6d& limit) {
  for (int i = 0; i < kDof; ++i) {
    if (std::abs(s.tau()[i]) > limit[i]) {
      return "wrench beyond wrench_reject_factor × what the thrusters can produce";
    }
  }
  return nullptr;
}

const char* beyond_bounds(const msg::Disturbance& s, const DisturbanceBounds& bounds) {
  const auto& c = s.current_ned();
  const auto& w = s.wrench_body();
  if (std::hypot(c[0], c[1], c[2]) > bounds.current_m_s) {
    return "current beyond input_bounds.current_m_s";
  }
  const auto& u = s.wave_velocity_ned();
  if (std::hypot(u[0], u[1], u[2]) > bounds.current_m_s) {
    return "wave orbital velocity beyond input_bounds.current_m_s";
  }
  if (std::hypot(w[0], w[1], w[2]) > bounds.force_n) return "force beyond input_bounds.force_n";
  if (std::hypot(w[3], w[4], w[5]) > bounds.moment_n_m) {
    return "moment beyond input_bounds.moment_n_m";
  }
  return nullptr;
}

const char* invalid_reason(const msg::ControllerStatus& s) {
  if (!valid_time(s.sim_time())) return "sim_time is not a finite time >= 0";
  if (!all_finite(s.eta_d()) || !all_finite(s.error()) || !all_finite(s.d_hat())) {
    return "status is NaN/Inf";
  }
  if (s.pilot_mode() > msg::PILOT_SURFACE) return "pilot_mode is not a pilot mode";
  if (s.pilot_gcs_failsafe() > msg::PILOT_FAILSAFE_NEUTRAL ||
      s.pilot_input_failsafe() > msg::PILOT_FAILSAFE_NEUTRAL) {
    return "a pilot failsafe is not a pilot failsafe";
  }
  return nullptr;
}

const char* law_name(msg::ControlLaw law) {
  switch (law) {
    case msg::LAW_ASM:
      return "asm";
    case msg::LAW_SMC:
      return "smc";
    case msg::LAW_OPEN_LOOP:
      return "open_loop";
    case msg::LAW_PLUGIN:
      return "plugin";
  }
  return "unknown";
}

const char* preset_name(msg::DisturbancePreset preset) {
  switch (preset) {
    case msg::PRESET_NONE:
      return "none";
    case msg::PRESET_SMALL:
      return "small";
    case msg::PRESET_MEDIUM:
      return "medium";
    case msg::PRESET_LARGE:
      return "large";
    case msg::PRESET_CUSTOM:
      return "custom";
  }
  return "unknown";
}

const char* invalid_reason(const msg::DisturbanceCommand& s) {
  if (!valid_time(s.sim_time())) return "sim_time is not a finite time >= 0";
  if (s.command_id() == 0) return "command_id is 0";
  switch (s.kind()) {
    case msg::DISTURBANCE_CMD_PRESET:
      if (s.preset() > msg::PRESET_LARGE) return "preset is not none, small, medium or large";
      return nullptr;
    case msg::DISTURBANCE_CMD_SCALE:
      if (!std::isfinite(s.scale()) || s.scale() < 0.0) return "scale is not a finite number >= 0";
      return nullptr;
    case msg::DISTURBANCE_CMD_FORCE:
      if (!all_finite(s.force())) return "force is NaN/Inf";
      if (!all_within(s.force(), kMaxWrenchSampleN)) return "force component beyond 1e6";
      if (s.frame() > msg::FORCE_FRAME_NED) return "frame is not body or ned";
      if (!std::isfinite(s.duration_s()) || s.duration_s() < 0.0) {
        return "duration is not a finite time >= 0";
      }
      if (s.pulse() && !(s.duration_s() > 0.0)) return "a pulse needs a duration > 0";
      return nullptr;
    case msg::DISTURBANCE_CMD_CURRENT:
      if (!std::isfinite(s.current_speed()) || s.current_speed() < 0.0 ||
          s.current_speed() > kMaxCurrentSampleMS) {
        return "current speed is not in [0, 10] m/s";
      }
      if (!std::isfinite(s.current_direction_deg())) return "current direction is NaN/Inf";
      return nullptr;
    case msg::DISTURBANCE_CMD_THRUSTER:
      // The vehicle's own count is for its disturbance generator, which rejects the command.
      if (s.thruster() < 1 || s.thruster() > kMaxThrusters) return "thruster is not 1..16";
      if (s.thruster_action() > msg::THRUSTER_SET_EFFICIENCY) return "thruster action unknown";
      if (s.thruster_action() == msg::THRUSTER_SET_EFFICIENCY &&
          !(s.efficiency() >= 0.0 && s.efficiency() <= 1.0)) {
        return "efficiency is not in [0, 1]";
      }
      return nullptr;
    case msg::DISTURBANCE_CMD_CURRENT_MODEL:
    case msg::DISTURBANCE_CMD_CLEAR:
      return nullptr;
    case msg::DISTURBANCE_CMD_WAVES:
      // The generator checks the sea's ranges (water/sea_state.h) and refuses what is out.
      if (s.wave_kind() > msg::WAVES_JONSWAP) return "wave kind is not none, regular or jonswap";
      if (!std::isfinite(s.wave_height()) || !std::isfinite(s.wave_period()) ||
          !std::isfinite(s.wave_direction_deg())) {
        return "wave height, period or direction is NaN/Inf";
      }
      return nullptr;
  }
  return "kind is not a disturbance command";
}

const char* invalid_reason(const msg::DisturbanceActive& s) {
  if (!valid_time(s.sim_time())) return "sim_time is not a finite time >= 0";
  if (s.preset() > msg::PRESET_CUSTOM) return "preset unknown";
  if (!std::isfinite(s.amplitude()) || !std::isfinite(s.scale()) || s.scale() < 0.0) {
    return "amplitude or scale is NaN/Inf or negative";
  }
  if (!all_finite(s.force()) || !all_within(s.force(), kMaxWrenchSampleN)) {
    return "force is NaN/Inf or beyond 1e6";
  }
  if (s.force_frame() > msg::FORCE_FRAME_NED) return "force frame is not body or ned";
  if (!std::isfinite(s.force_start()) || !std::isfinite(s.force_until()) ||
      !std::isfinite(s.force_remaining_s())) {
    return "force timing is NaN/Inf";
  }
  if (s.current_mode() > msg::CURRENT_MODE_OVERRIDE) return "current mode unknown";
  if (!std::isfinite(s.current_speed()) || std::abs(s.current_speed()) > kMaxCurrentSampleMS ||
      !std::isfinite(s.current_direction_deg())) {
    return "current override is NaN/Inf or beyond 10 m/s";
  }
  // The plant and the allocator apply these: anything outside [0, 1] must not reach them.
  if (!thruster_sized(s.thruster_efficiency())) {
    return "thruster efficiency has not 4..16 thrusters";
  }
  for (double e : s.thruster_efficiency()) {
    if (!(e >= 0.0 && e <= 1.0)) return "thruster efficiency is not in [0, 1]";
  }
  if (s.last_command_result() > msg::COMMAND_REJECTED) return "command result unknown";
  for (msg::CommandResult r : s.recent_command_results()) {
    if (r > msg::COMMAND_REJECTED) return "command result unknown";
  }
  if (!std::isfinite(s.last_command_time())) return "last command time is NaN/Inf";
  return nullptr;
}

const char* invalid_reason(const msg::ControllerCommand& s) {
  if (!valid_time(s.sim_time())) return "sim_time is not a finite time >= 0";
  if (s.command_id() == 0) return "command_id is 0";
  switch (s.kind()) {
    case msg::CONTROLLER_CMD_WAYPOINT:
      if (!all_finite(s.waypoint())) return "waypoint is NaN/Inf";
      if (!all_within(s.waypoint(), kMaxWaypointM)) return "waypoint component beyond 1e4";
      return nullptr;
    case msg::CONTROLLER_CMD_LAW:
      if (s.law() > msg::LAW_SMC) return "law is not asm or smc";
      return nullptr;
    case msg::CONTROLLER_CMD_PILOT:
      if (s.pilot_mode() > msg::PILOT_SURFACE) return "pilot_mode is not a pilot mode";
      if (s.gcs_failsafe() > msg::PILOT_FAILSAFE_NEUTRAL ||
          s.input_failsafe() > msg::PILOT_FAILSAFE_NEUTRAL) {
        return "gcs_failsafe or input_failsafe is not a pilot failsafe";
      }
      if (!all_finite(s.sticks())) return "sticks are NaN/Inf";
      if (!all_within(s.sticks(), 1.0)) return "a stick beyond [-1, 1]";
      if (!all_finite(s.pilot_limits())) return "pilot_limits are NaN/Inf";
      for (double l : s.pilot_limits()) {
        if (l < 0.0 || l > 10.0) return "a pilot limit outside [0, 10]";
      }
      return nullptr;
    case msg::CONTROLLER_CMD_ALTITUDE:
      if (!all_finite(s.waypoint()) || !std::isfinite(s.altitude_m())) {
        return "altitude or waypoint is NaN/Inf";
      }
      if (!all_within(s.waypoint(), kMaxWaypointM)) return "waypoint component beyond 1e4";
      if (!(s.altitude_m() > 0.0 && s.altitude_m() <= kMaxAltitudeHoldM)) {
        return "altitude is not in (0, 1000] m";
      }
      return nullptr;
    case msg::CONTROLLER_CMD_HOLD:
    case msg::CONTROLLER_CMD_SPIRAL:
      return nullptr;
  }
  return "kind is not a controller command";
}

const char* invalid_reason(const msg::RecorderProgress& s) {
  if (!valid_time(s.sim_time())) return "sim_time is not a finite time >= 0";
  return nullptr;
}

const char* reference_name(msg::ReferenceKind kind) {
  switch (kind) {
    case msg::REFERENCE_SPIRAL:
      return "spiral";
    case msg::REFERENCE_HOLD:
      return "hold";
    case msg::REFERENCE_WAYPOINT:
      return "waypoint";
    case msg::REFERENCE_ALTITUDE:
      return "altitude";
  }
  return "unknown";
}

namespace {

// The header every sensor sample shares: sim time, and a measurement time not after it.
template <typename Sample>
const char* invalid_sensor_time(const Sample& s) {
  if (!valid_time(s.sim_time())) return "sim_time is not a finite time >= 0";
  if (!valid_time(s.measurement_time())) return "measurement_time is not a finite time >= 0";
  if (s.measurement_time() > s.sim_time() + 1e-9) return "measurement_time is after sim_time";
  return nullptr;
}

}  // namespace

const char* invalid_reason(const msg::DvlSample& s) {
  if (const char* why = invalid_sensor_time(s)) return why;
  if (!all_finite(s.velocity_body()) || !std::isfinite(s.altitude_m())) return "DVL is NaN/Inf";
  if (!all_within(s.velocity_body(), kMaxSensorSpeedMS)) return "DVL velocity beyond 50 m/s";
  if (std::abs(s.altitude_m()) > kMaxSensorPositionM) return "DVL altitude beyond 1e6 m";
  if (!all_finite(s.beam_range_m())) return "DVL beam range is NaN/Inf";
  if (!all_within(s.beam_range_m(), kMaxSensorPositionM)) return "DVL beam range beyond 1e6 m";
  if (s.valid_beams() > 4) return "DVL valid_beams beyond 4";
  return nullptr;
}

const char* invalid_reason(const msg::AltimeterSample& s) {
  if (const char* why = invalid_sensor_time(s)) return why;
  if (!std::isfinite(s.range_m()) || !std::isfinite(s.confidence_pct())) {
    return "altimeter is NaN/Inf";
  }
  if (s.range_m() < 0.0 || s.range_m() > kMaxSensorPositionM) {
    return "altimeter range outside [0, 1e6] m";
  }
  if (s.confidence_pct() < 0.0 || s.confidence_pct() > 100.0) {
    return "altimeter confidence outside [0, 100] %";
  }
  return nullptr;
}

const char* invalid_reason(const msg::DepthSample& s) {
  if (const char* why = invalid_sensor_time(s)) return why;
  if (!std::isfinite(s.depth_m())) return "depth is NaN/Inf";
  if (std::abs(s.depth_m()) > kMaxSensorPositionM) return "depth beyond 1e6 m";
  return nullptr;
}

const char* invalid_reason(const msg::AhrsSample& s) {
  if (const char* why = invalid_sensor_time(s)) return why;
  if (!all_finite(s.euler()) || !all_finite(s.angular_rate())) return "AHRS is NaN/Inf";
  if (!all_within(s.euler(), M_PI + 1e-9)) return "AHRS angle beyond ±π";
  if (!all_within(s.angular_rate(), kMaxSensorRateRadS)) return "AHRS rate beyond 100 rad/s";
  return nullptr;
}

const char* invalid_reason(const msg::UsblSample& s) {
  if (const char* why = invalid_sensor_time(s)) return why;
  if (!all_finite(s.position_ned()) || !std::isfinite(s.slant_range_m()) ||
      !std::isfinite(s.sigma_m())) {
    return "USBL is NaN/Inf";
  }
  if (!all_within(s.position_ned(), kMaxSensorPositionM)) return "USBL position beyond 1e6 m";
  if (s.slant_range_m() < 0.0 || s.sigma_m() < 0.0) return "USBL range or sigma is negative";
  return nullptr;
}

const char* invalid_reason(const msg::NavState& s) {
  if (!valid_time(s.sim_time())) return "sim_time is not a finite time >= 0";
  if (!all_finite(s.eta()) || !all_finite(s.nu()) || !all_finite(s.gyro_bias())) {
    return "estimate is NaN/Inf";
  }
  if (!all_finite(s.covariance()) || !all_finite(s.sigma())) return "covariance is NaN/Inf";
  for (int i = 0; i < 3; ++i) {
    if (std::abs(s.eta()[i]) > kMaxSensorPositionM) return "position beyond 1e6 m";
    if (std::abs(s.eta()[3 + i]) > M_PI + 1e-9) return "angle beyond ±π";
    if (std::abs(s.nu()[i]) > kMaxSensorSpeedMS) return "velocity beyond 50 m/s";
    if (std::abs(s.nu()[3 + i]) > kMaxSensorRateRadS) return "rate beyond 100 rad/s";
  }
  for (int i = 0; i < 12; ++i) {
    if (s.covariance()[13 * i] < 0.0 || s.sigma()[i] < 0.0) return "variance is negative";
  }
  if (!std::isfinite(s.command_scale())) return "command_scale is NaN/Inf";
  if (!std::isfinite(s.last_fused_time())) return "last_fused_time is NaN/Inf";
  if (!std::isfinite(s.altitude_m())) return "altitude is NaN/Inf";
  if (std::abs(s.altitude_m()) > kMaxSensorPositionM) return "altitude beyond 1e6 m";
  return nullptr;
}

const char* invalid_reason(const msg::SeabedContact& s) {
  if (!valid_time(s.sim_time())) return "sim_time is not a finite time >= 0";
  if (!std::isfinite(s.normal_force_n()) || !all_finite(s.force_ned()) ||
      !all_finite(s.wrench_body()) || !std::isfinite(s.max_penetration_m()) ||
      !std::isfinite(s.lowest_clearance_m()) || !std::isfinite(s.seabed_depth_m()) ||
      !std::isfinite(s.altitude_m())) {
    return "contact is NaN/Inf";
  }
  if (s.normal_force_n() < 0.0 || s.max_penetration_m() < 0.0) {
    return "normal force or penetration is negative";
  }
  if (std::abs(s.seabed_depth_m()) > kMaxSensorPositionM ||
      std::abs(s.altitude_m()) > kMaxSensorPositionM) {
    return "depth or altitude beyond 1e6 m";
  }
  return nullptr;
}

const char* invalid_reason(const msg::Tether& s) {
  if (!valid_time(s.sim_time())) return "sim_time is not a finite time >= 0";
  const std::size_t values = s.node_position_ned().size();
  if (s.segments() < 2 || s.segments() + 1 > static_cast<std::uint32_t>(kMaxTetherNodes) ||
      values != 3 * (static_cast<std::size_t>(s.segments()) + 1)) {
    return "node_position_ned is not 3 (segments + 1) values, segments in [2, 500]";
  }
  for (double v : s.node_position_ned()) {
    if (!std::isfinite(v)) return "a node position is NaN/Inf";
    if (std::abs(v) > kMaxSensorPositionM) return "a node position is beyond 1e6 m";
  }
  const double forces[] = {s.top_tension_n(), s.vehicle_tension_n(), s.max_tension_n(),
                           s.breaking_strength_n()};
  for (double f : forces) {
    if (!std::isfinite(f)) return "a tension is NaN/Inf";
    if (f < 0.0 || f > kMaxTetherForceN) return "a tension is outside [0, 1e9] N";
  }
  if (!all_finite(s.vehicle_force_ned()) || !all_within(s.vehicle_force_ned(), kMaxTetherForceN)) {
    return "the force on the vehicle is NaN/Inf or beyond 1e9 N";
  }
  if (!std::isfinite(s.length_m()) || !(s.length_m() > 0.0) || s.length_m() > 1e4) {
    return "length is not in (0, 1e4] m";
  }
  return nullptr;
}

const char* invalid_reason(const msg::SensorCommand& s) {
  if (!valid_time(s.sim_time())) return "sim_time is not a finite time >= 0";
  if (s.command_id() == 0) return "command_id is 0";
  if (!valid_time(s.apply_at_s())) return "apply_at_s is not a finite time >= 0";
  switch (s.kind()) {
    case msg::SENSOR_CMD_DVL_DROPOUT:
      if (!(s.duration_s() > 0.0 && s.duration_s() <= kMaxSensorFaultDurationS)) {
        return "duration is not a time in (0, 1e6] s";
      }
      return nullptr;
    case msg::SENSOR_CMD_DEPTH_BIAS:
      if (!std::isfinite(s.depth_bias_m()) || std::abs(s.depth_bias_m()) > kMaxDepthBiasStepM) {
        return "depth bias is NaN/Inf or beyond 1000 m";
      }
      return nullptr;
    case msg::SENSOR_CMD_HEADING_JUMP:
      if (!std::isfinite(s.heading_jump_deg()) ||
          std::abs(s.heading_jump_deg()) > kMaxHeadingJumpDeg) {
        return "heading jump is NaN/Inf or beyond 360 deg";
      }
      return nullptr;
    case msg::SENSOR_CMD_CLEAR:
      return nullptr;
  }
  return "kind is not a sensor command";
}

const char* sensor_command_name(msg::SensorCommandKind kind) {
  switch (kind) {
    case msg::SENSOR_CMD_DVL_DROPOUT:
      return "dvl_dropout";
    case msg::SENSOR_CMD_DEPTH_BIAS:
      return "depth_bias";
    case msg::SENSOR_CMD_HEADING_JUMP:
      return "heading_jump";
    case msg::SENSOR_CMD_CLEAR:
      return "clear";
  }
  return "unknown";
}

std::int64_t wall_time_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace rovsim
