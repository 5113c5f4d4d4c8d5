// The pilot's side of the link, as ArduSub takes it from its ground station: arm and disarm
// (MAV_CMD_COMPONENT_ARM_DISARM), the mode (MAV_CMD_DO_SET_MODE, SET_MODE), the sticks
// (MANUAL_CONTROL) and GUIDED's targets (SET_POSITION_TARGET_LOCAL_NED / _GLOBAL_INT), turned
// into the pilot's steering form (command/pilot_input.h) and waypoints. No DDS; time [s] as an
// argument.
//
// MANUAL_CONTROL in ArduSub's convention: x (forward), y (right), r (yaw right) in
// [−1000, 1000]; z (up) in [0, 1000] with 500 neutral. Each axis is scaled to [−1, 1], its dead
// zone taken out (apply_dead_zone) and multiplied by the joystick gain (JS_GAIN_DEFAULT). Only the
// ground station's (system gcs_sysid) sticks are taken, as ArduSub takes only SYSID_MYGCS's.
// Its buttons (mavlink/joystick_buttons.h, ArduSub's default functions unless BTNn_FUNCTION says
// otherwise) act on their press, before the sticks, armed or not: arm, disarm, arm toggle, the
// modes (as a mode command: one the vehicle cannot fly is refused with its reason), and the gain
// steps (gain inc / dec between JS_GAIN_MIN and JS_GAIN_MAX in JS_GAIN_STEPS settings, gain
// toggle 50 % / 100 %, each said as "Gain is 75%"). The camera mount, lights, trims, relays,
// servos and input hold have nothing to act on in rovsim: their presses are counted.
// A mode the vehicle cannot fly (ACRO, AUTO, …, or one needing a DOF it does not control) is
// refused with MAV_RESULT_DENIED and a reason (STATUSTEXT). A position target outside GUIDED
// is ignored, as ArduSub ignores it.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "command/pilot_input.h"
#include "mavlink/joystick_buttons.h"
#include "mavlink/messages.h"
#include "mavlink/telemetry.h"

namespace rovsim::mavlink {

struct PilotLinkSettings {
  std::uint8_t gcs_sysid = 255;    // SYSID_MYGCS
  double dead_zone = 0.05;         // of full stick, taken out of each axis
  double gain = 0.5;               // JS_GAIN_DEFAULT
  std::array<double, 4> limits{};  // PilotInput::limits: 0 = the controller's own
  DofMask controlled = all_dof();  // the vehicle's (vehicle file)
  TelemetrySettings origin;        // for GLOBAL_INT targets: lat/lon about the NED origin
  ButtonMap buttons = ButtonMap::ardusub_defaults();  // BTNn_FUNCTION, BTNn_SFUNCTION
  double gain_min = 0.25;                             // JS_GAIN_MIN
  double gain_max = 1.0;                              // JS_GAIN_MAX
  int gain_steps = 4;                                 // JS_GAIN_STEPS
};

class PilotLink {
 public:
  explicit PilotLink(const PilotLinkSettings& settings) : settings_(settings) { reset_gain(); }

  // Each returns the COMMAND_ACK result; `text` gets a line for STATUSTEXT ("" = none).
  std::uint8_t arm(bool armed, std::string& text);
  std::uint8_t set_mode(std::uint32_t custom_mode, std::string& text);
  // true when taken (from the ground station). Lines for STATUSTEXT (a button's arming, mode
  // refusal, gain) are added to `texts` with their MAV_SEVERITY.
  bool manual_control(const ManualControl& m, std::uint8_t sender_sysid, double now,
                      std::vector<std::pair<std::uint8_t, std::string>>& texts);
  // The joystick gain back to JS_GAIN_DEFAULT (settings().gain) within JS_GAIN_MIN..MAX, as
  // ArduSub's init_joystick; the gain buttons step it from there.
  void reset_gain();
  double gain() const { return gain_; }
  // Button presses of functions rovsim has nothing for (camera, lights, trims, relays, …).
  std::uint64_t unsimulated_presses() const { return unsimulated_presses_; }
  // The waypoint (x y z [m] NED, ψ [rad]) of a GUIDED target; nullopt outside GUIDED or when
  // it names no position. `eta` fills what the type mask leaves out.
  std::optional<std::array<double, 4>> position_target(const SetPositionTarget& t,
                                                       const Vector6d& eta) const;
  // Sticks to neutral (the pilot-input failsafe); the mode and arming stay.
  void neutral_sticks() {
    input_.sticks = {};
    ++changes_;
  }
  // The link's failsafes and their actions, sent with the input (the controller echoes them on
  // controller_status, where the monitor shows them).
  void set_failsafes(PilotFailsafe gcs, PilotFailsafe input) {
    if (gcs == input_.gcs_failsafe && input == input_.input_failsafe) return;
    input_.gcs_failsafe = gcs;
    input_.input_failsafe = input;
    ++changes_;
  }

  const PilotInput& input() const { return input_; }
  std::uint32_t custom_mode() const;
  bool armed() const { return input_.armed; }
  double last_manual_control() const { return last_manual_; }  // [s]; < 0: none yet
  // Counts every change of the input (a new sample to send when it moved).
  std::uint64_t changes() const { return changes_; }
  PilotLinkSettings& settings() { return settings_; }  // live: parameters change it

 private:
  void press(std::uint8_t function, std::vector<std::pair<std::uint8_t, std::string>>& texts);
  void step_gain(int direction);

  PilotLinkSettings settings_;
  PilotInput input_;
  JoystickButtons buttons_;
  double gain_ = 0.5;
  bool low_gain_ = false;  // gain toggle: at 50 % after an odd number of presses
  std::uint64_t unsimulated_presses_ = 0;
  double last_manual_ = -1.0;
  std::uint64_t changes_ = 0;
};

}  // namespace rovsim::mavlink
