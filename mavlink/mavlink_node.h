// rov_mavlink — the vehicle as an ArduSub-compatible MAVLink 2 system over UDP, which
// QGroundControl (or any MAVLink ground station) connects to (docs/pilot.md).
//
//   in:   rovsim/state (VehicleState), or rovsim/nav_state (NavState) with state_source:
//         estimate: the state the controller uses; rovsim/thrust_cmd (ThrusterCommand) for
//         SERVO_OUTPUT_RAW; rovsim/controller_status (ControllerStatus) for what the controller
//         flies (the HEARTBEAT's mode and armed flag). kView readers: they cost the loop nothing
//         UDP on address:port (vehicle N: port + N − 1): MAVLink 2 frames from any peer
//   out:  UDP to gcs_address:gcs_port and to every peer heard within peer_timeout_s: HEARTBEAT
//         and the telemetry streams (mavlink/streams.h) at their rates; COMMAND_ACK and
//         requested messages to the sender (mavlink/mavlink_vehicle.h)
//         rovsim/controller_cmd (ControllerCommand, TRANSIENT_LOCAL): the pilot's input (mode,
//         armed, sticks: command/pilot_input.h) each time it changes, and GUIDED's waypoints
//   keys: address, port, gcs_address, gcs_port, max_peers, peer_timeout_s, loop_hz,
//         receive_buffer_bytes, max_datagrams_per_tick, max_datagram_bytes, state_source,
//         origin.*, water.*, streams.*, pilot.*, controller_timeout_s, vehicle_file, cpus, dds.*
//         (config/paper/mavlink.yaml)
//   rate: loop_hz on the wall clock: the socket drained (at most max_datagrams_per_tick), then
//         the streams due sent. Time in the messages (time_boot_ms) is the node's wall time since
//         it started, as an autopilot's is since boot. The clock key is read and ignored.
//
// System id = the vehicle id (dds.vehicle_id, --vehicle), component 1. Off unless asked for:
// no scenario starts it by default (scripts/launch --mavlink, rov_sim --nodes …,mavlink).
#pragma once

#include "common/node_main.h"

namespace rovsim {

NodeSpec mavlink_node();

}  // namespace rovsim
