// The paper's current and external-force model (eq. 23–26, DESIGN.md §3).
//
//   U_c = U0 sin(ω_c t) + σ_U n          current speed [m/s]
//   γ   = γ0 sin(ω_c t) + σ_γ n          current direction [deg from north], horizontal current
//   Δf_x = A sin(ω_f t) + σ_f n,  Δf_y = A cos(ω_f t) + σ_f n,  Δf_z = A sin(ω_f t) + σ_f n
//
// n is a fresh standard normal draw for every term at every sample; the source is seeded, so a
// sequence of sample() calls at the same times gives the same values every run.
#pragma once

#include <cstdint>
#include <random>
#include <string>

#include "common/config.h"
#include "common/types.h"

namespace rovsim {

enum class DisturbancePreset { kNone, kSmall, kMedium, kLarge };

// "none" / "small" / "medium" / "large"; amplitudes 0 / 400 / 800 / 1200 N (eq. 24–26).
std::string to_string(DisturbancePreset preset);
double preset_amplitude_n(DisturbancePreset preset);

struct DisturbanceConfig {
  DisturbancePreset preset = DisturbancePreset::kMedium;
  double force_omega_rad_s = 0.1 * M_PI;      // ω_f, eq. 24–26
  double force_noise_n = 20.0;                // σ_f, eq. 24–26
  bool current_enabled = true;
  double current_speed_amplitude_m_s = 0.15;  // U0, eq. 23
  double current_speed_noise_m_s = 0.05;      // σ_U, eq. 23
  double current_direction_amplitude_deg = 10.0;  // γ0, eq. 23 (unit not given: degrees)
  double current_direction_noise_deg = 2.0;       // σ_γ, eq. 23
  double current_omega_rad_s = 0.2 * M_PI;        // ω_c, eq. 23
  std::uint64_t seed = 1;

  // Reads the `model:` keys of disturbance.yaml (preset, force_*, current_*, seed).
  static DisturbanceConfig from_config(const ConfigNode& config);
};

struct DisturbanceSample {
  double current_speed_m_s = 0.0;
  double current_direction_deg = 0.0;       // from north, towards east
  Vector3d current_ned = Vector3d::Zero();  // [m/s] (U cos γ, U sin γ, 0)
  Vector6d wrench_body = Vector6d::Zero();  // [N, N·m] force (and zero moment) in body axes
};

class DisturbanceModel {
 public:
  explicit DisturbanceModel(const DisturbanceConfig& config);

  // Draws the noise terms, so successive calls differ even at the same t.
  DisturbanceSample sample(double t);

  const DisturbanceConfig& config() const { return config_; }

 private:
  DisturbanceConfig config_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace rovsim
