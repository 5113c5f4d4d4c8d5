#include "mavlink/pilot_link.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "mavlink/ardusub.h"

namespace rovsim::mavlink {

std::uint8_t PilotLink::arm(bool armed, std::string& text) {
  text = armed ? "Arming motors" : "Disarming motors";
  if (input_.armed != armed) ++changes_;
  input_.armed = armed;
  if (!armed) input_.sticks = {};
  return kResultAccepted;
}

std::uint8_t PilotLink::set_mode(std::uint32_t custom_mode, std::string& text) {
  const std::optional<PilotMode> mode = pilot_mode_of(custom_mode);
  if (!mode) {
    text = std::string("Mode ") + sub_mode_name(custom_mode) + " (" + std::to_string(custom_mode) +
           ") not available";
    return kResultDenied;
  }
  const std::string refusal = pilot_mode_refusal(*mode, settings_.controlled);
  if (!refusal.empty()) {
    text = "Mode change refused: " + refusal;
    return kResultDenied;
  }
  text = "";
  if (input_.mode != *mode) ++changes_;
  input_.mode = *mode;
  return kResultAccepted;
}

void PilotLink::reset_gain() {
  gain_ = std::clamp(settings_.gain, settings_.gain_min,
                     std::max(settings_.gain_min, settings_.gain_max));
}

// ArduSub's gain_inc / gain_dec: one of JS_GAIN_STEPS settings from JS_GAIN_MIN to JS_GAIN_MAX;
// with a single setting, JS_GAIN_DEFAULT.
void PilotLink::step_gain(int direction) {
  const double lo = settings_.gain_min, hi = std::max(settings_.gain_min, settings_.gain_max);
  if (settings_.gain_steps <= 1) {
    reset_gain();
    return;
  }
  gain_ = std::clamp(gain_ + direction * (hi - lo) / (settings_.gain_steps - 1), lo, hi);
}

void PilotLink::press(std::uint8_t function,
                      std::vector<std::pair<std::uint8_t, std::string>>& texts) {
  std::string text;
  const auto mode = [&](std::uint32_t sub_mode) {
    if (set_mode(sub_mode, text) != kResultAccepted) texts.emplace_back(kSeverityWarning, text);
  };
  const auto say_gain = [&] {
    char line[32];
    std::snprintf(line, sizeof(line), "Gain is %.0f%%", 100.0 * gain_);
    texts.emplace_back(kSeverityInfo, line);
  };
  switch (function) {
    case kBtnArmToggle:
      arm(!input_.armed, text);
      texts.emplace_back(kSeverityInfo, text);
      return;
    case kBtnArm:
    case kBtnDisarm:
      arm(function == kBtnArm, text);
      texts.emplace_back(kSeverityInfo, text);
      return;
    case kBtnModeManual:
      return mode(kSubManual);
    case kBtnModeStabilize:
      return mode(kSubStabilize);
    case kBtnModeDepthHold:
      return mode(kSubAltHold);
    case kBtnModePosHold:
      return mode(kSubPosHold);
    case kBtnModeAuto:
      return mode(kSubAuto);
    case kBtnModeCircle:
      return mode(kSubCircle);
    case kBtnModeGuided:
      return mode(kSubGuided);
    case kBtnModeAcro:
      return mode(kSubAcro);
    case kBtnModeSurftrak:
      return mode(kSubSurftrak);
    case kBtnGainToggle:
      low_gain_ = !low_gain_;
      gain_ = low_gain_ ? 0.5 : 1.0;
      return say_gain();
    case kBtnGainInc:
    case kBtnGainDec:
      step_gain(function == kBtnGainInc ? 1 : -1);
      return say_gain();
    default:
      ++unsimulated_presses_;
      return;
  }
}

bool PilotLink::manual_control(const ManualControl& m, std::uint8_t sender_sysid, double now,
                               std::vector<std::pair<std::uint8_t, std::string>>& texts) {
  if (sender_sysid != settings_.gcs_sysid) return false;
  for (const std::uint8_t f : buttons_.press(m.buttons, settings_.buttons)) press(f, texts);
  // INT16_MAX: the axis is invalid (common.xml), neutral here.
  const auto axis = [&](std::int16_t raw, double neutral, double full) {
    if (raw == INT16_MAX) return 0.0;
    return gain_ * apply_dead_zone((raw - neutral) / full, settings_.dead_zone);
  };
  const std::array<double, 4> sticks = {axis(m.x, 0.0, 1000.0), axis(m.y, 0.0, 1000.0),
                                        axis(m.z, 500.0, 500.0), axis(m.r, 0.0, 1000.0)};
  last_manual_ = now;
  if (!input_.armed) return true;  // a disarmed vehicle's sticks stay neutral
  if (sticks != input_.sticks) ++changes_;
  input_.sticks = sticks;
  return true;
}

std::optional<std::array<double, 4>> PilotLink::position_target(const SetPositionTarget& t,
                                                                const Vector6d& eta) const {
  if (input_.mode != PilotMode::kGuided) return std::nullopt;
  if ((t.type_mask & (kIgnoreX | kIgnoreY | kIgnoreZ)) == (kIgnoreX | kIgnoreY | kIgnoreZ)) {
    return std::nullopt;
  }
  std::array<double, 4> w = {eta[0], eta[1], eta[2], eta[5]};
  if (t.global) {
    const double lat0 = settings_.origin.origin_latitude_deg;
    const double deg = M_PI / 180.0;
    if (!(t.type_mask & kIgnoreX)) w[0] = (t.x * 1e-7 - lat0) * deg * kEarthRadiusM;
    if (!(t.type_mask & kIgnoreY)) {
      w[1] = (t.y * 1e-7 - settings_.origin.origin_longitude_deg) * deg * kEarthRadiusM *
             std::cos(lat0 * deg);
    }
    // alt [m] above the surface (MSL, and home is on it): depth = −alt. Above the terrain
    // (frame 11) is not known here: refused, as an unknown frame.
    if (t.coordinate_frame != kFrameGlobalInt && t.coordinate_frame != kFrameGlobalRelativeAltInt) {
      return std::nullopt;
    }
    if (!(t.type_mask & kIgnoreZ)) w[2] = -t.z;
  } else {
    if (t.coordinate_frame != kFrameLocalNed) return std::nullopt;
    if (!(t.type_mask & kIgnoreX)) w[0] = t.x;
    if (!(t.type_mask & kIgnoreY)) w[1] = t.y;
    if (!(t.type_mask & kIgnoreZ)) w[2] = t.z;
  }
  if (!(t.type_mask & kIgnoreYaw)) w[3] = t.yaw;
  for (double v : w) {
    if (!std::isfinite(v) || std::abs(v) > 1e4) return std::nullopt;
  }
  return w;
}

std::uint32_t PilotLink::custom_mode() const {
  return sub_mode_of(input_.mode);
}

}  // namespace rovsim::mavlink
