// The monitor's live view: a dashboard redrawn in place on a terminal, one plain line otherwise.
//
// The dashboard is plain ANSI (cursor home, erase line, colour), not ncurses: it only draws, it
// reads no keys, so a pure function from snapshot to text is all it needs, and that function is
// tested as text. ncurses would own the terminal and its signals, next to the node's own
// SIGINT handling and its log lines on stderr.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "common/types.h"
#include "monitor/loop_timing.h"
#include "monitor/topic_activity.h"

namespace rovsim {

// What rov_inject has changed on top of the scenario's own disturbance (issue 4), as the
// generator reports it on rovsim/disturbance_active; `known` stays false until it has.
struct DisturbanceOverrides {
  bool known = false;
  double preset_scale = 1.0;           // `scale F` on the preset's force
  bool force_active = false;           // an injected force/moment is applied
  Vector6d force = Vector6d::Zero();   // [N, N·m] its FX FY FZ MX MY MZ (a pulse's peak)
  std::string force_frame = "body";    // body | ned
  bool force_pulse = false;            // half-sine pulse rather than a step
  double force_remaining_s = -1.0;     // [s] sim time left; < 0: until cleared
  std::string current_mode = "model";  // model (eq. 23) | off | override
  std::string last_command;            // e.g. "applied: force 3000 0 0 for 5 s"; "": none
};

// The navigation error (issue 21, monitor.yaml record_sensing): the navigator's estimate
// against the true state at the same sim time (monitor/navigation_error.h).
struct NavigationView {
  bool known = false;                           // a nav_state matched to a state yet
  Vector6d eta_error = Vector6d::Zero();        // [m, rad] η̂ − η
  Vector6d eta_three_sigma = Vector6d::Zero();  // [m, rad] the filter's 3σ of η̂
  double position_rms_m = 0.0;                  // [m] over the run so far
};

// The seabed (issue 29, monitor.yaml record_seabed): the plant's contact with it, as
// rovsim/seabed_contact reports it; `known` stays false until it has.
struct SeabedView {
  bool known = false;
  bool on_bottom = false;  // a contact point is in the seabed
  int points_in_contact = 0;
  double normal_force_n = 0.0;  // [N]
  double altitude_m = 0.0;      // [m] the body origin's true height above the seabed
  double seabed_depth_m = 0.0;  // [m] below the body origin
};

// The tether (issue 30, monitor.yaml record_tether): the plant's cable, as rovsim/tether
// reports it; `known` stays false until it has.
struct TetherView {
  bool known = false;
  int segments = 0;
  double vehicle_tension_n = 0.0;       // [N] at the vehicle's attachment point
  double top_tension_n = 0.0;           // [N] at the top (the boat)
  double max_tension_n = 0.0;           // [N] the largest segment tension now
  double breaking_strength_n = 0.0;     // [N]
  bool over_breaking_strength = false;  // now
  std::uint64_t samples_over = 0;       // samples of the run past the breaking strength so far
  double largest_tension_n = 0.0;       // [N] the largest of the run so far
};

// The pilot (issue 28) as rovsim/controller_status reports it: the mode the controller flies
// under the pilot's input, and the failsafes of the pilot's link (rov_mavlink) with the action
// each took (command/pilot_input.h pilot_failsafe_action); `known` stays false until a status
// has said the controller is under the pilot or a link failsafe has tripped.
struct PilotView {
  bool known = false;
  bool active = false;  // the controller flies the pilot's input
  std::string mode;     // "alt_hold"
  bool armed = false;
  std::string gcs_failsafe;    // "surface"; "": not tripped (the ground station's heartbeat)
  std::string input_failsafe;  // "sticks neutral"; "": not tripped (the pilot's input)
};

struct MonitorSnapshot {
  double sim_time = 0.0;  // [s] latest seen
  bool running = false;   // false while the plant holds t = 0
  bool lockstep = false;
  std::uint32_t vehicle_id = 1;
  std::vector<TopicActivity> topics;
  LoopTimingSummary loop;  // state → thrust_cmd latency and on-time steps so far
  // What the record misses so far (a late start, resets, rewinds, outages), one line each.
  std::vector<std::string> record_notes;

  Vector6d eta = Vector6d::Zero();                 // [m, rad] pose (NED)
  Vector6d eta_desired = Vector6d::Zero();         // [m, rad]
  Vector6d error = Vector6d::Zero();               // e = η − η_d
  Vector3d relative_error_pct = Vector3d::Zero();  // against the amplitudes seen so far
  Vector6d d_hat = Vector6d::Zero();               // [m/s², rad/s²]
  std::string law = "?";                           // asm | smc
  std::string reference = "?";                     // spiral | hold | …
  bool adaptation_frozen = false;
  // Failsafes (docs/failsafes-and-restarts.md "Failsafes") as the status topics report them.
  bool allocator_failsafe = false;   // ThrusterCommand.failsafe: zero thrust, no wrench
  bool controller_failsafe = false;  // ControllerStatus.failsafe: no state, not commanding
  bool plant_failsafe = false;       // VehicleState.thrust_failsafe: zero thrust applied
  PilotView pilot;  // ControllerStatus.pilot_*: the pilot's mode and link failsafes

  // One entry per thruster of the vehicle (its vehicle file): set_thruster_limits() sizes them.
  ThrustVector thrust;         // [N] commanded
  ThrusterFlags saturated;     // at a limit
  ThrustVector max_forward;    // [N] the vehicle file's max_forward_n
  ThrustVector max_reverse;    // [N] max_reverse_n (positive)
  double command_scale = 1.0;  // achieved = scale · requested wrench
  // Health per thruster: 1 nominal, 0 failed, in between weakened (issue 4: thruster N
  // fail|restore|efficiency E). All ones until the health topic reports.
  ThrustVector thruster_efficiency;

  // Sizes every per-thruster member for these limits: zero thrust, all healthy.
  void set_thruster_limits(const ThrustVector& forward, const ThrustVector& reverse) {
    max_forward = forward;
    max_reverse = reverse;
    thrust = ThrustVector::Zero(forward.size());
    saturated = ThrusterFlags::Constant(forward.size(), false);
    thruster_efficiency = ThrustVector::Ones(forward.size());
  }

  std::string disturbance_preset = "?";            // none | small | medium | large
  double disturbance_amplitude_n = 0.0;            // [N] A of that preset
  Vector3d current_ned = Vector3d::Zero();         // [m/s]
  double current_speed = 0.0;                      // [m/s]
  double current_direction_deg = 0.0;              // [deg] from north towards east
  Vector6d disturbance_wrench = Vector6d::Zero();  // [N, N·m] body, what the plant applies
  DisturbanceOverrides overrides;
  NavigationView navigation;
  SeabedView seabed;
  TetherView tether;
};

// Below this efficiency a thruster shows as FAILED rather than weak.
constexpr double kFailedEfficiency = 1e-3;

// Below this on-time fraction the loop line is highlighted (issue 10's bar is 99 %).
constexpr double kOnTimeWarning = 0.99;

// The dashboard, one line per '\n', with ANSI colours when `colour` (stale topics, a loop
// below kOnTimeWarning on time and weak thrusters yellow, saturated and failed thrusters red).
std::string render_dashboard(const MonitorSnapshot& snapshot, bool colour);
// The dashboard as a terminal frame: drawn over the previous one from the top-left corner.
std::string terminal_frame(const std::string& dashboard);
// One line for logs and pipes.
std::string render_line(const MonitorSnapshot& snapshot);

}  // namespace rovsim
