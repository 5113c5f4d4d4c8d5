// rov_monitor vehicles: every vehicle on the domain, told apart by the name of its state topic
// (common/topic_names.h), one line each. No DDS here.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "common/types.h"

namespace rovsim {

// The vehicle whose state a topic of that wire name carries, in the naming of
// common/topic_names.h: rovsim/state → 1, rovsim/rov<N>/state → N (N ≠ 1), with rt/ in front
// when ros2_names (and only then); empty for any other topic.
std::optional<std::uint32_t> vehicle_of_state_topic(const std::string& wire_name, bool ros2_names);

struct VehicleLine {
  std::uint32_t vehicle = 0;
  std::uint64_t states = 0;  // received so far
  double state_hz = 0.0;     // [Hz] over the last display period
  double sim_time = 0.0;     // [s] of its latest state
  bool running = false;
  Vector3d position = Vector3d::Zero();  // [m] NED
  double yaw = 0.0;                      // [rad]
};

// "vehicle 2  t=12.345 s  run   pos=(1.23,-0.46,2.00) ψ=0.123  state 200 Hz" ("hold" before
// sim time starts), or "vehicle 2  (discovered, no state yet)" before its first state.
std::string render_vehicle_line(const VehicleLine& line);

}  // namespace rovsim
