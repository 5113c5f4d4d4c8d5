#include "command/pilot_input.h"

#include <algorithm>
#include <cmath>

namespace rovsim {

namespace {
constexpr const char* kNames[kPilotModeCount] = {"manual",  "stabilize", "alt_hold",
                                                 "poshold", "guided",    "surface"};
constexpr const char* kDofNames[kDof] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
}  // namespace

const char* pilot_mode_name(PilotMode mode) {
  return kNames[static_cast<int>(mode)];
}

std::optional<PilotMode> pilot_mode_from_name(const std::string& name) {
  for (int i = 0; i < kPilotModeCount; ++i) {
    if (name == kNames[i]) return static_cast<PilotMode>(i);
  }
  return std::nullopt;
}

const char* pilot_failsafe_action(PilotFailsafe failsafe) {
  switch (failsafe) {
    case PilotFailsafe::kNone:
      return "none";
    case PilotFailsafe::kWarn:
      return "warn only";
    case PilotFailsafe::kDisarm:
      return "disarm";
    case PilotFailsafe::kDepthHold:
      return "depth hold";
    case PilotFailsafe::kSurface:
      return "surface";
    case PilotFailsafe::kNeutral:
      return "sticks neutral";
  }
  return "?";
}

DofMask pilot_mode_needs(PilotMode mode) {
  //                 surge  sway   heave  roll   pitch  yaw
  switch (mode) {
    case PilotMode::kManual:
      return {false, false, false, false, false, false};
    case PilotMode::kStabilize:
      return {false, false, false, true, true, true};
    case PilotMode::kAltHold:
      return {false, false, true, true, true, true};
    case PilotMode::kPosHold:
      return {true, true, true, true, true, true};
    case PilotMode::kGuided:
      return {true, true, true, false, false, true};
    case PilotMode::kSurface:
      return {false, false, true, false, false, true};
  }
  return {};
}

std::string pilot_mode_refusal(PilotMode mode, const DofMask& controlled) {
  const DofMask needs = pilot_mode_needs(mode);
  std::string missing;
  for (int i = 0; i < kDof; ++i) {
    if (needs[i] && !controlled[i])
      missing += (missing.empty() ? "" : " and ") + std::string(kDofNames[i]);
  }
  if (missing.empty()) return "";
  return std::string(pilot_mode_name(mode)) + " needs " + missing +
         ", which this vehicle does not control";
}

double apply_dead_zone(double stick, double dead_zone) {
  const double s = std::clamp(stick, -1.0, 1.0);
  if (std::abs(s) <= dead_zone) return 0.0;
  return std::copysign((std::abs(s) - dead_zone) / (1.0 - dead_zone), s);
}

}  // namespace rovsim
