// The paper's spiral dive written out again for the tests, from eq. 21–22 and the paper's
// numbers, without the controller's SpiralReference: an error computed against it does not
// share a bug with the code under test.
//
//   x_d = r cos ωt,  y_d = r sin ωt,  r² = 25 + 10 (sin ωt − cos ωt),  z_d = 0.25 t (a dive in
//   NED, README "Errata"),  ψ_d = ωt,  ω = 0.05π rad/s.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

namespace rovsim::testing {

inline std::array<double, 3> paper_spiral_position(double t) {
  const double omega = 0.05 * M_PI;
  const double radius = std::sqrt(25.0 + 10.0 * (std::sin(omega * t) - std::cos(omega * t)));
  return {radius * std::cos(omega * t), radius * std::sin(omega * t), 0.25 * t};
}

// A_i = max |η_d,i| over [0, duration_s] (DESIGN.md §6), sampled every 1 ms.
inline std::array<double, 3> paper_spiral_amplitudes(double duration_s) {
  std::array<double, 3> a{0.0, 0.0, 0.0};
  for (double t = 0.0; t <= duration_s + 1e-9; t += 1e-3) {
    const std::array<double, 3> p = paper_spiral_position(t);
    for (int i = 0; i < 3; ++i) a[i] = std::max(a[i], std::abs(p[i]));
  }
  return a;
}

}  // namespace rovsim::testing
