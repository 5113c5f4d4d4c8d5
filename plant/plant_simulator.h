// The vehicle's motion integrated with fixed-step RK4 (DESIGN.md §2).
//
// Inputs per step: the commanded thrust of each of the layout's thrusters, the current in NED and
// an external body wrench. Attitude is a unit quaternion inside (no singularity at θ = ±90°); Euler
// angles come out. Physical limit: each command is first clamped to [−max_reverse_n, max_forward_n]
// of its thruster, so no thruster ever delivers more. A non-finite command gives 0 on that
// thruster. Both are counted, per step. Each thruster then delivers what its dynamics make of the
// clamped command (vehicle/thruster_dynamics.h: dead band, forward and reverse curves, slew-limited
// first-order lag; all off = ideal, the command at once, as in the paper).
//
// State x = (p, q, ν) integrated by RK4, plus each thruster's output f (what its motor has spun up
// to). One step() is classical RK4 over (p, q, ν) with the command, current and wrench held:
//   ṗ = R(q) ν₁,   q̇ = ½ q ⊗ (0, ω),
//   ν̇ = M⁻¹ (τ − C_RB(ν)ν − C_A(ν_r)ν_r − D(ν_r)ν_r − g(q)),
//   ν_r = ν − [R(q)ᵀ u_w(p, t) ; 0],   τ = B (e ⊙ f(t)) + τ_ext + τ_wave + τ_seabed(p, q, ν)
//   (e: thruster efficiency, 1 healthy, 0 failed; τ_seabed: plant/seabed_contact.h, when a
//   seabed is set)
// followed by renormalising q. The current is quasi-static (its acceleration is neglected).
// Waves (issue 30; docs/waves-and-tether.md): the water's velocity is u_w = v_c + u_wave(p, t),
// the Airy orbital velocity at the body origin p (water/wave_field.h), asked at each RK4 stage's
// own position and time, and the waves' acceleration a = ∂u_wave/∂t gives the inertia force of
// a body small against the wavelength (Morison's inertia term; Faltinsen 1990, ch. 7):
//   τ_wave = [ (ρ∇ I + M_A,11) a_b ;  r_b × ρ∇ a_b ],   a_b = R(q)ᵀ a,   ρ∇ = B / g
// ρ∇ a_b is the Froude–Krylov force (the undisturbed pressure gradient on the displaced volume,
// acting at the centre of buoyancy r_b), M_A,11 a_b = −diag(X_u̇, Y_v̇, Z_ẇ) a_b the added-mass
// part. A neutrally buoyant body without damping and M_RB = ρ∇ then moves with the water
// (ν̇ = a_b). Calm water (no waves) leaves the equations, and their bits, as before.
// A tether (attach_tether(); tether/tether_model.h) is integrated with the vehicle as one system
// in the same RK4 step: at each stage the cable's stage state meets the vehicle's attachment
// point at that stage (p + R r_a, velocity R (ν₁ + ω × r_a)), and its force F at that point
// enters τ as [Rᵀ F ; r_a × Rᵀ F]. No state of one is older than the other's, so the coupling
// adds no delay; the scheme is stable while the cable's own stiffest rate × h stays in RK4's
// region (PlantConfig checks 2.5). Without a tether, step() is what it was. f(t)
// does not depend on the body's state, so it is not integrated: ThrusterDynamics solves its ODE
// exactly over the step, and RK4's four stages take f at their own times (t, t + h/2, t + h/2,
// t + h), as RK4 takes any known input of time. The command is held over a step, so the dead
// band and the curves never switch inside one; where f has a corner inside a step (the slew ramp
// meeting the exponential: ḟ continuous, f̈ jumps; a lag-free ramp reaching its target: ḟ
// jumps) that one step loses RK4's fourth order in ν, but f stays exact and nothing can go
// unstable (docs/thruster-dynamics.md). An ideal thruster delivers its command from the step's
// start, exactly as before thruster dynamics existed.
// Nothing in step() allocates on the heap (but the first step in a sea of more components than
// any before, which sizes the waves' reference: stage_waves()).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "common/types.h"
#include "plant/seabed_contact.h"
#include "tether/tether_model.h"
#include "vehicle/thruster_dynamics.h"
#include "vehicle/thruster_layout.h"
#include "vehicle/vehicle_model.h"
#include "water/wave_field.h"

