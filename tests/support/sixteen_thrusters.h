// A sixteen-thruster layout (the IDL's bound) for the allocator's tests and benchmark:
// eight horizontal thrusters at 45° on a 2.4 m × 1.6 m rectangle on two decks, eight vertical on
// a ring; 5000 N forward, 4000 N reverse. Full rank, nullspace of dimension 10.
#pragma once

#include <cmath>

#include "vehicle/thruster_layout.h"

namespace rovsim {

inline ThrusterLayout sixteen_thruster_layout() {
  const double c = std::sqrt(0.5);
  ThrusterLayout layout;
  for (int i = 0; i < 8; ++i) {
    const double x = (i & 1) ? -1.2 : 1.2;
    const double y = (i & 2) ? -0.8 : 0.8;
    const double z = (i & 4) ? 0.3 : -0.3;
    const double sign = (x > 0) == (y > 0) ? -1.0 : 1.0;
    layout.thrusters.push_back({Vector3d(x, y, z), Vector3d(c, sign * c, 0.0), 5000.0, 4000.0});
  }
  for (int i = 0; i < 8; ++i) {
    const double angle = 2.0 * 3.14159265358979323846 * (i + 0.5) / 8.0;
    layout.thrusters.push_back({Vector3d(1.1 * std::cos(angle), 0.7 * std::sin(angle), -0.4),
                                Vector3d(0.0, 0.0, 1.0), 5000.0, 4000.0});
  }
  return layout;
}

}  // namespace rovsim
