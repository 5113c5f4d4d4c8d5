// rov_monitor vehicles: every vehicle on the domain, told apart by the name of its state topic
// (common/topic_names.h), one line each. No DDS here.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "common/types.h"

namespace rovsim {

// The vehicle whose state a topic of that wire name carries: rovsim/state → 1,
// rovsim/rov<N>/state → N, either with rt/ in front; empty for any other topic.
std::optional<std::uint32_t> vehicle_of_state_topic(const std::string& wire_name);

struct VehicleLine {
  std::uint32_t vehicle = 0;
  std::uint64_t states = 0;  // received so far
  double state_hz = 0.0;     // [Hz] over the last display period
  double sim_time = 0.0;     // [s] of its latest state
  bool running = false;
  Vector3d position = Vector3d::Zero();  // [m] NED
  double yaw = 0.0;                      // [rad]
};

// "vehicle 2  t=12.345 s  run   pos=(1.23,-0.45,2.00) ψ=0.123  state 200 Hz", or "vehicle 2
// (rovsim/rov2/state discovered, no state yet)" before its first state.
std::string render_vehicle_line(const VehicleLine& line);

}  // namespace rovsim
