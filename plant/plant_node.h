// rov_plant — the vehicle: integrates the 6-DOF model and owns sim time.
//
//   in:   rovsim/thrust_cmd   (ThrusterCommand)  thrust per thruster, held until the next one
//         rovsim/disturbance  (Disturbance)      current, external body wrench, waves and
//                                    thruster health (efficiency per thruster: 0 failed; none:
//                                    all healthy), held likewise: a step takes the health of
//                                    the disturbance sample it integrates with
//         rovsim/recorder_progress (RecorderProgress)  lockstep: how far each recorder's
//                                    record is complete (RecorderGate below); real time in a
//                                    container: whether its monitors of this vehicle are ready
//   out:  rovsim/state        (VehicleState)     every rates.state_hz of sim time
//   keys: clock, cpus, vehicle_file, rates.{physics_hz,state_hz},
//         thruster_time_constant_s, initial.{eta,nu}, start_wait_s, input_bounds.*, lockstep.*,
//         restart.*, failsafe.timeout_s, dds.*; flag --fresh
//
// Restarts (plant/plant_checkpoint.h): while it runs the plant keeps a checkpoint of its state
// (restart.checkpoint_file, every restart.checkpoint_every_s of wall time) and removes it when
// it stops cleanly. Started again after a kill, with its same command line, it finds the file
// and continues the run where it was — sim time, pose, velocity, thruster lag, state seq —
// unless the file is older than restart.resume_within_s or --fresh is given (a new run at t = 0).
//
// Sim time stays at 0 (running = false, state published on the wall clock) until a thrust
// command and a disturbance sample have arrived (in a container that hosts this vehicle's
// monitor, and the monitor is ready too: NodeContext::container_recorders), or start_wait_s
// has passed. Then the state at t = 0 is published, and each state period integrates
// physics_hz/state_hz RK4 steps with the inputs held, and publishes the state at its end:
//   realtime: on the wall clock, one state period per period of state_hz. The controller and
//             the allocator answer each state as it arrives (their DDS callbacks), so the
//             thrust answering state k is normally in before the tick that integrates
//             [t_k, t_k+1) reads its inputs, one period later; a tick that finds it missing
//             waits for it at most until one period after state k actually went out (a late
//             tick of the plant's own does not shorten the loop's period; never more than half
//             a period, so the schedule holds), then steps anyway;
//   lockstep: as soon as the inputs for the current sim time are in — a held input is good
//             until its valid_until; past that the plant waits for the sample answering the
//             state it published, asks again every lockstep.resend_s and reports a stall every
//             lockstep.stall_report_s. It never runs ahead. It also waits, at t = 0, for
//             lockstep.recorders recorders to be ready, and then never leads the slowest by
//             more than lockstep.recorder_lead_s (RecorderGate): a recorder misses nothing.
// The loop checks itself (plant/loop_timeliness.h): each state reports the state_seq of the
// thrust applied over the step it closes and whether that thrust answered the state that opened
// the step (thrust_state_seq, thrust_on_time); the stop log gives the count of such steps.
// Thrust failsafe (real time only; ThrustFailsafe below): a thruster driver's watchdog.
//
// A component (issue 19): plant_node() is what rov_main.cpp runs alone and what rov_sim hosts
// beside other components in one process, with the same YAML, topics, QoS and failsafes.
#pragma once

#include "common/node_main.h"

namespace rovsim {

NodeSpec plant_node();

}  // namespace rovsim
