// A lumped-mass tether (issue 30; docs/waves-and-tether.md): N straight elastic segments between
// N + 1 nodes, node 0 at the top (TopPath), node N at the vehicle's attachment point. No DDS.
//
// Segment j joins nodes j and j + 1, unstretched length l₀ = L / N, unit vector e_j from j to
// j + 1, strain ε_j = |x_{j+1} − x_j| / l₀ − 1. Its tension (a cable carries no compression):
//   T_j = max(0, EA ε_j + C ε̇_j)  while ε_j > 0, else 0;   ε̇_j = e_j·(v_{j+1} − v_j) / l₀
// An interior node i (1 … N−1) carries l₀ of cable: mass m l₀, volume V = π d²/4 l₀, tangent
// t_i = (x_{i+1} − x_{i−1}) / |…|, and moves by
//   (m l₀ I + C_an ρ V (I − t tᵀ)) ẍ_i = T_i e_i − T_{i−1} e_{i−1} + f w l₀ ẑ
//       + f ½ ρ d l₀ (C_dn |u_n| u_n + π C_dt |u_t| u_t) + f ρ V (a + C_an (I − t tᵀ) a)
// u = u_water(x_i, t) − v_i split into u_t = (u·t) t and u_n = u − u_t (Morison drag on the
// velocity relative to the current and the waves), a = ∂u_water/∂t (Froude–Krylov and the
// normal added mass of the waves' acceleration), ẑ down. f ∈ [0, 1] is how much of the node is
// under the surface z = −η (a linear ramp over one diameter); above it the node weighs m g l₀ in
// air and feels no water: a buoyant cable floats. The mass matrix inverts in closed form:
//   ẍ = (F·t) t / (m l₀) + (F − (F·t) t) / (m l₀ + C_an ρ V).
// The ends are prescribed. The vehicle feels the last segment's pull plus the half segment its
// node carries: F_vehicle = −T_{N−1} e_{N−1} + f (½ w l₀ ẑ + ½ drag); the top's tension is T₀.
//
// Integration: classical RK4, either alone (step(): both ends' motion given as functions of
// time) or inside the plant's own RK4 step (stage() with the vehicle's stage state, finish()),
// so that the vehicle and the cable are one system integrated in the same step. Explicit RK4 is
// stable while h |λ| stays inside its region (|λ h| ≲ 2.8 near the imaginary axis): the stiffest
// axial mode (neighbours in opposition) has |λ| = ω = 2 √(EA / m) / l₀ while its damping ratio
// ζ = C / (m l₀² ω) · 2 is below 1, and ω (ζ + √(ζ² − 1)) above (stiffest_rate()); PlantConfig
// refuses a tether whose rate × the physics step exceeds 2.5. The water at the nodes is asked every
// 1 / water_update_hz (update_water()) and held in between. Nothing in a step allocates (but the
// first update_water in a sea of more components than any before, which sizes the anchors).
#pragma once

#include <vector>

#include "common/types.h"
#include "seabed/seabed.h"
#include "tether/tether_params.h"
#include "water/wave_field.h"

namespace rovsim {

// Where the two ends are and how they move, at one time.
struct TetherEnds {
  Vector3d top = Vector3d::Zero();  // [m] NED
  Vector3d top_velocity = Vector3d::Zero();
  Vector3d bottom = Vector3d::Zero();  // the vehicle's attachment point
  Vector3d bottom_velocity = Vector3d::Zero();
};

class TetherModel {
 public:
  // `density`: ρ of the water [kg/m³]; `gravity`: g [m/s²] (the weight in air above the surface).
  TetherModel(const TetherParams& params, double density_kg_m3, double gravity_m_s2);

  // Nodes evenly on the straight line from `top` to `bottom`, at rest.
  void lay_straight(const Vector3d& top, const Vector3d& bottom);

  // The seabed the nodes rest on from now on (not owned; null: none). Each interior node below
  // it feels, per metre of cable times l₀, δ = (z − h) / √(1 + |∇h|²) into it:
  //   F_n = max(0, k δ − c v·n) along the normal n, F_t = −μ F_n v_t / max(|v_t|, v_s)
  // (the hull's law, plant/seabed_contact.h, with TetherSeabedContact's constants).
  void set_seabed(const Seabed* seabed) { seabed_ = seabed; }

  // Asks the water's motion at every node (current + waves at time t); held until the next call.
  void update_water(const Vector3d& current_ned, const WaveField* waves, double t);

  // RK4 inside a caller's step of length h: stage s = 0 … 3 at the ends of that stage (stage 0:
  // the step's start state; 1, 2: the half step from stage 0's, 1's slope; 3: the full step
  // from stage 2's); returns the force [N, NED] on the vehicle at that stage. finish(h) then
  // takes the step.
  Vector3d stage(int s, double h, const TetherEnds& ends);
  void finish(double h, const TetherEnds& end_of_step);

