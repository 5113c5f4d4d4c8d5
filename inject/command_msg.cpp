#include "inject/command_msg.h"

#include <random>

namespace rovsim {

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
  }
  out.waypoint(r.waypoint);
  out.law(r.law == SteeringLaw::kSmc ? msg::LAW_SMC : msg::LAW_ASM);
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
