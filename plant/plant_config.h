// Everything rov_plant reads from its YAML file (config/paper/plant.yaml documents each key).
#pragma once

#include "common/config.h"
#include "common/input_bounds.h"
#include "common/thruster_layout.h"
#include "plant/plant_simulator.h"
#include "plant/vehicle_model.h"

namespace rovsim {

struct PlantConfig {
  VehicleParams vehicle;       // from vehicle_file (Tables 1–2)
  ThrusterLayout layout;       // from layout_file (DESIGN.md §5)
  double physics_hz = 1000.0;  // RK4 step rate, <= kMaxPhysicsHz
  double state_hz = 200.0;     // rovsim/state publish rate, <= kMaxStateHz; physics a multiple
  double thruster_time_constant_s = 0.0;  // first-order lag; 0 = ideal (the paper)
  PlantInitialState initial;              // pose and velocity at t = 0
  double start_wait_s = 30.0;             // hold t = 0 at most this long for thrust and disturbance
  // input_bounds: a thrust command beyond this × max_thrust_n is dropped by the reader; up to it
  // the plant clamps to max_thrust_n (and counts).
  double thrust_reject_factor = 2.0;
  DisturbanceBounds disturbance_bounds;  // rovsim/disturbance samples beyond are dropped

  // [N] per thruster: beyond this the reader drops a thrust command.
  ThrustVector thrust_reject_limit() const { return thrust_reject_factor * layout.max_thrust; }

  int steps_per_state() const { return static_cast<int>(physics_hz / state_hz + 0.5); }

  static PlantConfig from_config(const ConfigNode& config);
};

}  // namespace rovsim
