#include "command/command_msg.h"

#include <random>

namespace rovsim {

msg::ForceFrame frame_to_msg(ForceFrame frame) {
  return frame == ForceFrame::kNed ? msg::FORCE_FRAME_NED : msg::FORCE_FRAME_BODY;
}

ForceFrame frame_from_msg(msg::ForceFrame frame) {
  return frame == msg::FORCE_FRAME_NED ? ForceFrame::kNed : ForceFrame::kBody;
}

msg::WaveKind wave_kind_to_msg(WaveKind kind) {
  switch (kind) {
    case WaveKind::kNone:
      return msg::WAVES_NONE;
    case WaveKind::kRegular:
      return msg::WAVES_REGULAR;
    case WaveKind::kJonswap:
      return msg::WAVES_JONSWAP;
  }
  return msg::WAVES_NONE;
}

WaveKind wave_kind_from_msg(msg::WaveKind kind) {
  switch (kind) {
    case msg::WAVES_NONE:
      return WaveKind::kNone;
    case msg::WAVES_REGULAR:
      return WaveKind::kRegular;
    case msg::WAVES_JONSWAP:
      return WaveKind::kJonswap;
  }
  return WaveKind::kNone;
}

void sea_to_msg(const SeaState& sea, msg::Disturbance& out) {
  out.wave_kind(wave_kind_to_msg(sea.kind));
  out.wave_height(sea.height_m);
  out.wave_period(sea.period_s);
  out.wave_direction_deg(sea.direction_deg);
  out.wave_gamma(sea.gamma);
  out.wave_spreading_n(sea.spreading_n);
  out.wave_components(static_cast<std::uint32_t>(sea.components));
  out.wave_seed(sea.seed);
  out.wave_min_frequency_factor(sea.min_frequency_factor);
  out.wave_max_frequency_factor(sea.max_frequency_factor);
  out.wave_ramp_s(sea.ramp_s);
  out.wave_start_time(sea.start_time_s);
  out.water_depth(sea.depth_m);
  out.gravity(sea.gravity_m_s2);
}

SeaState sea_from_msg(const msg::Disturbance& m) {
  SeaState sea;
  switch (m.wave_kind()) {
    case msg::WAVES_NONE:
      return sea;  // calm: the other fields are not looked at
    case msg::WAVES_REGULAR:
      sea.kind = WaveKind::kRegular;
      break;
    case msg::WAVES_JONSWAP:
      sea.kind = WaveKind::kJonswap;
      break;
    default:
      // An enumerator this build does not know: not a sea to build (invalid_reason refuses it).
      sea.kind = WaveKind::kJonswap;
      sea.components = 0;
      return sea;
  }
  sea.height_m = m.wave_height();
  sea.period_s = m.wave_period();
  sea.direction_deg = m.wave_direction_deg();
  sea.gamma = m.wave_gamma();
  sea.spreading_n = m.wave_spreading_n();
  sea.components = m.wave_components() > 100000u ? 0 : static_cast<int>(m.wave_components());
  sea.seed = m.wave_seed();
  sea.min_frequency_factor = m.wave_min_frequency_factor();
  sea.max_frequency_factor = m.wave_max_frequency_factor();
  sea.ramp_s = m.wave_ramp_s();
  sea.start_time_s = m.wave_start_time();
  sea.depth_m = m.water_depth();
  sea.gravity_m_s2 = m.gravity();
  return sea;
}

msg::DisturbancePreset preset_to_msg(DisturbancePreset preset) {
  switch (preset) {
    case DisturbancePreset::kNone:
      return msg::PRESET_NONE;
    case DisturbancePreset::kSmall:
      return msg::PRESET_SMALL;
    case DisturbancePreset::kMedium:
      return msg::PRESET_MEDIUM;
    case DisturbancePreset::kLarge:
      return msg::PRESET_LARGE;
    case DisturbancePreset::kCustom:
      return msg::PRESET_CUSTOM;
  }
  return msg::PRESET_NONE;
}

DisturbancePreset preset_from_msg(msg::DisturbancePreset preset) {
  switch (preset) {
    case msg::PRESET_NONE:
      return DisturbancePreset::kNone;
    case msg::PRESET_SMALL:
      return DisturbancePreset::kSmall;
    case msg::PRESET_MEDIUM:
      return DisturbancePreset::kMedium;
    case msg::PRESET_LARGE:
      return DisturbancePreset::kLarge;
    case msg::PRESET_CUSTOM:
      return DisturbancePreset::kCustom;
  }
  return DisturbancePreset::kNone;
}

void to_msg(const InjectionCommand& c, msg::DisturbanceCommand& out) {
  switch (c.kind) {
    case InjectionKind::kPreset:
      out.kind(msg::DISTURBANCE_CMD_PRESET);
      break;
    case InjectionKind::kScale:
      out.kind(msg::DISTURBANCE_CMD_SCALE);
      break;
    case InjectionKind::kForce:
      out.kind(msg::DISTURBANCE_CMD_FORCE);
      break;
    case InjectionKind::kCurrent:
      out.kind(msg::DISTURBANCE_CMD_CURRENT);
      break;
    case InjectionKind::kCurrentModel:
      out.kind(msg::DISTURBANCE_CMD_CURRENT_MODEL);
      break;
    case InjectionKind::kThruster:
      out.kind(msg::DISTURBANCE_CMD_THRUSTER);
      break;
    case InjectionKind::kClear:
      out.kind(msg::DISTURBANCE_CMD_CLEAR);
      break;
    case InjectionKind::kWaves:
      out.kind(msg::DISTURBANCE_CMD_WAVES);
      break;
  }
  out.preset(preset_to_msg(c.preset));
  out.scale(c.scale);
  for (int i = 0; i < kDof; ++i) out.force()[i] = c.force.wrench[i];
  out.frame(frame_to_msg(c.force.frame));
  out.duration_s(c.force.duration_s);
  out.pulse(c.force.pulse);
  out.current_speed(c.current_speed_m_s);
  out.current_direction_deg(c.current_direction_deg);
  out.thruster(static_cast<std::uint16_t>(c.thruster));
  out.thruster_action(c.thruster_action == ThrusterAction::kFail ? msg::THRUSTER_FAIL
                      : c.thruster_action == ThrusterAction::kRestore
                          ? msg::THRUSTER_RESTORE
                          : msg::THRUSTER_SET_EFFICIENCY);
  out.efficiency(c.efficiency);
  out.wave_kind(wave_kind_to_msg(c.wave_kind));
  out.wave_height(c.wave_height_m);
  out.wave_period(c.wave_period_s);
  out.wave_direction_deg(c.wave_direction_deg);
}

InjectionCommand from_msg(const msg::DisturbanceCommand& m) {
  InjectionCommand c;
  switch (m.kind()) {
    case msg::DISTURBANCE_CMD_PRESET:
      c.kind = InjectionKind::kPreset;
      break;
    case msg::DISTURBANCE_CMD_SCALE:
      c.kind = InjectionKind::kScale;
      break;
    case msg::DISTURBANCE_CMD_FORCE:
      c.kind = InjectionKind::kForce;
      break;
    case msg::DISTURBANCE_CMD_CURRENT:
      c.kind = InjectionKind::kCurrent;
      break;
    case msg::DISTURBANCE_CMD_CURRENT_MODEL:
      c.kind = InjectionKind::kCurrentModel;
      break;
    case msg::DISTURBANCE_CMD_THRUSTER:
      c.kind = InjectionKind::kThruster;
      break;
    case msg::DISTURBANCE_CMD_CLEAR:
      c.kind = InjectionKind::kClear;
      break;
    case msg::DISTURBANCE_CMD_WAVES:
      c.kind = InjectionKind::kWaves;
      break;
  }
  c.preset = preset_from_msg(m.preset());
  c.scale = m.scale();
  for (int i = 0; i < kDof; ++i) c.force.wrench[i] = m.force()[i];
  c.force.frame = frame_from_msg(m.frame());
  c.force.duration_s = m.duration_s();
  c.force.pulse = m.pulse();
  c.current_speed_m_s = m.current_speed();
  c.current_direction_deg = m.current_direction_deg();
  c.thruster = m.thruster();
  c.thruster_action = m.thruster_action() == msg::THRUSTER_FAIL ? ThrusterAction::kFail
                      : m.thruster_action() == msg::THRUSTER_RESTORE
                          ? ThrusterAction::kRestore
                          : ThrusterAction::kSetEfficiency;
  c.efficiency = m.efficiency();
  c.wave_kind = wave_kind_from_msg(m.wave_kind());
  c.wave_height_m = m.wave_height();
  c.wave_period_s = m.wave_period();
  c.wave_direction_deg = m.wave_direction_deg();
  return c;
}

void to_msg(const SteeringRequest& r, msg::ControllerCommand& out) {
  switch (r.kind) {
    case SteeringKind::kHold:
      out.kind(msg::CONTROLLER_CMD_HOLD);
      break;
    case SteeringKind::kWaypoint:
      out.kind(msg::CONTROLLER_CMD_WAYPOINT);
      break;
    case SteeringKind::kSpiral:
      out.kind(msg::CONTROLLER_CMD_SPIRAL);
      break;
    case SteeringKind::kLaw:
      out.kind(msg::CONTROLLER_CMD_LAW);
      break;
    case SteeringKind::kPilot:
      out.kind(msg::CONTROLLER_CMD_PILOT);
      break;
    case SteeringKind::kAltitude:
      out.kind(msg::CONTROLLER_CMD_ALTITUDE);
      break;
  }
  out.waypoint(r.waypoint);
  out.law(r.law == SteeringLaw::kSmc ? msg::LAW_SMC : msg::LAW_ASM);
  out.pilot_mode(static_cast<msg::PilotMode>(static_cast<int>(r.pilot.mode)));
  out.armed(r.pilot.armed);
  out.sticks(r.pilot.sticks);
  out.pilot_limits(r.pilot.limits);
  out.gcs_failsafe(static_cast<msg::PilotFailsafe>(static_cast<int>(r.pilot.gcs_failsafe)));
  out.input_failsafe(static_cast<msg::PilotFailsafe>(static_cast<int>(r.pilot.input_failsafe)));
  out.altitude_m(r.altitude_m);
  out.altitude_here(r.altitude_here);
}

SteeringRequest from_msg(const msg::ControllerCommand& m) {
  SteeringRequest r;
  switch (m.kind()) {
    case msg::CONTROLLER_CMD_HOLD:
      r.kind = SteeringKind::kHold;
      break;
    case msg::CONTROLLER_CMD_WAYPOINT:
      r.kind = SteeringKind::kWaypoint;
      break;
    case msg::CONTROLLER_CMD_SPIRAL:
      r.kind = SteeringKind::kSpiral;
      break;
    case msg::CONTROLLER_CMD_LAW:
      r.kind = SteeringKind::kLaw;
      break;
    case msg::CONTROLLER_CMD_PILOT:
      r.kind = SteeringKind::kPilot;
      break;
    case msg::CONTROLLER_CMD_ALTITUDE:
      r.kind = SteeringKind::kAltitude;
      break;
  }
  r.waypoint = m.waypoint();
  r.law = m.law() == msg::LAW_SMC ? SteeringLaw::kSmc : SteeringLaw::kAsm;
  r.pilot.mode = static_cast<PilotMode>(static_cast<int>(m.pilot_mode()));
  r.pilot.armed = m.armed();
  r.pilot.sticks = m.sticks();
  r.pilot.limits = m.pilot_limits();
  r.pilot.gcs_failsafe = static_cast<PilotFailsafe>(static_cast<int>(m.gcs_failsafe()));
  r.pilot.input_failsafe = static_cast<PilotFailsafe>(static_cast<int>(m.input_failsafe()));
  r.altitude_m = m.altitude_m();
  r.altitude_here = m.altitude_here();
  return r;
}

void to_msg(const SensorFaultRequest& r, msg::SensorCommand& out) {
  switch (r.kind) {
    case SensorFaultKind::kDvlDropout:
      out.kind(msg::SENSOR_CMD_DVL_DROPOUT);
      out.duration_s(r.value);
      break;
    case SensorFaultKind::kDepthBias:
      out.kind(msg::SENSOR_CMD_DEPTH_BIAS);
      out.depth_bias_m(r.value);
      break;
    case SensorFaultKind::kHeadingJump:
      out.kind(msg::SENSOR_CMD_HEADING_JUMP);
      out.heading_jump_deg(r.value);
      break;
    case SensorFaultKind::kClear:
      out.kind(msg::SENSOR_CMD_CLEAR);
      break;
  }
  out.apply_at_s(r.apply_at_s);
}

std::uint64_t new_command_id() {
  std::random_device device;
  const std::uint64_t high = device(), low = device();
  const std::uint64_t id = (high << 32) ^ low ^ static_cast<std::uint64_t>(wall_time_ns());
  return id == 0 ? 1 : id;
}

}  // namespace rovsim
