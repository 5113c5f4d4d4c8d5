// rov_sensors — the navigation sensors of issue 21 on the plant's true state.
//
//   in:   rovsim/state            (VehicleState)   the true state, every sample (KEEP_ALL)
//         rovsim/sensor_cmd       (SensorCommand)  faults from rov_inject, TRANSIENT_LOCAL
//   out:  rovsim/sensors/dvl      (DvlSample)      at dvl.rate_hz of sim time
//         rovsim/sensors/depth    (DepthSample)    at depth.rate_hz
//         rovsim/sensors/ahrs     (AhrsSample)     at ahrs.rate_hz
//         rovsim/sensors/usbl     (UsblSample)     at usbl.rate_hz
//   keys: clock, cpus, seed, dvl.*, depth.*, ahrs.*, usbl.* (sensors/sensors_config.h,
//         config/paper-sensed/sensors.yaml documents each with its source), dds.*
//
// Both clocks work alike, on sim time: every running state is read as it arrives (the reader
// keeps all of them, so none is skipped); a sensor due at its sim time measures it
// (sensors/sensor_sampler.h) and its sample is published once sim time has passed its latency,
// stamped with the time it measured (measurement_time) and the time it was published
// (sim_time). Lost samples go out too, valid = false. The noise is seeded (seed), each sensor on
// its own stream, so a lockstep run is the same run every time. States while the plant holds
// t = 0 measure nothing; a repeated state (a lockstep resend) measures nothing again.
// A fault command is applied at the first running state at or after its apply_at_s (0: the
// next one), once per command_id, and logged:
// dvl_dropout (every DVL sample lost for duration_s), depth_bias (a step added to every later
// depth), heading_jump (added to every later heading), clear.
//
// A component: sensors_node() is what sensors/main.cpp runs alone and what rov_sim hosts.
#pragma once

#include "common/node_main.h"

namespace rovsim {

NodeSpec sensors_node();

}  // namespace rovsim
