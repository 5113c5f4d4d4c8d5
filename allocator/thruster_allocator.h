// Least-thrust allocation of a body wrench over the eight thrusters (DESIGN.md §5).
//
// Given τ (6), find thrusts f (8) with B_eff f = τ, |f_i| <= f_max,i and ‖f‖₂ least, where
// B_eff = B · diag(efficiency) (a weakened thruster delivers e_i per newton commanded; a failed
// one, e_i = 0, is held at zero). When τ is out of reach the allocator keeps its direction: it
// returns the largest reachable α·τ (0 <= α < 1), again with least thrust, never a clipped
// thrust vector whose wrench points elsewhere.
#pragma once

#include <array>

#include "common/thruster_layout.h"
#include "common/types.h"

namespace rovsim {

struct AllocationResult {
  ThrustVector thrust = ThrustVector::Zero();     // [N] commands, |f_i| <= f_max,i always
  Vector6d achieved_wrench = Vector6d::Zero();    // [N, N·m] B_eff · thrust
  double scale = 1.0;                             // α: achieved = α · requested
  std::array<bool, kThrusterCount> saturated{};   // thruster at its limit
  bool reachable = true;                          // the requested wrench was met in full
};

class ThrusterAllocator {
 public:
  explicit ThrusterAllocator(const ThrusterLayout& layout);

  // Thruster health: e_i in [0, 1]. Called when health changes, not per step.
  void set_thruster_efficiency(const ThrustVector& efficiency);
  const ThrustVector& thruster_efficiency() const { return efficiency_; }

  // Allocation-free; safe to call at the control rate.
  AllocationResult allocate(const Vector6d& wrench) const;

  const ConfigurationMatrix& effective_configuration() const { return effective_; }

 private:
  // Implementation state (nullspace basis, pseudo-inverse, limits) is the implementer's choice.
  ThrusterLayout layout_;
  ThrustVector efficiency_ = ThrustVector::Ones();
  ConfigurationMatrix effective_;
};

}  // namespace rovsim
