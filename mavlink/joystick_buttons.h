// The gamepad's buttons as ArduSub reads them from MANUAL_CONTROL.buttons: each of the 16 bits is
// a button whose function is its BTNn_FUNCTION parameter, or BTNn_SFUNCTION while a button whose
// function is "shift" is held (ArduPilot's AP_JSButton, ArduSub's joystick.cpp). A function acts
// when its button is pressed: on the rising edge of its bit (released in the previous
// MANUAL_CONTROL, pressed in this one), so a button held for many frames acts once, as ArduSub's
// stepping and toggling functions (gain, lights, arm toggle) do. No DDS.
//
// The defaults are ArduSub's for a gamepad (its Sub::default_js_buttons), as QGroundControl's
// button assignment page shows them:
//   0 none           1 mode manual     2 mode depth hold   3 mode stabilize
//   4 disarm         5 shift           6 arm               7 mount center
//   8 input hold set 9 mount tilt down (shift: pan left)  10 mount tilt up (shift: pan right)
//  11 gain inc (shift: trim pitch dec)                     12 gain dec (shift: trim pitch inc)
//  13 lights1 dimmer (shift: trim roll dec)                14 lights1 brighter (shift: trim roll
//  inc) 15 none
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace rovsim::mavlink {

// ArduPilot's JSButton::button_function_t numbers (AP_JSButton.h), the BTNn_FUNCTION values.
enum ButtonFunction : std::uint8_t {
  kBtnNone = 0,
  kBtnShift = 1,
  kBtnArmToggle = 2,
  kBtnArm = 3,
  kBtnDisarm = 4,
  kBtnModeManual = 5,
  kBtnModeStabilize = 6,
  kBtnModeDepthHold = 7,
  kBtnModePosHold = 8,
  kBtnModeAuto = 9,
  kBtnModeCircle = 10,
  kBtnModeGuided = 11,
  kBtnModeAcro = 12,
  kBtnModeSurftrak = 13,
  kBtnMountCenter = 21,
  kBtnMountTiltUp = 22,
  kBtnMountTiltDown = 23,
  kBtnMountPanRight = 26,
  kBtnMountPanLeft = 27,
  kBtnLights1Dimmer = 33,
  kBtnLights1Brighter = 32,
  kBtnGainToggle = 41,
  kBtnGainInc = 42,
  kBtnGainDec = 43,
  kBtnTrimRollInc = 44,
  kBtnTrimRollDec = 45,
  kBtnTrimPitchInc = 46,
  kBtnTrimPitchDec = 47,
  kBtnInputHoldSet = 48,
};

constexpr int kButtonCount = 16;

struct ButtonMap {
  std::array<std::uint8_t, kButtonCount> function{};  // BTNn_FUNCTION
  std::array<std::uint8_t, kButtonCount> shifted{};   // BTNn_SFUNCTION
  static ButtonMap ardusub_defaults();
};

// The functions whose buttons were pressed in this MANUAL_CONTROL, in button order.
class JoystickButtons {
 public:
  // `buttons`: MANUAL_CONTROL.buttons (bit n = button n pressed).
  std::vector<std::uint8_t> press(std::uint16_t buttons, const ButtonMap& map);

 private:
  std::uint16_t previous_ = 0;
};

}  // namespace rovsim::mavlink
