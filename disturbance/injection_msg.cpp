#include "disturbance/injection_msg.h"

namespace rovsim {

namespace {

msg::ForceFrame frame_to_msg(ForceFrame frame) {
  return frame == ForceFrame::kNed ? msg::FORCE_FRAME_NED : msg::FORCE_FRAME_BODY;
}

ForceFrame frame_from_msg(msg::ForceFrame frame) {
  return frame == msg::FORCE_FRAME_NED ? ForceFrame::kNed : ForceFrame::kBody;
}

}  // namespace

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
  return c;
}

void to_msg(const ActiveDisturbance& a, double t, msg::DisturbanceActive& out) {
  out.sim_time(t);
  out.preset(preset_to_msg(a.preset));
  out.amplitude(a.amplitude_n);
  out.scale(a.scale);
  out.force_active(a.force_active);
  for (int i = 0; i < kDof; ++i) out.force()[i] = a.force.wrench[i];
  out.force_frame(frame_to_msg(a.force.frame));
  out.force_pulse(a.force.pulse);
  out.force_start(a.force_start);
  out.force_until(a.force_until);
  out.force_remaining_s(a.force_active && a.force_until >= 0.0 ? std::max(0.0, a.force_until - t)
                                                               : -1.0);
  out.current_mode(a.current_mode == CurrentMode::kOverride ? msg::CURRENT_MODE_OVERRIDE
                   : a.current_mode == CurrentMode::kOff    ? msg::CURRENT_MODE_OFF
                                                            : msg::CURRENT_MODE_MODEL);
  out.current_speed(a.current_speed_m_s);
  out.current_direction_deg(a.current_direction_deg);
  out.thruster_efficiency().assign(a.thruster_efficiency.data(),
                                   a.thruster_efficiency.data() + a.thruster_efficiency.size());
}

ActiveDisturbance from_msg(const msg::DisturbanceActive& m) {
  ActiveDisturbance a;
  a.preset = preset_from_msg(m.preset());
  a.amplitude_n = m.amplitude();
  a.scale = m.scale();
  a.force_active = m.force_active();
  for (int i = 0; i < kDof; ++i) a.force.wrench[i] = m.force()[i];
  a.force.frame = frame_from_msg(m.force_frame());
  a.force.pulse = m.force_pulse();
  a.force_start = m.force_start();
  a.force_until = m.force_until();
  a.force.duration_s = a.force_until >= 0.0 ? a.force_until - a.force_start : 0.0;
  a.current_mode = m.current_mode() == msg::CURRENT_MODE_OVERRIDE ? CurrentMode::kOverride
                   : m.current_mode() == msg::CURRENT_MODE_OFF    ? CurrentMode::kOff
                                                                  : CurrentMode::kModel;
  a.current_speed_m_s = m.current_speed();
  a.current_direction_deg = m.current_direction_deg();
  const auto& efficiency = m.thruster_efficiency();
  a.thruster_efficiency =
      ThrustVector::Map(efficiency.data(), static_cast<Eigen::Index>(efficiency.size()));
  return a;
}

}  // namespace rovsim
