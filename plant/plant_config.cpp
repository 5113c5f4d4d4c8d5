#include "plant/plant_config.h"

#include <cmath>

namespace rovsim {

PlantConfig PlantConfig::from_config(const ConfigNode& config) {
  PlantConfig c;
  const ConfigNode vehicle =
      ConfigNode::load_file(config.resolve_path("vehicle_file", "../vehicle.yaml"));
  c.vehicle = VehicleParams::from_config(vehicle);
  vehicle.reject_unknown_keys();
  const ConfigNode layout =
      ConfigNode::load_file(config.resolve_path("layout_file", "../thrusters.yaml"));
  c.layout = ThrusterLayout::from_config(layout);
  layout.reject_unknown_keys();

  const ConfigNode rates = config.section("rates");
  c.physics_hz = rates.get_rate_hz("physics_hz", c.physics_hz, kMaxPhysicsHz);
  c.state_hz = rates.get_rate_hz("state_hz", c.state_hz, kMaxStateHz);
  const double ratio = c.physics_hz / c.state_hz;
  if (ratio < 1.0 || std::abs(ratio - std::round(ratio)) > 1e-9) {
    rates.fail("physics_hz", "must be a whole multiple of state_hz");
  }
  const ConfigNode bounds = config.section("input_bounds");
  c.thrust_reject_factor =
      bounds.get_in_range("thrust_reject_factor", c.thrust_reject_factor, 1.0, 100.0);
  c.disturbance_bounds.current_m_s =
      bounds.get_positive("current_m_s", c.disturbance_bounds.current_m_s);
  c.disturbance_bounds.force_n = bounds.get_positive("force_n", c.disturbance_bounds.force_n);
  c.disturbance_bounds.moment_n_m =
      bounds.get_positive("moment_n_m", c.disturbance_bounds.moment_n_m);
  c.thruster_time_constant_s =
      config.get_non_negative("thruster_time_constant_s", c.thruster_time_constant_s);
  const ConfigNode initial = config.section("initial");
  c.initial.eta = initial.get("eta", c.initial.eta);
  c.initial.nu = initial.get("nu", c.initial.nu);
  c.start_wait_s = config.get_non_negative("start_wait_s", c.start_wait_s);
  return c;
}

}  // namespace rovsim