namespace rovsim {

struct PlantInputs {
  // [N] per thruster (the layout's count), as commanded; step() clamps it to the limits.
  ThrustVector thrust_command;
  // Thrust each thruster really delivers per newton commanded: 1 healthy, 0 failed.
  ThrustVector thruster_efficiency;
  Vector3d current_ned = Vector3d::Zero();           // [m/s] water velocity in NED
  Vector6d external_wrench_body = Vector6d::Zero();  // [N, N·m] τ_ext in body axes
  // The waves, asked at every RK4 stage (the generator's sea, rebuilt from its samples); null:
  // calm water. Shared, so that copying the inputs does not allocate.
  std::shared_ptr<const WaveField> waves;

  // No thrust from any of `thruster_count` thrusters, all healthy; still water, no wrench.
  static PlantInputs idle(int thruster_count) {
    PlantInputs in;
    in.thrust_command = ThrustVector::Zero(thruster_count);
    in.thruster_efficiency = ThrustVector::Ones(thruster_count);
    return in;
  }
};

struct PlantInitialState {
  Vector6d eta = Vector6d::Zero();  // [m, rad] x y z φ θ ψ in NED
  Vector6d nu = Vector6d::Zero();   // [m/s, rad/s] u v w p q r in body axes
};

// Everything step() carries from one step to the next: enough to continue a run exactly where
// it was (a restarted rov_plant, plant/plant_checkpoint.h).
struct PlantSnapshot {
  double time = 0.0;                                             // [s] sim time
  Vector3d position = Vector3d::Zero();                          // [m] NED
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();  // body to NED, unit
  Vector6d nu = Vector6d::Zero();                                // [m/s, rad/s] body velocity
  ThrustVector thrust_output;  // [N] each thruster's output f (ThrusterDynamics::output())
  ThrustVector thrust;         // [N] delivered over the last step
  // The tether's nodes (all N + 1, NED), empty without one: a resumed cable keeps its shape and
  // motion. Its water is asked again at the first step after a restore.
  std::vector<Vector3d> tether_positions;   // [m]
  std::vector<Vector3d> tether_velocities;  // [m/s]
};

class PlantSimulator {
 public:
  // `dynamics`: one per thruster of the layout, or empty for all ideal. Throws
  // std::invalid_argument if there are more or fewer, if one is out of range
  // (ThrusterDynamics), or if the layout is not valid (ThrusterLayout::validate()).
  PlantSimulator(const VehicleModel& model, const ThrusterLayout& layout,
                 const std::vector<ThrusterDynamicsParams>& dynamics,
                 const PlantInitialState& initial = {});
  // The same lag T [s] on every thruster and nothing else (plant.yaml's thruster_time_constant_s;
  // 0 = ideal). Throws std::invalid_argument if T is negative or not finite.
  PlantSimulator(const VehicleModel& model, const ThrusterLayout& layout,
                 double thruster_time_constant_s, const PlantInitialState& initial = {});

  // The seabed the hull meets from now on (plant/seabed_contact.h): its wrench joins τ_ext in
  // every RK4 stage, at that stage's pose and velocity. None (the default): open water.
  void set_seabed_contact(std::optional<SeabedContact> contact) { contact_ = std::move(contact); }
  const SeabedContact* seabed_contact() const { return contact_ ? &*contact_ : nullptr; }
  // What the contact does at the current state (all zero without a seabed).
  SeabedContactReport seabed_report() const;

  // Advances the state by dt [s] with the inputs held constant over the step. Throws
  // std::invalid_argument if the inputs' sizes are not the thruster count or if dt is not a
  // positive finite number. (The thrusters' ODE is solved exactly: any dt is stable for it.)
  void step(const PlantInputs& inputs, double dt);

  double time() const { return time_; }  // [s] sim time, starts at 0
  int thruster_count() const { return static_cast<int>(max_forward_.size()); }
  Vector6d eta() const;                                   // [m, rad] position and Euler angles
  const Vector3d& position() const { return position_; }  // [m] NED
  const Vector6d& nu() const { return nu_; }              // [m/s, rad/s] body velocity
  const Vector6d& nu_dot() const { return nu_dot_; }      // [m/s², rad/s²] at the last step's end
  const Eigen::Quaterniond& attitude() const { return attitude_; }
  // [N] delivered by each thruster at the end of the last step: efficiency ⊙ output f.
  const ThrustVector& thrust() const { return thrust_; }
  Vector6d thrust_wrench() const;  // [N, N·m] B · delivered thrust

  // Steps so far whose command had at least one thruster beyond its limits (clamped), or
  // at least one non-finite thruster command (that thruster got 0).
  std::uint64_t clamped_steps() const { return clamped_steps_; }
  std::uint64_t non_finite_steps() const { return non_finite_steps_; }
  std::uint64_t steps() const { return steps_; }

