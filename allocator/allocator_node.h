// rov_allocator — turns the controller's body wrench into eight thrust commands.
//
//   in:   rovsim/wrench_cmd  (WrenchCommand)    requested body wrench
//         rovsim/disturbance (Disturbance)      thruster health from each sample's sim time on;
//                               in lockstep a wrench for a state at t is held until the sample
//                               valid until t has been heard (the plant stepped with it)
//         rovsim/disturbance_active (DisturbanceActive)  thruster health, TRANSIENT_LOCAL, for
//                               an allocator that starts after a fault. On a change the
//                               allocation is rebuilt over the thrusters that work
//                               (set_thruster_efficiency, from the first wrench whose sim time
//                               is past the health sample's: keyed to sim time, not arrival)
//   out:  rovsim/thrust_cmd  (ThrusterCommand)  thrusts, achieved wrench, saturation flags
//   keys: clock, cpus, rate_hz, vehicle_file, wrench_reject_factor, failsafe.timeout_s, dds.*
//
// Every wrench command is allocated as it arrives, on the DDS thread that delivers it, in both
// clocks: the thrust for a state is out one DDS hop after its wrench, and none is skipped.
// rate_hz is the rate at which wrench commands are expected (the controller's rate): the
// node's timer ticks at it for what needs a clock rather than a sample — the "waiting for"
// message, and the stale-command failsafe: once a wrench command has arrived, no further one for
// failsafe.timeout_s of wall time (steady clock) trips it (real time only: in lockstep the plant
// waits for its inputs), logged once, and every tick then
// publishes zero thrust (ThrusterCommand.failsafe) until a wrench command comes again, logged
// once too. A second writer on wrench_cmd is not heard (common/topic_endpoints.h).
// Allocation: least thrust, |f_i| <= f_max, the direction of an out-of-reach wrench kept.
//
// A component (issue 19): allocator_node() is what rov_main.cpp runs alone and what rov_sim hosts
// beside other components in one process, with the same YAML, topics, QoS and failsafes.
#pragma once

#include "common/node_main.h"

namespace rovsim {

NodeSpec allocator_node();

}  // namespace rovsim
