// The paper's spiral dive (and its scaled copies) written out again for the tests, from eq. 21–22
// and the paper's numbers, without the controller's SpiralReference: an error computed against it
// does not share a bug with the code under test.
//
//   x_d = r cos ωt,  y_d = r sin ωt,  r² = 25 + 10 (sin ωt − cos ωt),  z_d = 0.25 t (a dive in
//   NED, docs/paper-errata.md),  ψ_d = ωt,  ω = 0.05π rad/s.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

namespace rovsim::testing {

// The spiral's numbers: the paper's, or a scenario's scaled ones (config/bluerov2*/controller.yaml
// reference.spiral, written out again in the test that uses them).
struct SpiralShape {
  double omega_rad_s = 0.05 * M_PI;  // ω
  double radius_sq_base_m2 = 25.0;   // a
  double radius_sq_wave_m2 = 10.0;   // b
  double vertical_rate_m_s = 0.25;   // v_z
};

inline std::array<double, 3> spiral_position(double t, const SpiralShape& s) {
  const double wt = s.omega_rad_s * t;
  const double radius =
      std::sqrt(s.radius_sq_base_m2 + s.radius_sq_wave_m2 * (std::sin(wt) - std::cos(wt)));
  return {radius * std::cos(wt), radius * std::sin(wt), s.vertical_rate_m_s * t};
}

inline std::array<double, 3> paper_spiral_position(double t) {
  return spiral_position(t, SpiralShape{});
}

// A_i = max |η_d,i| over [0, duration_s] (DESIGN.md §6), sampled every 1 ms.
inline std::array<double, 3> spiral_amplitudes(double duration_s, const SpiralShape& s) {
  std::array<double, 3> a{0.0, 0.0, 0.0};
  for (double t = 0.0; t <= duration_s + 1e-9; t += 1e-3) {
    const std::array<double, 3> p = spiral_position(t, s);
    for (int i = 0; i < 3; ++i) a[i] = std::max(a[i], std::abs(p[i]));
  }
  return a;
}

inline std::array<double, 3> paper_spiral_amplitudes(double duration_s) {
  return spiral_amplitudes(duration_s, SpiralShape{});
}

}  // namespace rovsim::testing
