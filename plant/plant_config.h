// Everything rov_plant reads from its YAML file (config/paper/plant.yaml documents each key).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/config.h"
#include "common/input_bounds.h"
#include "plant/plant_simulator.h"
#include "seabed/seabed_file.h"
#include "tether/tether_params.h"
#include "vehicle/vehicle_file.h"
#include "water/water_properties.h"

namespace rovsim {

struct PlantConfig {
  std::string vehicle_file;  // the vehicle file's path, as resolved
  std::string vehicle_name;  // its `name`
  VehicleParams vehicle;     // from vehicle_file (Tables 1–2)
  ThrusterLayout layout;     // from vehicle_file (DESIGN.md §5)
  // One per thruster: the vehicle file's thruster dynamics, or, when it has none, the uniform lag
  // thruster_time_constant_s (docs/thruster-dynamics.md). What PlantSimulator is built with.
  std::vector<ThrusterDynamicsParams> thruster_dynamics;
  double physics_hz = 1000.0;  // RK4 step rate, <= kMaxPhysicsHz
  double state_hz = 200.0;     // rovsim/state publish rate, <= kMaxStateHz; physics a multiple
  // First-order lag [s] in [0, 10] on every thruster; 0 = ideal (the paper). The older, global
  // form of the vehicle file's thruster dynamics: non-zero only with a vehicle file that has none.
  double thruster_time_constant_s = 0.0;
  PlantInitialState initial;   // pose and velocity at t = 0
  double start_wait_s = 30.0;  // hold t = 0 at most this long for thrust and disturbance
  // input_bounds: a thrust command beyond this × a thruster's limit (max_forward_n forwards,
  // max_reverse_n in reverse) is dropped by the reader; up to it the plant clamps to the limit
  // (and counts).
  double thrust_reject_factor = 2.0;
  DisturbanceBounds disturbance_bounds;  // rovsim/disturbance samples beyond are dropped
  WaterProperties water;                 // water_file: ρ and g of the tether and the waves
  // tether: (docs/waves-and-tether.md): off unless tether.enabled; made fast at the vehicle
  // file's tether_attachment_m.
  bool tether_enabled = false;
  TetherParams tether;
  Vector3d tether_attachment = Vector3d::Zero();
  // [Hz of sim time] rovsim/tether every 1 / tether.publish_hz, at most state_hz.
  double tether_publish_hz = 10.0;
  // seabed_file: the scenario's seabed.yaml (docs/seabed.md), "" (the default) for open water.
  // With one the hull meets the seabed at contact_points (the vehicle file's) and the plant
  // publishes rovsim/seabed_contact with each state.
  std::string seabed_file;
  std::optional<SeabedDescription> seabed;
  std::vector<Vector3d> contact_points;  // [m] body axes

  // [N] per thruster, forwards and in reverse (positive): beyond these the reader drops a thrust
  // command.
  ThrustVector thrust_reject_forward() const { return thrust_reject_factor * layout.max_forward(); }
  ThrustVector thrust_reject_reverse() const { return thrust_reject_factor * layout.max_reverse(); }

  int steps_per_state() const { return static_cast<int>(physics_hz / state_hz + 0.5); }

  static PlantConfig from_config(const ConfigNode& config);
};

}  // namespace rovsim
