#include "common/thruster_layout.h"

#include <cmath>

namespace rovsim {

ThrusterLayout ThrusterLayout::paper_default() {
  const double c = std::sqrt(0.5);
  ThrusterLayout layout;
  layout.position = {Vector3d(1.2, 0.8, 0.0),   Vector3d(1.2, -0.8, 0.0),
                     Vector3d(-1.2, 0.8, 0.0),  Vector3d(-1.2, -0.8, 0.0),
                     Vector3d(1.0, 0.7, -0.3),  Vector3d(1.0, -0.7, -0.3),
                     Vector3d(-1.0, 0.7, -0.3), Vector3d(-1.0, -0.7, -0.3)};
  layout.direction = {Vector3d(c, -c, 0.0),    Vector3d(c, c, 0.0),     Vector3d(c, c, 0.0),
                      Vector3d(c, -c, 0.0),    Vector3d(0.0, 0.0, 1.0), Vector3d(0.0, 0.0, 1.0),
                      Vector3d(0.0, 0.0, 1.0), Vector3d(0.0, 0.0, 1.0)};
  return layout;
}

ThrusterLayout ThrusterLayout::from_config(const ConfigNode& config) {
  const ThrusterLayout defaults = paper_default();
  if (!config.has("thrusters")) {
    config.fail("thrusters", "missing: a layout file lists its " + std::to_string(kThrusterCount) +
                                 " thrusters");
  }
  const std::vector<ConfigNode> entries = config.list("thrusters");
  if (entries.size() != static_cast<size_t>(kThrusterCount)) {
    config.fail("thrusters", "expected " + std::to_string(kThrusterCount) + " thrusters, got " +
                                 std::to_string(entries.size()));
  }
  ThrusterLayout layout;
  for (int i = 0; i < kThrusterCount; ++i) {
    const ConfigNode& entry = entries[i];
    layout.position[i] = entry.get("position", defaults.position[i]);
    const Vector3d direction = entry.get("direction", defaults.direction[i]);
    if (direction.norm() < 1e-9) entry.fail("direction", "must not be the zero vector");
    layout.direction[i] = direction.normalized();
    layout.max_thrust[i] = entry.get_positive("max_thrust_n", defaults.max_thrust[i]);
  }
  Eigen::FullPivLU<ConfigurationMatrix> lu(layout.configuration_matrix());
  if (lu.rank() < kDof) {
    config.fail("thrusters", "the layout reaches only " + std::to_string(lu.rank()) +
                                 " of 6 degrees of freedom (configuration matrix rank < 6)");
  }
  return layout;
}

Vector6d ThrusterLayout::max_wrench() const {
  // max over |f_j| <= f_max_j of |Σ_j B_ij f_j| is reached at f_j = ±f_max_j: Σ_j |B_ij| f_max_j.
  return configuration_matrix().cwiseAbs() * max_thrust;
}

ConfigurationMatrix ThrusterLayout::configuration_matrix() const {
  ConfigurationMatrix b;
  for (int i = 0; i < kThrusterCount; ++i) {
    b.col(i).head<3>() = direction[i];
    b.col(i).tail<3>() = position[i].cross(direction[i]);
  }
  return b;
}

}  // namespace rovsim
