// How large an environmental input rov_plant accepts on rovsim/disturbance
// (docs/configuration.md "Limits and bounds"); its plant.yaml `input_bounds:` sets them.
// DDS-free, so that the plant library holds it.
#pragma once

namespace rovsim {

struct DisturbanceBounds {
  double current_m_s = 5.0;   // [m/s] norm of the NED current
  double force_n = 5.0e4;     // [N] norm of the external force
  double moment_n_m = 5.0e4;  // [N·m] norm of the external moment
};

}  // namespace rovsim
