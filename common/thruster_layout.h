// Geometry of the eight thrusters (DESIGN.md §5) and the configuration matrix B built from it.
// Shared by the plant (thrust → body wrench) and the allocator (wrench → thrust).
#pragma once

#include <array>

#include "common/config.h"
#include "common/types.h"

namespace rovsim {

struct ThrusterLayout {
  std::array<Vector3d, kThrusterCount> position;   // [m] body axes, from the CG
  std::array<Vector3d, kThrusterCount> direction;  // unit thrust vector for positive thrust
  ThrustVector max_thrust = ThrustVector::Constant(5000.0);  // [N] peak output, Table 1

  // The paper's vehicle as DESIGN.md §5 lays it out (the paper gives no layout).
  static ThrusterLayout paper_default();

  // Reads `thrusters: [{position: [x,y,z], direction: [dx,dy,dz], max_thrust_n: N}, …]`;
  // exactly eight entries (an absent key, an empty list or an empty file is an error), directions
  // normalised (a zero direction is an error), and the configuration matrix must have rank 6 (every
  // degree of freedom reachable).
  static ThrusterLayout from_config(const ConfigNode& config);

  // Column i is [d_i ; r_i × d_i], so that τ = B f.
  ConfigurationMatrix configuration_matrix() const;

  // [N, N·m] per axis, the largest |τ_i| any thrust with |f_j| <= max_thrust_j can produce
  // (each axis on its own: the six are not reachable at once).
  Vector6d max_wrench() const;
};

}  // namespace rovsim
