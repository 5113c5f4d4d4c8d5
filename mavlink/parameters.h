// rov_mavlink's parameters, under ArduSub's names where ArduSub has one, for the parameter
// protocol (PARAM_REQUEST_LIST / PARAM_REQUEST_READ / PARAM_SET → PARAM_VALUE). Each is a float
// on the wire (MAV_PARAM_TYPE_REAL32, or INT32 for the switches, sent as their value in a
// float as ArduPilot's "bytewise" convention is not used here). A PARAM_SET within the range
// takes effect at once; outside it, the value stays and the reply says so. No DDS.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "mavlink/joystick_buttons.h"

namespace rovsim::mavlink {

enum class Param : int {
  kSysidMygcs,      // SYSID_MYGCS: the ground station's system id (its sticks and heartbeat)
  kJsGainDefault,   // JS_GAIN_DEFAULT: joystick gain
  kJsDeadzone,      // JS_DEADZONE (rovsim's): dead zone of each stick, of full stick
  kPilotSpeedUp,    // PILOT_SPEED_UP [cm/s]: climb at full z stick
  kPilotSpeedDn,    // PILOT_SPEED_DN [cm/s]: descent at full z stick; 0 = PILOT_SPEED_UP
  kPilotSpeed,      // PILOT_SPEED [cm/s] (rovsim's meaning): poshold's horizontal speed
  kPilotYawRate,    // PILOT_YAW_RATE [deg/s] (rovsim's): yaw rate at full r stick
  kFsGcsEnable,     // FS_GCS_ENABLE: 0 off, 1 warn, 2 disarm, 3 depth hold, 4 surface
  kFsGcsTimeout,    // FS_GCS_TIMEOUT [s]
  kFsPilotInput,    // FS_PILOT_INPUT: 0 off, 1 warn (sticks neutral), 2 disarm
  kFsPilotTimeout,  // FS_PILOT_TIMEOUT [s]
  kJsGainMax,       // JS_GAIN_MAX: the gain buttons' upper limit
  kJsGainMin,       // JS_GAIN_MIN: their lower limit
  kJsGainSteps,     // JS_GAIN_STEPS: gain settings from JS_GAIN_MIN to JS_GAIN_MAX
  kBtnFunction0,    // BTN0_FUNCTION … BTN15_FUNCTION: each button's function (joystick_buttons.h)
  kBtnShiftFunction0 = kBtnFunction0 + 16,  // BTN0_SFUNCTION … BTN15_SFUNCTION: with shift held
};
constexpr int kParamCount = static_cast<int>(Param::kBtnShiftFunction0) + 16;
// BTNn_FUNCTION, or BTNn_SFUNCTION when `shifted`.
constexpr Param button_param(int n, bool shifted) {
  return static_cast<Param>(
      static_cast<int>(shifted ? Param::kBtnShiftFunction0 : Param::kBtnFunction0) + n);
}

struct ParamSpec {
  const char* name;
  double default_value;
  double min;
  double max;
  bool integer;  // MAV_PARAM_TYPE_INT32 on the wire (as a float value)
};
const ParamSpec& param_spec(Param p);
std::optional<Param> param_by_name(const std::string& name);

class Parameters {
 public:
  Parameters();  // the defaults of param_spec (mavlink.yaml's, the node sets them from it)
  double get(Param p) const { return values_[static_cast<int>(p)]; }
  // Sets a value within its range (integers rounded); false, unchanged, outside it or NaN.
  bool set(Param p, double value);
  // The buttons' functions, BTNn_FUNCTION and BTNn_SFUNCTION.
  ButtonMap buttons() const;

 private:
  std::array<double, kParamCount> values_;
};

}  // namespace rovsim::mavlink
