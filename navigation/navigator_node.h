// rov_navigator — the navigation filter of issue 21: fuses the sensors into an estimate of the
// state, answering the plant's states on sim time.
//
//   in:   rovsim/state            (VehicleState)  sim time, seq, running, command_scale of each
//                                                 state (KEEP_ALL); its true η, ν only once,
//                                                 to start the filter (navigation/navigator.h)
//         rovsim/sensors/dvl, …/depth, …/ahrs, …/usbl   the sensor samples (KEEP_ALL)
//         rovsim/thrust_cmd       (ThrusterCommand) prediction: vehicle_model only: the
//                                                 achieved wrench, the model's input (KEEP_ALL)
//   out:  rovsim/nav_state        (NavState)      the estimate and its covariance at the sim
//                                                 time of each state answered, naming its seq
//   keys: clock, cpus, rate_hz, sensors_file, prediction, vehicle_file, process_noise.*,
//         start, initial_guess.*,
//         max_step_s, max_delay_s,
//         history_capacity, initial_sigma.*, dds.*
//
// The filter: a 17-state EKF (navigation/navigation_filter.h says which and why), with the
// sensors' σ read from sensors_file, late samples re-fused in time order, lost ones skipped.
// A state whose sim time reaches the next tick of rate_hz (common/sim_schedule.h) is answered;
// a repeated state gets the same estimate again, naming the repeat's seq.
//   lockstep: a state is answered once every sensor sample published by its sim time has
//             arrived (the same SensorTimeline as rov_sensors says how many): the estimate
//             never depends on DDS timing; with the vehicle model it also waits for the thrust
//             command acting since the previous state. With state_source: estimate the controller
//             answers nav_state, so the plant waits for it; otherwise the navigator follows the
//             plant, queueing the states it has not answered yet.
//   realtime: each state is answered at once, with the samples arrived by then.
// While the plant holds t = 0, each state is answered with itself (initialized = false).
//
// A component: navigator_node() is what navigation/main.cpp runs alone and what rov_sim hosts.
#pragma once

#include "common/node_main.h"

namespace rovsim {

NodeSpec navigator_node();

}  // namespace rovsim
