// The pilot's steering form of the command language: ArduSub's modes with the sticks, armed or
// not, as rov_mavlink sends them from a ground station's MANUAL_CONTROL and rov_inject's `pilot`
// word does. Each sample is the pilot's whole input (mode, armed, sticks, limits), so that a
// lost one changes nothing the next does not repeat. No DDS.
//
// The modes (ardupilotmega.xml SUB_MODE names; docs/pilot.md), and the DOF each one holds with
// the law, which the vehicle must control (a mode that needs a DOF it lacks is refused):
//   manual     sticks → body wrench, no stabilisation                    needs: none
//   stabilize  roll and pitch held level, heading held (the r stick turns it), the other
//              sticks → body force                                         needs: roll pitch yaw
//   alt_hold   stabilize + depth held, the z stick a climb rate           needs: + heave
//   poshold    position and heading held, the sticks move the set point   needs: all six
//   guided     the waypoint steering of today (rovsim's `waypoint`)       needs: surge sway heave
//   yaw surface    rise at the climb speed to the surface; heading held, x/y sticks → body force
//                                                                          needs: heave yaw
#pragma once

#include <array>
#include <optional>
#include <string>

#include "common/types.h"

namespace rovsim {

enum class PilotMode { kManual, kStabilize, kAltHold, kPosHold, kGuided, kSurface };
constexpr int kPilotModeCount = 6;

// A failsafe of the pilot's link (rov_mavlink: ArduSub's FS_GCS_ENABLE, FS_PILOT_INPUT) and the
// action it took; kNone: not tripped. The link sends it with the input; the controller echoes
// it on controller_status, where the monitor's dashboard shows it.
enum class PilotFailsafe { kNone, kWarn, kDisarm, kDepthHold, kSurface, kNeutral };
constexpr int kPilotFailsafeCount = 6;

struct PilotInput {
  PilotMode mode = PilotMode::kManual;
  bool armed = false;  // disarmed: zero wrench, so zero thrust
  // x forward, y right, z up, r yaw right, each in [-1, 1], after the dead zone and gain
  std::array<double, 4> sticks{};
  // [m/s] climb, descent, horizontal speed; [rad/s] yaw rate: the sticks' full scale where they
  // move a set point; 0 = the controller's own (controller.yaml pilot.*)
  std::array<double, 4> limits{};
  PilotFailsafe gcs_failsafe = PilotFailsafe::kNone;    // the ground station's heartbeat lost
  PilotFailsafe input_failsafe = PilotFailsafe::kNone;  // the sticks (MANUAL_CONTROL) lost
};

const char* pilot_mode_name(PilotMode mode);  // "alt_hold"
std::optional<PilotMode> pilot_mode_from_name(const std::string& name);
// The action, as the dashboard says it: "warn only", "disarm", "depth hold", "surface",
// "sticks neutral"; "none".
const char* pilot_failsafe_action(PilotFailsafe failsafe);
// The DOF a mode holds with the law (its table above), in the order of ν.
DofMask pilot_mode_needs(PilotMode mode);
// "" if a vehicle controlling `controlled` can fly `mode`; else why not: "alt_hold needs pitch,
// which this vehicle does not control".
std::string pilot_mode_refusal(PilotMode mode, const DofMask& controlled);
// A stick past its dead zone, rescaled so that the dead zone's edge is 0 and full stick 1.
double apply_dead_zone(double stick, double dead_zone);

}  // namespace rovsim
