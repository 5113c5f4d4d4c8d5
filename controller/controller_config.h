// Everything rov_controller reads from its YAML file (config/paper/controller.yaml documents
// each key).
#pragma once

#include <memory>
#include <string>

#include "common/config.h"
#include "controller/sliding_mode_controller.h"
#include "controller/spiral_reference.h"
#include "plant/vehicle_model.h"

namespace rovsim {

enum class ReferenceKind { kSpiral, kHold };

struct ControllerConfig {
  double rate_hz = 200.0;
  ControlLaw law = ControlLaw::kAsm;
  std::string gains_preset = "tuned";  // which entry of `presets:` is used
  SlidingModeGains gains;              // that preset
  ReferenceKind reference = ReferenceKind::kSpiral;
  SpiralParams spiral;
  Vector6d hold_pose = Vector6d::Zero();
  // The controller's nominal model (the paper's "uncertain parameters"): model_file, then
  // mass/inertia/added mass scaled by model_error.mass_scale and damping by damping_scale.
  VehicleParams nominal_model;

  std::unique_ptr<TrajectoryReference> make_reference() const;
  static ControllerConfig from_config(const ConfigNode& config);
};

std::string to_string(ControlLaw law);

}  // namespace rovsim
