// A tether's numbers (plant.yaml's `tether:` section, docs/waves-and-tether.md): the cable, its
// top point and what the plant does with it. No DDS.
//
// Defaults are Blue Robotics' Fathom ROV Tether (R2), the BlueROV2's: 7.6 mm diameter,
// 0.043 kg/m, neutrally buoyant in fresh water, 350+ lbf breaking strength (its datasheet). In
// sea water (ρ 1025 kg/m³) it is slightly buoyant: (0.043 − ρ π d²/4) g = −0.034 N/m. The
// datasheet gives no stiffness: EA ≈ 58 kN is that of the Kevlar that carries 1.56 kN at Kevlar
// 49's strength (≈ 3 GPa: 0.52 mm²) and modulus (112 GPa).
#pragma once

#include <string>
#include <vector>

#include "common/config.h"
#include "common/types.h"

namespace rovsim {

// Where the cable's top is: fixed, or moving along straight legs between timed points (a
// drifting boat), held at the last one after its time.
struct TopPath {
  struct Point {
    double t = 0.0;                        // [s] sim time
    Vector3d position = Vector3d::Zero();  // [m] NED
  };
  std::vector<Point> points;  // one point: fixed; times strictly increasing

  Vector3d position(double t) const;
  Vector3d velocity(double t) const;
};

// The cable's nodes on the seabed (plant.yaml's seabed_file): per metre of cable, the hull's
// contact law (plant/seabed_contact.h) with a node's l₀ for its length. The defaults keep the
// node's contact mode (√(k/m) = 482 rad/s for Fathom, ζ ≈ 0.5) well inside RK4's region at 1 kHz;
// a cable resting on the bottom sinks w / k into it (0.2 mm for 2 N/m).
struct TetherSeabedContact {
  double stiffness_n_m2 = 1.0e4;      // [N/m per m of cable] k
  double damping_n_s_m2 = 20.0;       // [N·s/m per m] c, on the penetration rate
  double friction_coefficient = 0.5;  // μ, Coulomb (a cable on sand, 0.4–0.6)
  double stiction_speed_m_s = 0.01;   // [m/s] below it the friction grows with the speed
};

struct TetherParams {
  static constexpr int kMinSegments = 2;
  static constexpr int kMaxSegments = 500;  // rovsim/tether carries at most 501 nodes

  double length_m = 60.0;                   // unstretched length L [m], (0, 10000]
  int segments = 50;                        // N, [kMinSegments, kMaxSegments]
  double diameter_m = 0.0076;               // d [m]: Fathom R2
  double mass_per_m_kg = 0.043;             // m [kg/m] in air: Fathom R2
  double weight_in_water_n_per_m = -0.034;  // w [N/m], down positive: Fathom R2 in sea water
  double axial_stiffness_n = 5.8e4;         // EA [N] (header)
  // C [N·s]: a segment's tension is EA ε + C ε̇ while taut (ε > 0); a slack one carries none.
  // 10 N·s damps the 50-segment default's highest axial mode by ζ ≈ 0.17 (TetherModel's
  // stiffest_rate: |λ| h = 1.94 at 1 kHz, inside RK4's region).
  double internal_damping_n_s = 10.0;
  double normal_drag_coefficient = 1.2;        // C_dn on d·l: a long cylinder (DNV-RP-C205 §6.7)
  double tangential_drag_coefficient = 0.008;  // C_dt on π·d·l: skin friction (MoorDyn's default)
  double normal_added_mass_coefficient = 1.0;  // C_an on ρ π d²/4 · l: a circular cylinder
  double breaking_strength_n = 1557.0;         // [N]: 350 lbf, Fathom R2
  TopPath top;                                 // where node 0 is
  // [Hz] how often the water's motion (current and waves) is asked at the nodes; the vehicle's
  // is asked at every RK4 stage. The waves' periods are seconds: 50 Hz is 100 samples a period.
  double water_update_hz = 50.0;
  TetherSeabedContact seabed_contact;  // used with a seabed only

  double segment_length_m() const { return length_m / segments; }

  // Reads a `tether:` section: length_m, segments, diameter_m, mass_per_m_kg,
  // weight_in_water_n_per_m, axial_stiffness_n, internal_damping_n_s, normal_drag_coefficient,
  // tangential_drag_coefficient, normal_added_mass_coefficient, breaking_strength_n,
  // water_update_hz, and top: {position: [x, y, z]} or top: {path: [{t, position}, …]}. Refuses
  // NaN, a length <= 0, fewer than 2 segments, … naming the file and key.
  static TetherParams from_config(const ConfigNode& tether);
};

}  // namespace rovsim
