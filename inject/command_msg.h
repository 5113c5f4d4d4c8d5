// Where a parsed command (disturbance/inject_command.h) becomes the sample its receiver reads,
// for the two programs that send them: rov_inject and rov_foxglove (clientPublish). The
// disturbance commands convert through disturbance/injection_msg.h, the receiver's own place.
#pragma once

#include <cstdint>

#include "common/topics.h"
#include "disturbance/inject_command.h"

namespace rovsim {

// A steering request (hold / waypoint / spiral / law) as the command fields of a
// ControllerCommand (not the header, not command_id).
void to_msg(const SteeringRequest& request, msg::ControllerCommand& out);

// A sensor fault (sensor dvl_dropout / depth_bias / heading_jump / clear [--at S]) as the
// command fields of a SensorCommand (not the header, not command_id).
void to_msg(const SensorFaultRequest& request, msg::SensorCommand& out);

// A command_id for a new command: unique enough across processes and runs; never 0 (0 means
// "none" in the echoes).
std::uint64_t new_command_id();

}  // namespace rovsim