  // A whole RK4 step with both ends prescribed (tests; a fixed top and a fixed bottom, or a
  // path): ends_at(t) gives them.
  template <typename EndsAt>
  void step(double t, double h, EndsAt ends_at) {
    stage(0, h, ends_at(t));
    stage(1, h, ends_at(t + 0.5 * h));
    stage(2, h, ends_at(t + 0.5 * h));
    stage(3, h, ends_at(t + h));
    finish(h, ends_at(t + h));
  }

  // Forces at the state now (positions and velocities as they are, the ends given): the
  // tension at both ends, the force on the vehicle, and each node's drag (the end nodes' half
  // segments included), for reports and tests.
  struct Measurement {
    double top_tension_n = 0.0;             // [N] |top_force|
    double bottom_tension_n = 0.0;          // [N] |vehicle_force|
    Vector3d top_force = Vector3d::Zero();  // [N] on the top point: T₀ e₀ + its half segment
    Vector3d vehicle_force = Vector3d::Zero();  // [N] on the vehicle
    double max_tension_n = 0.0;                 // the largest segment tension
  };
  Measurement measure(const TetherEnds& ends) const;
  // [N, NED] the drag on node i at the state now (i = 0 … N; the ends' half segments).
  Vector3d node_drag(int i) const;

  // Energy without drag: kinetic Σ ½ m l₀ |v|² + elastic Σ ½ EA l₀ ε² (taut segments) + the
  // potential of the weight in water −Σ w l₀ z (interior nodes, and half of it at each end,
  // whose weight the top and the vehicle carry). For tests.
  double energy() const;

  // [1/s] |λ| of the stiffest mode (the bound above).
  double stiffest_rate() const;

  int node_count() const { return static_cast<int>(x_.size()); }
  const std::vector<Vector3d>& positions() const { return x_; }
  const std::vector<Vector3d>& velocities() const { return v_; }
  std::vector<Vector3d>& mutable_velocities() { return v_; }  // tests: dynamic relaxation
  std::vector<Vector3d>& mutable_positions() { return x_; }
  const TetherParams& params() const { return params_; }

 private:
  // Three coordinates of every node (or segment), one array each: the loops over the nodes
  // vectorise, and nothing is allocated once they are sized.
  struct Coordinates {
    std::vector<double> c[3];
    void resize(std::size_t n) {
      for (std::vector<double>& a : c) a.assign(n, 0.0);
    }
  };
  // What one evaluation of the accelerations works in.
  struct Work {
    Coordinates e;                // segment j's unit vector e_j
    std::vector<double> tension;  // segment j's T_j
    Coordinates force, tangent;   // interior node i's force and t_i
    std::vector<double> submerged;
    void resize(std::size_t nodes);
  };

  // Accelerations of nodes 1 … N−1 for positions x and velocities v (ends written into them),
  // and the force on the vehicle; w holds the segments' tensions afterwards.
  Vector3d accelerations(Coordinates& x, Coordinates& v, const TetherEnds& ends, Coordinates& a,
                         Work& w) const;
  double submerged(const Vector3d& p, int i) const;  // f of the header
  Vector3d drag(int i, const Vector3d& t, const Vector3d& velocity, double share) const;
  // Adds each interior node's seabed force to w.force.
  void add_seabed_forces(const Coordinates& x, const Coordinates& v, Work& w) const;

  Vector3d seabed_force(const Vector3d& x, const Vector3d& v) const;

  TetherParams params_;
  const Seabed* seabed_ = nullptr;
  double rho_, g_;
  double l0_, node_mass_, node_volume_, normal_added_mass_;
  // Constants of the accelerations, hoisted: 1 / l₀, 1 / (m l₀), 1 / d, ½ ρ d l₀, π C_dt, ρ V,
  // the node's weight in air and in water.
  double inverse_l0_, inverse_node_mass_, inverse_diameter_, drag_scale_, tangential_drag_;
  double displaced_mass_, weight_in_air_, weight_in_water_;
  std::vector<Vector3d> x_, v_;    // the state (all N + 1 nodes; the ends prescribed)
  Coordinates water_u_, water_a_;  // the water at each node (update_water)
  std::vector<double> surface_z_;  // [m] NED z of the surface above each node (−η)
  // The waves' time phases at the last update_water and each node's anchor (WaveField's
  // anchored at(): one sine and cosine per component an update, not per node).
  WaveClock wave_clock_;
  std::vector<WaveAnchor> wave_anchors_;
  // RK4 buffers: the stage's positions and the four slopes (kx_[s] is stage s's velocities).
  Coordinates xs_;
  Coordinates kx_[4], kv_[4];
  Work work_;
  // measure()'s own copies of the state and its work (it runs 200 times a second in the plant:
  // no allocation), which make it, like the rest of the model, for one thread at a time.
  mutable Coordinates measure_x_, measure_v_, measure_a_;
  mutable Work measure_work_;
};

}  // namespace rovsim
