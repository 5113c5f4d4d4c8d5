// The tether integrated with the vehicle in the plant's RK4 step (plant/plant_simulator.h): one
// system, so energy is conserved without drag, and the scenario's stiff Fathom cable is stable
// on a 13.5 kg vehicle at 1 kHz.
#include <cmath>
#include <cstdio>
#include <memory>

#include <gtest/gtest.h>

#include "plant/plant_simulator.h"
#include "tests/support/allocation_counter.h"

namespace rovsim {
namespace {

constexpr double kRho = 1025.0;
constexpr double kG = 9.80665;

// A 20 kg body with no added mass, no damping and no restoring moment (W = B at the origin).
VehicleParams free_body() {
  VehicleParams p;
  p.mass = 20.0;
  p.inertia = Vector3d(1.0, 1.5, 1.2);
  p.added_mass.setZero();
  p.linear_damping.setZero();
  p.quadratic_damping.setZero();
  p.weight = p.buoyancy = 196.0;
  p.center_of_buoyancy.setZero();
  return p;
}

// Proves the coupling: a free body on a stretched, swinging cable without drag or damping (the
// cable's weight in water 1 N/m, EA 2 kN, top fixed, made fast 0.5 m off the body's centre)
// keeps the energy of the whole (the body's ½ νᵀ M ν plus the cable's) to 0.1 % of the body's
// largest kinetic energy over 10 s, while the cable pulls it about and turns it.
TEST(PlantTetherTest, BodyAndCableConserveEnergyTogether) {
  const VehicleParams body = free_body();
  PlantInitialState initial;
  initial.eta << 25.0, 0.0, 15.0, 0.0, 0.0, 0.3;
  PlantSimulator plant(VehicleModel(body), ThrusterLayout::paper_default(), 0.0, initial);
  TetherParams cable;
  cable.length_m = 24.0;
  cable.segments = 24;
  cable.mass_per_m_kg = 0.2;
  cable.weight_in_water_n_per_m = 1.0;
  cable.axial_stiffness_n = 2000.0;
  cable.internal_damping_n_s = 0.0;
  cable.normal_drag_coefficient = 0.0;
  cable.tangential_drag_coefficient = 0.0;
  cable.normal_added_mass_coefficient = 0.0;
  cable.top.points = {{0.0, Vector3d(0.0, 0.0, 10.0)}};
  plant.attach_tether(cable, Vector3d(0.5, 0.1, 0.0), kRho, kG);
  const Matrix6d m = VehicleModel(body).mass_matrix();
  auto energy = [&] { return 0.5 * plant.nu().dot(m * plant.nu()) + plant.tether()->energy(); };
  const double e0 = energy();
  const PlantInputs idle = PlantInputs::idle(8);
  double worst = 0.0, travelled = 0.0, turned = 0.0, kinetic = 0.0;
  for (int k = 0; k < 10000; ++k) {
    plant.step(idle, 1e-3);
    worst = std::max(worst, std::abs(energy() - e0));
    kinetic = std::max(kinetic, 0.5 * plant.nu().dot(m * plant.nu()));
    travelled = std::max(travelled, (plant.eta().head<3>() - initial.eta.head<3>()).norm());
    turned = std::max(turned, std::abs(plant.eta()[5] - initial.eta[5]));
  }
  std::printf(
      "body + cable: energy %.4f J, largest change over 10 s %.3e J, %.4f %% of the body's "
      "largest kinetic energy %.3f J; the body moved up to %.2f m and turned up to %.3f "
      "rad\n",
      e0, worst, 100.0 * worst / kinetic, kinetic, travelled, turned);
  EXPECT_GT(travelled, 0.5);
  EXPECT_GT(turned, 0.01);
  EXPECT_LT(worst, 1e-3 * kinetic);
}

// Proves the scenario's cable (60 m Fathom R2 in 50 segments, EA 58 kN) on a 13.5 kg body at
// 1 kHz is stable and holds the body against a 0.5 m/s current: from 58 m downstream of the boat
// it comes (nearly) to rest on the taut cable within 60 s, no segment near breaking, and the
// cable's pull at the attachment is the body's drag (−D(ν_r)ν_r of its own model, in NED)
// within 2 %.
TEST(PlantTetherTest, FathomCableHoldsABlueRovInACurrent) {
  VehicleParams body = free_body();
  body.mass = 13.5;
  body.linear_damping << -13.7, -13.7, -33.0, -0.8, -0.8, -0.8;
  body.quadratic_damping << -141.0, -217.0, -190.0, -1.19, -0.47, -1.5;
  body.added_mass << -6.36, -7.12, -18.68, -0.189, -0.135, -0.222;
  PlantInitialState initial;
  initial.eta << 38.0, 0.0, 5.0, 0.0, 0.0, 0.0;
  PlantSimulator plant(VehicleModel(body), ThrusterLayout::paper_default(), 0.0, initial);
  TetherParams cable;  // the defaults: Fathom R2, 60 m, 50 segments
  cable.top.points = {{0.0, Vector3d(-20.0, 0.0, 0.0)}};
  plant.attach_tether(cable, Vector3d(0.2, 0.0, 0.0), kRho, kG);
  std::printf("Fathom cable: stiffest rate %.0f 1/s x 1 ms = %.2f (RK4's limit about 2.8)\n",
              plant.tether()->stiffest_rate(), plant.tether()->stiffest_rate() * 1e-3);
  ASSERT_LT(plant.tether()->stiffest_rate() * 1e-3, 2.5);
  PlantInputs inputs = PlantInputs::idle(8);
  inputs.current_ned = Vector3d(0.5, 0.0, 0.0);
  double largest = 0.0;
  for (int k = 0; k < 60000; ++k) {
    plant.step(inputs, 1e-3);
    if (k % 100 == 0) {
      largest = std::max(largest, plant.tether()->measure(plant.tether_ends()).max_tension_n);
    }
  }
  ASSERT_TRUE(plant.eta().allFinite());
  const TetherModel::Measurement m = plant.tether()->measure(plant.tether_ends());
  const Matrix3d r = plant.attitude().toRotationMatrix();
  Vector6d nu_r = plant.nu();
  nu_r.head<3>() -= r.transpose() * inputs.current_ned;
  const VehicleModel model(body);
  const Vector3d drag = r * (-(model.damping(nu_r) * nu_r).head<3>());
  std::printf(
      "after 60 s in 0.5 m/s: body at (%.2f, %.2f, %.2f) m, %.4f m/s; pull at the "
      "vehicle (%.3f, %.3f, %.3f) N, its drag (%.3f, %.3f, %.3f) N; at the boat %.2f N; "
      "largest segment tension %.2f N\n",
      plant.eta()[0], plant.eta()[1], plant.eta()[2], plant.nu().head<3>().norm(),
      m.vehicle_force[0], m.vehicle_force[1], m.vehicle_force[2], drag[0], drag[1], drag[2],
      m.top_tension_n, largest);
  EXPECT_LT(plant.nu().head<3>().norm(), 0.05);  // nearly: the floating cable still lifts it
  EXPECT_LT(largest, cable.breaking_strength_n);
  EXPECT_NEAR((m.vehicle_force + drag).norm(), 0.0, 0.02 * drag.norm());
  EXPECT_GT(drag.norm(), 30.0);  // it is held against the current, not adrift with it
}

// Proves a tethered step in waves allocates nothing on the heap once the first step has sized
// the waves' reference and the nodes' anchors: a JONSWAP sea of 32 components with the Fathom
// cable, 2000 steps (40 of the nodes' water updates, the vehicle's waves at every stage), and the
// counter moves for a new, a std::vector and a VectorXd.
TEST(PlantTetherTest, TetheredStepInWavesDoesNotAllocate) {
  if (!test_support::counts_allocations()) GTEST_SKIP() << "allocation counting needs glibc";
  PlantInitialState initial;
  initial.eta << 38.0, 0.0, 5.0, 0.0, 0.0, 0.0;
  PlantSimulator plant(VehicleModel(VehicleParams{}), ThrusterLayout::paper_default(), 0.0,
                       initial);
  TetherParams cable;
  cable.top.points = {{0.0, Vector3d(-20.0, 0.0, 0.0)}};
  plant.attach_tether(cable, Vector3d(0.2, 0.0, 0.0), kRho, kG);
  SeaState sea;
  sea.kind = WaveKind::kJonswap;
  sea.components = 32;
  sea.depth_m = 30.0;
  PlantInputs inputs = PlantInputs::idle(8);
  inputs.current_ned = Vector3d(0.5, 0.0, 0.0);
  inputs.waves = std::make_shared<const WaveField>(sea);
  plant.step(inputs, 1e-3);
  const long before = test_support::allocation_count();
  for (int k = 0; k < 2000; ++k) plant.step(inputs, 1e-3);
  const long after = test_support::allocation_count();
  EXPECT_EQ(after - before, 0);
  EXPECT_TRUE(plant.eta().allFinite());
  test_support::expect_counter_sees_new_vector_and_eigen();
}

}  // namespace
}  // namespace rovsim
