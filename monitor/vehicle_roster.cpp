#include "monitor/vehicle_roster.h"

#include <cstdio>

namespace rovsim {

std::optional<std::uint32_t> vehicle_of_state_topic(const std::string& wire_name, bool ros2_names) {
  std::string name = wire_name;
  if (ros2_names) {
    if (name.rfind("rt/", 0) != 0) return std::nullopt;
    name = name.substr(3);
  }
  if (name == "rovsim/state") return 1;
  const std::string prefix = "rovsim/rov", suffix = "/state";
  if (name.size() <= prefix.size() + suffix.size() || name.rfind(prefix, 0) != 0 ||
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) {
    return std::nullopt;
  }
  const std::string digits =
      name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  if (digits.empty() || digits.size() > 9 ||
      digits.find_first_not_of("0123456789") != std::string::npos) {
    return std::nullopt;
  }
  const auto vehicle = static_cast<std::uint32_t>(std::stoul(digits));
  if (vehicle == 1) return std::nullopt;  // vehicle 1 is on rovsim/state
  return vehicle;
}

std::string render_vehicle_line(const VehicleLine& line) {
  char text[200];
  if (line.states == 0) {
    std::snprintf(text, sizeof text, "vehicle %u  (discovered, no state yet)", line.vehicle);
  } else {
    std::snprintf(text, sizeof text,
                  "vehicle %u  t=%.3f s  %s  pos=(%.2f,%.2f,%.2f) ψ=%.3f  state %.0f Hz",
                  line.vehicle, line.sim_time, line.running ? "run " : "hold", line.position.x(),
                  line.position.y(), line.position.z(), line.yaw, line.state_hz);
  }
  return text;
}

}  // namespace rovsim
