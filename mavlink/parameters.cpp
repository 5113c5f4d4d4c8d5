#include "mavlink/parameters.h"

#include <cmath>
#include <string>

namespace rovsim::mavlink {

namespace {
// Ranges: ArduSub's parameter documentation where it has the parameter (JS_GAIN_DEFAULT 0.1..1,
// PILOT_SPEED_UP 20..500 cm/s, FS_GCS_TIMEOUT 0.1..120 s is wider than ArduSub's, FS_PILOT_TIMEOUT
// 0.1..3 s); rovsim's own chosen to what the controller accepts (controller.yaml pilot.*).
// Defaults: ArduSub's (SYSID_MYGCS 255, JS_GAIN_DEFAULT 0.5, PILOT_SPEED_UP 50 cm/s,
// FS_GCS_TIMEOUT 5 s, FS_PILOT_INPUT 1 warn, FS_PILOT_TIMEOUT 3 s), but FS_GCS_ENABLE 0: a
// simulator is often left running with the ground station closed (mavlink.yaml failsafe.*).
constexpr int kNamedCount = static_cast<int>(Param::kBtnFunction0);
constexpr ParamSpec kNamed[kNamedCount] = {
    {"SYSID_MYGCS", 255, 1, 255, true},
    {"JS_GAIN_DEFAULT", 0.5, 0.1, 1.0, false},
    {"JS_DEADZONE", 0.05, 0.0, 0.5, false},
    {"PILOT_SPEED_UP", 50, 20, 500, false},
    {"PILOT_SPEED_DN", 50, 0, 500, false},
    {"PILOT_SPEED", 50, 1, 500, false},
    {"PILOT_YAW_RATE", 30, 1, 171, false},
    {"FS_GCS_ENABLE", 0, 0, 4, true},
    {"FS_GCS_TIMEOUT", 5, 0.1, 120, false},
    {"FS_PILOT_INPUT", 1, 0, 2, true},
    {"FS_PILOT_TIMEOUT", 3, 0.1, 3, false},
    // ArduSub's JS_GAIN_MAX 1 (0.2..1), JS_GAIN_MIN 0.25 (0.1..0.8), JS_GAIN_STEPS 4 (1..10)
    {"JS_GAIN_MAX", 1.0, 0.2, 1.0, false},
    {"JS_GAIN_MIN", 0.25, 0.1, 0.8, false},
    {"JS_GAIN_STEPS", 4, 1, 10, true},
};

// The named ones, then BTN0_FUNCTION … BTN15_FUNCTION and BTN0_SFUNCTION … BTN15_SFUNCTION with
// ArduSub's defaults (ButtonMap::ardusub_defaults); a function is a number 0..127
// (AP_JSButton's values; one rovsim does not act on is ignored, joystick_buttons.h).
struct Specs {
  std::array<std::string, 2 * kButtonCount> names;
  std::array<ParamSpec, kParamCount> specs;
  Specs() {
    const ButtonMap defaults = ButtonMap::ardusub_defaults();
    for (int i = 0; i < kNamedCount; ++i) specs[i] = kNamed[i];
    for (int n = 0; n < kButtonCount; ++n) {
      for (const bool shifted : {false, true}) {
        std::string& name = names[(shifted ? kButtonCount : 0) + n];
        name = "BTN" + std::to_string(n) + (shifted ? "_SFUNCTION" : "_FUNCTION");
        const double value = shifted ? defaults.shifted[n] : defaults.function[n];
        specs[static_cast<int>(button_param(n, shifted))] = {name.c_str(), value, 0, 127, true};
      }
    }
  }
};
const Specs& all_specs() {
  static const Specs specs;
  return specs;
}
}  // namespace

Parameters::Parameters() {
  for (int i = 0; i < kParamCount; ++i) values_[i] = all_specs().specs[i].default_value;
}

const ParamSpec& param_spec(Param p) {
  return all_specs().specs[static_cast<int>(p)];
}

std::optional<Param> param_by_name(const std::string& name) {
  for (int i = 0; i < kParamCount; ++i) {
    if (name == all_specs().specs[i].name) return static_cast<Param>(i);
  }
  return std::nullopt;
}

bool Parameters::set(Param p, double value) {
  const ParamSpec& s = param_spec(p);
  if (!std::isfinite(value)) return false;
  if (s.integer) value = std::round(value);
  if (value < s.min || value > s.max) return false;
  values_[static_cast<int>(p)] = value;
  return true;
}

ButtonMap Parameters::buttons() const {
  ButtonMap m;
  for (int n = 0; n < kButtonCount; ++n) {
    m.function[n] = static_cast<std::uint8_t>(get(button_param(n, false)));
    m.shifted[n] = static_cast<std::uint8_t>(get(button_param(n, true)));
  }
  return m;
}

}  // namespace rovsim::mavlink
