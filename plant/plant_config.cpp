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
  c.physics_hz = rates.get_positive("physics_hz", c.physics_hz);
  c.state_hz = rates.get_positive("state_hz", c.state_hz);
  const double ratio = c.physics_hz / c.state_hz;
  if (ratio < 1.0 || std::abs(ratio - std::round(ratio)) > 1e-9) {
    rates.fail("physics_hz", "must be a whole multiple of state_hz");
  }
  c.thruster_time_constant_s =
      config.get_non_negative("thruster_time_constant_s", c.thruster_time_constant_s);
  const ConfigNode initial = config.section("initial");
  c.initial.eta = initial.get("eta", c.initial.eta);
  c.initial.nu = initial.get("nu", c.initial.nu);
  c.start_wait_s = config.get_non_negative("start_wait_s", c.start_wait_s);
  return c;
}

}  // namespace rovsim
