#include "mavlink/joystick_buttons.h"

namespace rovsim::mavlink {

ButtonMap ButtonMap::ardusub_defaults() {
  ButtonMap m;
  m.function = {
      kBtnNone,        kBtnModeManual, kBtnModeDepthHold, kBtnModeStabilize, kBtnDisarm,
      kBtnShift,       kBtnArm,        kBtnMountCenter,   kBtnInputHoldSet,  kBtnMountTiltDown,
      kBtnMountTiltUp, kBtnGainInc,    kBtnGainDec,       kBtnLights1Dimmer, kBtnLights1Brighter,
      kBtnNone};
  m.shifted = {kBtnNone,         kBtnNone,         kBtnNone,          kBtnNone,
               kBtnNone,         kBtnNone,         kBtnNone,          kBtnNone,
               kBtnNone,         kBtnMountPanLeft, kBtnMountPanRight, kBtnTrimPitchDec,
               kBtnTrimPitchInc, kBtnTrimRollDec,  kBtnTrimRollInc,   kBtnNone};
  return m;
}

std::vector<std::uint8_t> JoystickButtons::press(std::uint16_t buttons, const ButtonMap& map) {
  // Shift is whether any held button is a shift button (its plain function), as ArduSub reads it.
  bool shift = false;
  for (int i = 0; i < kButtonCount; ++i) {
    if ((buttons >> i & 1u) != 0 && map.function[i] == kBtnShift) shift = true;
  }
  std::vector<std::uint8_t> pressed;
  const std::uint16_t rising = buttons & static_cast<std::uint16_t>(~previous_);
  for (int i = 0; i < kButtonCount; ++i) {
    if ((rising >> i & 1u) == 0) continue;
    const std::uint8_t f = shift ? map.shifted[i] : map.function[i];
    if (f != kBtnNone && f != kBtnShift) pressed.push_back(f);
  }
  previous_ = buttons;
  return pressed;
}

}  // namespace rovsim::mavlink
