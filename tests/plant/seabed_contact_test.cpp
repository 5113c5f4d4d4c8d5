// Tests of plant/seabed_contact.h in the plant: a hull sunk or pushed onto the seabed comes to rest
// on it and never passes through it; sliding down a slope reaches the friction model's steady
// speed, computed here by hand from the same constants.
#include "plant/seabed_contact.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "plant/plant_simulator.h"
#include "vehicle/vehicle_file.h"

namespace rovsim {
namespace {

constexpr double kDt = 0.001;  // [s] the node's 1 kHz physics step

VehicleDescription heavy() {
  return VehicleDescription::load(std::string(ROVSIM_SOURCE_DIR) +
                                  "/config/bluerov2-heavy/vehicle.yaml");
}

// The plane z = h0 + slope · x sampled on a grid (bilinear: exactly the plane).
Seabed sloped_seabed(double h0, double slope) {
  DepthGrid g;
  g.nx = 41;
  g.ny = 11;
  g.x0 = -100.0;
  g.y0 = -50.0;
  g.cell_m = 10.0;
  for (int i = 0; i < g.nx; ++i) {
    for (int j = 0; j < g.ny; ++j) g.depth.push_back(h0 + slope * (g.x0 + i * g.cell_m));
  }
  return Seabed::grid(g, OutsideGrid::kEdge);
}

// The lowest point of the hull below the seabed, per sample: −clearance.
struct Settled {
  double deepest_penetration_m = 0.0;  // [m] over every step (≥ 0: below the seabed)
  SeabedContactReport last;
};

Settled run(PlantSimulator& plant, const PlantInputs& inputs, double duration_s) {
  Settled out;
  const int steps = static_cast<int>(std::lround(duration_s / kDt));
  for (int k = 0; k < steps; ++k) {
    plant.step(inputs, kDt);
    const SeabedContactReport r = plant.seabed_report();
    out.deepest_penetration_m = std::max(out.deepest_penetration_m, -r.lowest_clearance_m);
    out.last = r;
  }
  return out;
}

// Proves a hull released 0.5 m above a flat seabed settles with its lowest point on it (within
// 1 cm), never more than a spring's compression below: the BlueROV2 Heavy, ≈ 1 N heavy, and the
// same with 40 N pushed down on it for 10 s. At rest the four bottom corners share W − B + 40 N:
// each compressed (W − B + 40) / (4 k) = 0.10 mm.
TEST(SeabedContactTest, SunkAndPushedOntoAFlatSeabedItRestsOnIt) {
  const VehicleDescription v = heavy();
  constexpr double kSeabed = 20.0;
  const double half_height = 0.5 * v.size.z();
  PlantInitialState start;
  start.eta[2] = kSeabed - half_height - 0.5;  // the hull's bottom 0.5 m above the seabed
  PlantSimulator plant(VehicleModel(v.body), v.layout, 0.0, start);
  const SeabedContactParams params;
  plant.set_seabed_contact(SeabedContact(Seabed::flat(kSeabed), params, v.contact_points));
  PlantInputs inputs = PlantInputs::idle(v.layout.count());

  const Settled sunk = run(plant, inputs, 30.0);
  const double rest_bottom = plant.position().z() + half_height;
  std::printf(
      "sunk: hull bottom at %.6f m (seabed %.1f m), %d points touching, F_n %.3f N, "
      "deepest penetration %.3g m\n",
      rest_bottom, kSeabed, sunk.last.points_in_contact, sunk.last.normal_force_n,
      sunk.deepest_penetration_m);
  EXPECT_NEAR(rest_bottom, kSeabed, 0.01);
  EXPECT_EQ(sunk.last.points_in_contact, 4);
  const double net_weight = v.body.weight - v.body.buoyancy;
  EXPECT_NEAR(sunk.last.normal_force_n, net_weight, 1e-3 * net_weight);
  EXPECT_LT(sunk.deepest_penetration_m, 0.001);  // the spring's overshoot, never through

  inputs.external_wrench_body[2] = 40.0;  // [N] down
  const Settled pushed = run(plant, inputs, 10.0);
  const double expected = (net_weight + 40.0) / (4.0 * params.stiffness_n_m);
  std::printf("pushed with 40 N: penetration %.4g m (spring: %.4g m), deepest %.4g m\n",
              pushed.last.max_penetration_m, expected, pushed.deepest_penetration_m);
  EXPECT_NEAR(pushed.last.max_penetration_m, expected, 1e-3 * expected);
  EXPECT_LT(pushed.deepest_penetration_m, 0.001);
  EXPECT_NEAR(plant.position().z() + half_height, kSeabed, 0.01);
}

// Proves a hull driven hard into the seabed (200 N, five times the BlueROV2's vertical thrust,
// from 0.5 m/s down) is stopped on it: the penalty spring's compression, not a pass-through.
TEST(SeabedContactTest, DrivenIntoTheSeabedItStopsOnIt) {
  const VehicleDescription v = heavy();
  constexpr double kSeabed = 10.0;
  PlantInitialState start;
  start.eta[2] = kSeabed - 0.5 * v.size.z() - 0.2;
  start.nu[2] = 0.5;
  PlantSimulator plant(VehicleModel(v.body), v.layout, 0.0, start);
  plant.set_seabed_contact(SeabedContact(Seabed::flat(kSeabed), {}, v.contact_points));
  PlantInputs inputs = PlantInputs::idle(v.layout.count());
  inputs.external_wrench_body[2] = 200.0;
  const Settled driven = run(plant, inputs, 5.0);
  std::printf("driven with 200 N: deepest penetration %.4g m\n", driven.deepest_penetration_m);
  EXPECT_LT(driven.deepest_penetration_m, 0.005);
  EXPECT_GT(driven.deepest_penetration_m, 0.0);  // it does touch
  EXPECT_LT(std::abs(plant.nu()[2]), 1e-6);
}

// Proves sliding down a slope steadies at the speed V where friction and drag balance the
// down-slope force, computed by hand from the same constants. Upright (ν has no rotation), one
// contact point at the CG (neither the contact nor gravity turns the hull) and X_u̇ = Z_ẇ (no
// Munk moment): the hull translates along e = (cos α, 0, sin α) at V, u = V cos α, w = V sin α.
// The drag, D_x = −X_u u − X_|u|u u², D_z = −Z_w w − Z_|w|w w² (body = NED), has a part across
// the slope too, so with n = (sin α, 0, −cos α):
//   across:  F_n = (W − B) cos α + D_x sin α − D_z cos α,
//   along:   (W − B) sin α − D_x cos α − D_z sin α − μ F_n − c_t V = 0,
// the full Coulomb force μ F_n (V is far above the stiction speed).
TEST(SeabedContactTest, SlidingOnASlopeReachesTheFrictionModelsSteadySpeed) {
  VehicleDescription v = heavy();
  v.body.buoyancy = v.body.weight - 30.0;  // 30 N heavy: a hull weighted to sit on the bottom
  v.body.added_mass[0] = v.body.added_mass[2];
  constexpr double kSlope = 0.4;  // tan α: 40 %, beyond μ = 0.2
  SeabedContactParams params;
  params.friction_coefficient = 0.2;
  params.viscous_friction_n_s_m = 10.0;
  const Seabed seabed = sloped_seabed(20.0, kSlope);
  PlantInitialState start;
  start.eta[2] = seabed.depth(0.0, 0.0) - 1e-4;
  PlantSimulator plant(VehicleModel(v.body), v.layout, 0.0, start);
  plant.set_seabed_contact(SeabedContact(seabed, params, {Vector3d::Zero()}));
  const Settled slid = run(plant, PlantInputs::idle(v.layout.count()), 40.0);

  const double alpha = std::atan(kSlope), c = std::cos(alpha), s = std::sin(alpha);
  const VehicleParams& b = v.body;
  auto drag_x = [&](double speed) {
    const double u = speed * c;
    return -b.linear_damping[0] * u - b.quadratic_damping[0] * u * u;
  };
  auto drag_z = [&](double speed) {
    const double w = speed * s;
    return -b.linear_damping[2] * w - b.quadratic_damping[2] * w * w;
  };
  auto normal_force = [&](double speed) {
    return (b.weight - b.buoyancy) * c + drag_x(speed) * s - drag_z(speed) * c;
  };
  auto residual = [&](double speed) {
    return (b.weight - b.buoyancy) * s - drag_x(speed) * c - drag_z(speed) * s -
           params.friction_coefficient * normal_force(speed) -
           params.viscous_friction_n_s_m * speed;
  };
  double lo = 0.0, hi = 5.0;
  for (int k = 0; k < 200; ++k) (residual(0.5 * (lo + hi)) > 0.0 ? lo : hi) = 0.5 * (lo + hi);
  const double expected = 0.5 * (lo + hi);
  const Vector3d velocity = plant.attitude() * plant.nu().head<3>();
  const double along = velocity.dot(Vector3d(c, 0.0, s));
  std::printf(
      "slope %.0f %%, mu %.2f: steady %.6f m/s (hand %.6f m/s), F_n %.4f N (hand %.4f N), "
      "off the slope %.2g m/s, pitch %.2g rad, penetration %.3g m\n",
      100.0 * kSlope, params.friction_coefficient, along, expected, slid.last.normal_force_n,
      normal_force(expected), (velocity - along * Vector3d(c, 0.0, s)).norm(), plant.eta()[4],
      slid.last.max_penetration_m);
  EXPECT_NEAR(along, expected, 1e-4 * expected);
  EXPECT_LT((velocity - along * Vector3d(c, 0.0, s)).norm(), 1e-6);
  EXPECT_EQ(slid.last.points_in_contact, 1);
  EXPECT_NEAR(slid.last.normal_force_n, normal_force(expected), 1e-3);
  EXPECT_LT(slid.deepest_penetration_m, 0.001);
}

// Proves a hull on a slope below the friction angle stays (creeps at most at the regularised
// Coulomb's speed, below stiction_speed_m_s): tan α = 0.1 < μ = 0.5.
TEST(SeabedContactTest, BelowTheFrictionAngleItStays) {
  VehicleDescription v = heavy();
  v.body.buoyancy = v.body.weight - 30.0;
  const SeabedContactParams params;
  const Seabed seabed = sloped_seabed(20.0, 0.1);
  PlantInitialState start;
  start.eta[2] = seabed.depth(0.0, 0.0) - 0.5 * v.size.z() - 0.05;
  PlantSimulator plant(VehicleModel(v.body), v.layout, 0.0, start);
  plant.set_seabed_contact(SeabedContact(seabed, params, v.contact_points));
  run(plant, PlantInputs::idle(v.layout.count()), 20.0);
  const double x = plant.position().x();
  const Settled later = run(plant, PlantInputs::idle(v.layout.count()), 10.0);
  std::printf("10 %% slope: crept %.3g m in 10 s, %d points touching\n", plant.position().x() - x,
              later.last.points_in_contact);
  EXPECT_LT(std::abs(plant.position().x() - x), 10.0 * params.stiction_speed_m_s);
  EXPECT_GE(later.last.points_in_contact, 3);
  EXPECT_LT(later.deepest_penetration_m, 0.001);
}

// Proves a run that never reaches the seabed is bit for bit the run without one (config/paper's
// record stays equal when a scenario has no contact).
TEST(SeabedContactTest, AboveTheSeabedTheRunIsUnchanged) {
  const VehicleDescription v = heavy();
  PlantInputs inputs = PlantInputs::idle(v.layout.count());
  inputs.thrust_command[0] = 10.0;
  inputs.external_wrench_body[2] = -5.0;
  PlantSimulator open(VehicleModel(v.body), v.layout, 0.0);
  PlantSimulator with(VehicleModel(v.body), v.layout, 0.0);
  with.set_seabed_contact(SeabedContact(Seabed::flat(100.0), {}, v.contact_points));
  for (int k = 0; k < 5000; ++k) {
    open.step(inputs, kDt);
    with.step(inputs, kDt);
  }
  EXPECT_EQ(open.position(), with.position());
  EXPECT_EQ(open.nu(), with.nu());
}

TEST(SeabedContactTest, RefusesNoContactPoints) {
  EXPECT_THROW(SeabedContact(Seabed::flat(10.0), {}, {}), std::invalid_argument);
}

// Proves a diverged state stops the plant with a message instead of indexing the grid with a
// NaN: a contact far too damped for the step (c = 1e6 N·s/m per point) set directly on the
// simulator, bypassing the load's bound; and the grid refuses a non-finite position itself.
TEST(SeabedContactTest, ADivergedStateStopsThePlant) {
  const VehicleDescription v = heavy();
  EXPECT_THROW(sloped_seabed(20.0, 0.1).depth(std::nan(""), 0.0), std::domain_error);
  PlantInitialState start;
  start.eta[2] = 20.0 - 0.5 * v.size.z() + 0.01;  // the hull 1 cm into the seabed
  PlantSimulator plant(VehicleModel(v.body), v.layout, 0.0, start);
  SeabedContactParams params;
  params.damping_n_s_m = 1.0e6;
  plant.set_seabed_contact(SeabedContact(sloped_seabed(20.0, 0.1), params, v.contact_points));
  const PlantInputs inputs = PlantInputs::idle(v.layout.count());
  try {
    for (int k = 0; k < 1000; ++k) plant.step(inputs, kDt);
    ADD_FAILURE() << "1000 steps of a contact 1000x beyond RK4's bound stayed finite";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rovsim
