#include "plant/plant_config.h"

#include <cmath>
#include <cstdio>

#include "plant/seabed_contact.h"
#include "tether/tether_model.h"

namespace rovsim {
namespace {

// Physical bounds of the plant's own numbers: a start far outside them is a typo, not a run.
constexpr double kMaxThrusterTimeConstantS = 10.0;  // T200-class thrusters settle in 0.1–0.3 s
constexpr double kMaxInitialPositionM = 1e4;        // a 10 km box around the origin
constexpr double kMaxInitialSpeedMS = 10.0;         // no ROV moves at 20 knots
constexpr double kMaxInitialTurnRateRadS = 10.0;
constexpr double kPi = 3.14159265358979323846;
// |λ h| of explicit RK4's stability region reaches 2.83 on the imaginary axis and 2.79 on the
// real one; 2.5 leaves a margin for the drag and the vehicle's own modes.
constexpr double kMaxRateTimesStep = 2.5;

}  // namespace

PlantConfig PlantConfig::from_config(const ConfigNode& config) {
  PlantConfig c;
  c.vehicle_file = config.resolve_path("vehicle_file", "vehicle.yaml");
  const VehicleDescription vehicle = VehicleDescription::load(c.vehicle_file);
  c.vehicle_name = vehicle.name;
  c.vehicle = vehicle.body;
  c.layout = vehicle.layout;
  c.thruster_dynamics = vehicle.thruster_dynamics;
  c.contact_points = vehicle.contact_points;
  c.seabed_file = seabed_file_key(config);
  if (!c.seabed_file.empty()) c.seabed = SeabedDescription::load(c.seabed_file);

  const ConfigNode rates = config.section("rates");
  c.physics_hz = rates.get_rate_hz("physics_hz", c.physics_hz, kMaxPhysicsHz);
  c.state_hz = rates.get_rate_hz("state_hz", c.state_hz, kMaxStateHz);
  if (c.seabed) {
    // Explicit RK4 of the hull on the seabed: the contact's fastest rate in RK4's region too.
    const double rate = contact_stiffest_rate(c.seabed->contact,
                                              static_cast<int>(c.contact_points.size()), c.vehicle);
    if (rate / c.physics_hz > kMaxRateTimesStep) {
      char text[320];
      std::snprintf(text, sizeof(text),
                    "%s: contact: the hull's contact rate %.0f 1/s (%zu points on %s) x the "
                    "physics step is %.2f, beyond %.1f (RK4 would go unstable): a lower "
                    "stiffness_n_m, damping_n_s_m or friction, or a higher rates.physics_hz",
                    c.seabed->file.c_str(), rate, c.contact_points.size(), c.vehicle_name.c_str(),
                    rate / c.physics_hz, kMaxRateTimesStep);
      config.fail("seabed_file", text);
    }
  }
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
  c.thruster_time_constant_s = config.get_in_range(
      "thruster_time_constant_s", c.thruster_time_constant_s, 0.0, kMaxThrusterTimeConstantS);
  if (c.thruster_time_constant_s > 0.0) {
    for (const ThrusterDynamicsParams& p : c.thruster_dynamics) {
      if (!p.ideal()) {
        config.fail("thruster_time_constant_s",
                    "must be 0 when the vehicle file (" + c.vehicle_file +
                        ") gives thruster dynamics: set time_constant_s there (" +
                        "docs/thruster-dynamics.md)");
      }
    }
    for (ThrusterDynamicsParams& p : c.thruster_dynamics) {
      p.time_constant_s = c.thruster_time_constant_s;
    }
  }
  const ConfigNode initial = config.section("initial");
  c.initial.eta = initial.get("eta", c.initial.eta);
  c.initial.nu = initial.get("nu", c.initial.nu);
  for (int i = 0; i < 3; ++i) {
    if (std::abs(c.initial.eta[i]) > kMaxInitialPositionM) {
      initial.fail("eta", "x, y, z must be within ±10000 m");
    }
    if (std::abs(c.initial.eta[3 + i]) > kPi) initial.fail("eta", "φ, θ, ψ must be within ±π rad");
    if (std::abs(c.initial.nu[i]) > kMaxInitialSpeedMS) {
      initial.fail("nu", "u, v, w must be within ±10 m/s");
    }
    if (std::abs(c.initial.nu[3 + i]) > kMaxInitialTurnRateRadS) {
      initial.fail("nu", "p, q, r must be within ±10 rad/s");
    }
  }
  c.start_wait_s = config.get_non_negative("start_wait_s", c.start_wait_s);
  c.water = WaterProperties::from_water_file_key(config);
  const ConfigNode tether = config.section("tether");
  c.tether_enabled = tether.get("enabled", c.tether_enabled);
  if (c.tether_enabled) {
    c.tether = TetherParams::from_config(tether);
    c.tether_attachment = vehicle.tether_attachment;
    // Explicit RK4 of the cable with the vehicle: its stiffest mode must stay in RK4's region.
    TetherModel model(c.tether, c.water.density_kg_m3, c.water.gravity_m_s2);
    if (c.seabed) model.set_seabed(&c.seabed->seabed);
    const double reach = model.stiffest_rate() / c.physics_hz;
    if (reach > kMaxRateTimesStep) {
      char text[240];
      std::snprintf(text, sizeof(text),
                    "the cable's stiffest rate %.0f 1/s x the physics step is %.2f, beyond %.1f "
                    "(RK4 would go unstable): fewer segments, a lower EA or damping, or a higher "
                    "rates.physics_hz",
                    model.stiffest_rate(), reach, kMaxRateTimesStep);
      tether.fail("segments", text);
    }
  }
  return c;
}

}  // namespace rovsim