  // A tether from `params.top` to the body point `attachment_body` [m], laid straight and at rest
  // from the top's position at the current time; `density` and `gravity` are the water's.
  // `seabed` (not owned; null: none): the bottom its nodes rest on.
  void attach_tether(const TetherParams& params, const Vector3d& attachment_body,
                     double density_kg_m3, double gravity_m_s2, const Seabed* seabed = nullptr);
  const TetherModel* tether() const { return tether_ ? &*tether_ : nullptr; }
  // The ends of the tether now (its top on its path, the attachment on the vehicle).
  TetherEnds tether_ends() const;

  PlantSnapshot snapshot() const;
  // Continues from `state`. Throws std::invalid_argument if anything in it is not finite, the
  // time is negative, the attitude is not a unit quaternion (to 1e-6) or its thrust vectors are
  // not of the thruster count. With a tether attached: its nodes from the snapshot when it has
  // as many as the cable (else, a checkpoint without them or of another cable, laid straight
  // and at rest again from the restored pose; tether_restored() says which).
  void restore(const PlantSnapshot& state);
  bool tether_restored() const { return tether_restored_; }

 private:
  // Throws std::runtime_error when the integration diverged (an Inf or NaN in the state).
  void check_finite() const;
  struct Derivative;  // time derivative of (p, q, ν), defined in the .cpp
  // `wave`: the waves at the position at the stage's time, null in calm water (stage_waves()).
  Derivative derivative(const Vector3d& position, const Eigen::Quaterniond& attitude,
                        const Vector6d& nu, const ThrustVector& thrust, const PlantInputs& inputs,
                        const WaveKinematics* wave, const Vector6d* tether_wrench = nullptr) const;
  // The waves at the vehicle at (p, t), null in calm water; valid until the next call. `exact`
  // (a step's start and end): WaveField::at, kept as the reference of the step's later stages,
  // and taken again without work at the next step's start when the vehicle is where this left
  // it. Otherwise (stages 2–4) WaveField::near that reference: equal to rounding, without a
  // sine, a cosine or an exponential.
  const WaveKinematics* stage_waves(const PlantInputs& inputs, const Vector3d& p, double t,
                                    bool exact);
  // The tether's ends for a vehicle state at time t.
  TetherEnds tether_ends(double t, const Vector3d& position, const Eigen::Quaterniond& attitude,
                         const Vector6d& nu) const;
  // The tether's force at the attachment as a body wrench, for a vehicle attitude.
  Vector6d tether_wrench(const Vector3d& force_ned, const Eigen::Quaterniond& attitude) const;
  void step_with_tether(const PlantInputs& inputs, double h, const ThrustVector& start,
                        const ThrustVector& middle);

  // The command within the thrusters' limits; counts what it had to change.
  ThrustVector limited(const ThrustVector& command);

  VehicleModel model_;
  ConfigurationMatrix configuration_;
  ThrustVector max_forward_;                 // [N] per thruster, > 0
  ThrustVector max_reverse_;                 // [N] per thruster, > 0 (thrust >= −max_reverse_)
  std::vector<ThrusterDynamics> thrusters_;  // one per thruster, each holding its output f
  std::optional<SeabedContact> contact_;

  double time_ = 0.0;
  Vector3d position_;
  Eigen::Quaterniond attitude_;
  Vector6d nu_;
  Vector6d nu_dot_ = Vector6d::Zero();
  ThrustVector thrust_output_;  // [N] f of every thruster (before efficiency)
  ThrustVector thrust_;         // [N] efficiency ⊙ f, as delivered
  std::optional<TetherModel> tether_;
  Vector3d tether_attachment_ = Vector3d::Zero();  // r_a [m], body
  double next_tether_water_time_ = 0.0;            // [s] when the nodes' water is asked again
  Vector3d last_tether_force_ = Vector3d::Zero();  // [N] NED, the last stage's pull
  bool tether_restored_ = false;
  // stage_waves(): the field of the reference (held, so that its address is not another's), the
  // reference, and the kinematics there and at the last stage.
  std::shared_ptr<const WaveField> wave_field_;
  WaveReference wave_reference_;
  WaveKinematics reference_wave_, stage_wave_;
  std::uint64_t steps_ = 0;
  std::uint64_t clamped_steps_ = 0;
  std::uint64_t non_finite_steps_ = 0;
};

}  // namespace rovsim
