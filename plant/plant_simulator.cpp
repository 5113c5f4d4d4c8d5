#include "plant/plant_simulator.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "common/frames.h"

namespace rovsim {

// ẋ for x = (p, q, ν). The quaternion rate is kept as raw coefficients (Eigen's x, y, z, w
// order) so that RK4 can form linear combinations of it.
struct PlantSimulator::Derivative {
  Vector3d position;         // ṗ = R(q) ν₁ [m/s], NED
  Eigen::Vector4d attitude;  // q̇ = ½ q ⊗ (0, ω), coefficients (x, y, z, w)
  Vector6d nu;               // ν̇ [m/s², rad/s²], body
};

namespace {

// q + h·q̇ on raw coefficients (the result is not unit length; derivative() normalises it).
Eigen::Quaterniond advance(const Eigen::Quaterniond& q, const Eigen::Vector4d& rate, double h) {
  Eigen::Quaterniond out;
  out.coeffs() = q.coeffs() + h * rate;
  return out;
}

// The lag T on each of the layout's thrusters, nothing else.
std::vector<ThrusterDynamicsParams> uniform_lag(const ThrusterLayout& layout, double t) {
  if (!(t >= 0.0) || !std::isfinite(t)) {
    throw std::invalid_argument("PlantSimulator: thruster time constant must be >= 0 s, got " +
                                std::to_string(t));
  }
  ThrusterDynamicsParams p;
  p.time_constant_s = t;
  return std::vector<ThrusterDynamicsParams>(layout.thrusters.size(), p);
}

}  // namespace

PlantSimulator::PlantSimulator(const VehicleModel& model, const ThrusterLayout& layout,
                               double thruster_time_constant_s, const PlantInitialState& initial)
    : PlantSimulator(model, layout, uniform_lag(layout, thruster_time_constant_s), initial) {}

PlantSimulator::PlantSimulator(const VehicleModel& model, const ThrusterLayout& layout,
                               const std::vector<ThrusterDynamicsParams>& dynamics,
                               const PlantInitialState& initial)
    : model_(model),
      configuration_(layout.configuration_matrix()),
      max_forward_(layout.max_forward()),
      max_reverse_(layout.max_reverse()),
      position_(initial.eta.head<3>()),
      attitude_(quaternion_from_euler(initial.eta.tail<3>())),
      nu_(initial.nu) {
  layout.validate();
  if (!dynamics.empty() && static_cast<int>(dynamics.size()) != layout.count()) {
    throw std::invalid_argument("PlantSimulator: " + std::to_string(layout.count()) +
                                " thrusters, got dynamics for " + std::to_string(dynamics.size()));
  }
  for (int i = 0; i < layout.count(); ++i) {
    thrusters_.emplace_back(dynamics.empty() ? ThrusterDynamicsParams{} : dynamics[i]);
  }
  thrust_output_ = ThrustVector::Zero(layout.count());
  thrust_ = ThrustVector::Zero(layout.count());
  if (!initial.eta.allFinite() || !initial.nu.allFinite()) {
    throw std::invalid_argument("PlantSimulator: initial eta and nu must be finite");
  }
  attitude_.normalize();
  const Derivative d = derivative(position_, attitude_, nu_, thrust_output_,
                                  PlantInputs::idle(thruster_count()), nullptr);
  nu_dot_ = d.nu;
}

PlantSimulator::Derivative PlantSimulator::derivative(
    const Vector3d& position, const Eigen::Quaterniond& attitude, const Vector6d& nu,
    const ThrustVector& thrust, const PlantInputs& inputs, const WaveKinematics* wave,
    const Vector6d* tether_wrench) const {
  // RK4 stages see slightly non-unit quaternions; the rotation is taken from the unit one.
  const Matrix3d rotation = attitude.normalized().toRotationMatrix();

  Vector6d nu_r = nu;
  Vector6d tau = configuration_ * inputs.thruster_efficiency.cwiseProduct(thrust) +
                 inputs.external_wrench_body;
  if (wave) {
    nu_r.head<3>() -= rotation.transpose() * (inputs.current_ned + wave->velocity_ned);
    // τ_wave (header): Froude–Krylov at r_b plus the added-mass part of the inertia force.
    const Vector3d a_body = rotation.transpose() * wave->acceleration_ned;
    const VehicleParams& p = model_.params();
    const double displaced_mass = p.buoyancy / inputs.waves->sea().gravity_m_s2;  // ρ∇
    const Vector3d added = -p.added_mass.head<3>();
    tau.head<3>() += displaced_mass * a_body + added.cwiseProduct(a_body);
    tau.tail<3>() += p.center_of_buoyancy.cross(displaced_mass * a_body);
  } else {
    nu_r.head<3>() -= rotation.transpose() * inputs.current_ned;
  }
  if (tether_wrench) tau += *tether_wrench;
  if (contact_) contact_->add_wrench(position, rotation, nu, tau);

  Derivative d;
  d.position = rotation * nu.head<3>();
  const Eigen::Quaterniond omega(0.0, nu[3], nu[4], nu[5]);  // (w, x, y, z)
  d.attitude = 0.5 * (attitude * omega).coeffs();
  d.nu = model_.acceleration(nu, nu_r, rotation, tau);
  return d;
}

const WaveKinematics* PlantSimulator::stage_waves(const PlantInputs& inputs, const Vector3d& p,
                                                  double t, bool exact) {
  if (!inputs.waves || inputs.waves->calm()) return nullptr;
  const WaveField& field = *inputs.waves;
  const bool same_field = wave_field_.get() == &field;
  if (exact) {
    if (!(same_field && wave_reference_.time == t && wave_reference_.point == p)) {
      wave_field_ = inputs.waves;
      reference_wave_ = field.at(p, t, &wave_reference_);
      wave_reference_.point = p;  // (at() keeps none while the sea's ramp has not begun)
      wave_reference_.time = t;
    }
    return &reference_wave_;
  }
  stage_wave_ = same_field ? field.near(wave_reference_, p, t) : field.at(p, t);
  return &stage_wave_;
}

ThrustVector PlantSimulator::limited(const ThrustVector& command) {
  ThrustVector out(thruster_count());
  bool clamped = false, non_finite = false;
  for (int i = 0; i < thruster_count(); ++i) {
    const double f = command[i];
    if (!std::isfinite(f)) {
      out[i] = 0.0;
      non_finite = true;
    } else if (f > max_forward_[i]) {
      out[i] = max_forward_[i];
      clamped = true;
    } else if (f < -max_reverse_[i]) {
      out[i] = -max_reverse_[i];
      clamped = true;
    } else {
      out[i] = f;
    }
  }
  clamped_steps_ += clamped ? 1 : 0;
  non_finite_steps_ += non_finite ? 1 : 0;
  return out;
}

void PlantSimulator::step(const PlantInputs& requested, double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    throw std::invalid_argument("PlantSimulator::step: dt must be > 0 s, got " +
                                std::to_string(dt));
  }
  if (requested.thrust_command.size() != thruster_count() ||
      requested.thruster_efficiency.size() != thruster_count()) {
    throw std::invalid_argument(
        "PlantSimulator::step: " + std::to_string(thruster_count()) +
        " thrusters, got a command of " + std::to_string(requested.thrust_command.size()) +
        " and efficiencies of " + std::to_string(requested.thruster_efficiency.size()));
  }
  PlantInputs inputs = requested;
  inputs.thrust_command = limited(requested.thrust_command);
  ++steps_;

  const double h = dt;
  // Each thruster's output at RK4's stage times: the step's start (an ideal thruster is already
  // at its command there), its middle and its end. (+ 0.0 turns a −0 into +0 as the RK4-integrated
  // lag of earlier versions did, so that ideal runs keep their bits.)
  ThrustVector start(thruster_count());
  ThrustVector middle(thruster_count());
  for (int i = 0; i < thruster_count(); ++i) {
    const double command = inputs.thrust_command[i];
    start[i] = thrusters_[i].output_at(command, 0.0);
    middle[i] = thrusters_[i].output_at(command, 0.5 * h) + 0.0;
    thrusters_[i].advance(command, h);
    thrust_output_[i] = thrusters_[i].output() + 0.0;
  }

  if (tether_) {
    step_with_tether(inputs, h, start, middle);
    check_finite();
    return;
  }
  const double t0 = time_;
  const Derivative k1 = derivative(position_, attitude_, nu_, start, inputs,
                                   stage_waves(inputs, position_, t0, true));
  const Vector3d p2 = position_ + 0.5 * h * k1.position;
  const Derivative k2 =
      derivative(p2, advance(attitude_, k1.attitude, 0.5 * h), nu_ + 0.5 * h * k1.nu, middle,
                 inputs, stage_waves(inputs, p2, t0 + 0.5 * h, false));
  const Vector3d p3 = position_ + 0.5 * h * k2.position;
  const Derivative k3 =
      derivative(p3, advance(attitude_, k2.attitude, 0.5 * h), nu_ + 0.5 * h * k2.nu, middle,
                 inputs, stage_waves(inputs, p3, t0 + 0.5 * h, false));
  const Vector3d p4 = position_ + h * k3.position;
  const Derivative k4 = derivative(p4, advance(attitude_, k3.attitude, h), nu_ + h * k3.nu,
                                   thrust_output_, inputs, stage_waves(inputs, p4, t0 + h, false));

  const double w = h / 6.0;
  position_ += w * (k1.position + 2.0 * k2.position + 2.0 * k3.position + k4.position);
  attitude_.coeffs() += w * (k1.attitude + 2.0 * k2.attitude + 2.0 * k3.attitude + k4.attitude);
  attitude_.normalize();
  nu_ += w * (k1.nu + 2.0 * k2.nu + 2.0 * k3.nu + k4.nu);
  time_ += dt;
  check_finite();

  thrust_ = inputs.thruster_efficiency.cwiseProduct(thrust_output_);
  nu_dot_ = derivative(position_, attitude_, nu_, thrust_output_, inputs,
                       stage_waves(inputs, position_, time_, true))
                .nu;
}

void PlantSimulator::check_finite() const {
  if (position_.allFinite() && attitude_.coeffs().allFinite() && nu_.allFinite()) return;
  throw std::runtime_error(
      "the vehicle's state went non-finite at t = " + std::to_string(time_) +
      " s: a constant of the model, the contact or the tether is beyond what the physics step "
      "integrates (a higher rates.physics_hz, or softer constants)");
}

void PlantSimulator::attach_tether(const TetherParams& params, const Vector3d& attachment_body,
                                   double density, double gravity, const Seabed* seabed) {
  tether_.emplace(params, density, gravity);
  tether_->set_seabed(seabed);
  tether_attachment_ = attachment_body;
  const TetherEnds ends = tether_ends();
  tether_->lay_straight(ends.top, ends.bottom);
  next_tether_water_time_ = time_;
}

TetherEnds PlantSimulator::tether_ends(double t, const Vector3d& position,
                                       const Eigen::Quaterniond& attitude,
                                       const Vector6d& nu) const {
  const Matrix3d r = attitude.normalized().toRotationMatrix();
  TetherEnds e;
  e.top = tether_->params().top.position(t);
  e.top_velocity = tether_->params().top.velocity(t);
  e.bottom = position + r * tether_attachment_;
  e.bottom_velocity = r * (nu.head<3>() + Vector3d(nu.tail<3>()).cross(tether_attachment_));
  return e;
}

TetherEnds PlantSimulator::tether_ends() const {
  return tether_ends(time_, position_, attitude_, nu_);
}

Vector6d PlantSimulator::tether_wrench(const Vector3d& force_ned,
                                       const Eigen::Quaterniond& attitude) const {
  const Vector3d f = attitude.normalized().toRotationMatrix().transpose() * force_ned;
  Vector6d w;
  w.head<3>() = f;
  w.tail<3>() = tether_attachment_.cross(f);
  return w;
}

// One RK4 step of the vehicle and the cable together (header).
void PlantSimulator::step_with_tether(const PlantInputs& inputs, double h,
                                      const ThrustVector& start, const ThrustVector& middle) {
  const double t0 = time_;
  if (t0 + 1e-12 >= next_tether_water_time_) {
    tether_->update_water(inputs.current_ned, inputs.waves.get(), t0);
    next_tether_water_time_ = t0 + 1.0 / tether_->params().water_update_hz;
  }
  auto stage = [&](int s, double t, const Vector3d& p, const Eigen::Quaterniond& q,
                   const Vector6d& nu, const ThrustVector& thrust) {
    const Vector3d force = tether_->stage(s, h, tether_ends(t, p, q, nu));
    if (s == 3) last_tether_force_ = force;
    const Vector6d wrench = tether_wrench(force, q);
    return derivative(p, q, nu, thrust, inputs, stage_waves(inputs, p, t, s == 0), &wrench);
  };
  const Derivative k1 = stage(0, t0, position_, attitude_, nu_, start);
  const Vector3d p2 = position_ + 0.5 * h * k1.position;
  const Eigen::Quaterniond q2 = advance(attitude_, k1.attitude, 0.5 * h);
  const Derivative k2 = stage(1, t0 + 0.5 * h, p2, q2, nu_ + 0.5 * h * k1.nu, middle);
  const Vector3d p3 = position_ + 0.5 * h * k2.position;
  const Eigen::Quaterniond q3 = advance(attitude_, k2.attitude, 0.5 * h);
  const Derivative k3 = stage(2, t0 + 0.5 * h, p3, q3, nu_ + 0.5 * h * k2.nu, middle);
  const Vector3d p4 = position_ + h * k3.position;
  const Eigen::Quaterniond q4 = advance(attitude_, k3.attitude, h);
  const Derivative k4 = stage(3, t0 + h, p4, q4, nu_ + h * k3.nu, thrust_output_);

  const double w = h / 6.0;
  position_ += w * (k1.position + 2.0 * k2.position + 2.0 * k3.position + k4.position);
  attitude_.coeffs() += w * (k1.attitude + 2.0 * k2.attitude + 2.0 * k3.attitude + k4.attitude);
  attitude_.normalize();
  nu_ += w * (k1.nu + 2.0 * k2.nu + 2.0 * k3.nu + k4.nu);
  time_ += h;
  tether_->finish(h, tether_ends());

  thrust_ = inputs.thruster_efficiency.cwiseProduct(thrust_output_);
  // ν̇ at the step's end with the last stage's pull (a full evaluation more would cost a quarter
  // of the cable's work again for a figure that is only reported).
  const Vector6d wrench = tether_wrench(last_tether_force_, attitude_);
  nu_dot_ = derivative(position_, attitude_, nu_, thrust_output_, inputs,
                       stage_waves(inputs, position_, time_, true), &wrench)
                .nu;
}

Vector6d PlantSimulator::eta() const {
  Vector6d eta;
  eta.head<3>() = position_;
  eta.tail<3>() = euler_from_quaternion(attitude_);
  return eta;
}

PlantSnapshot PlantSimulator::snapshot() const {
  PlantSnapshot s{time_, position_, attitude_, nu_, thrust_output_, thrust_, {}, {}};
  if (tether_) {
    s.tether_positions = tether_->positions();
    s.tether_velocities = tether_->velocities();
  }
  return s;
}

void PlantSimulator::restore(const PlantSnapshot& state) {
  const bool finite = std::isfinite(state.time) && state.position.allFinite() &&
                      state.attitude.coeffs().allFinite() && state.nu.allFinite() &&
                      state.thrust_output.allFinite() && state.thrust.allFinite();
  if (!finite || state.time < 0.0 || std::abs(state.attitude.norm() - 1.0) > 1e-6) {
    throw std::invalid_argument(
        "PlantSimulator: a restored state must be finite, at t >= 0, with a unit quaternion");
  }
  if (state.thrust_output.size() != thruster_count() || state.thrust.size() != thruster_count()) {
    throw std::invalid_argument("PlantSimulator: a restored state must have " +
                                std::to_string(thruster_count()) + " thrusters");
  }
  if (state.tether_positions.size() != state.tether_velocities.size()) {
    throw std::invalid_argument(
        "PlantSimulator: a restored tether needs a velocity for each node's position");
  }
  for (std::size_t i = 0; i < state.tether_positions.size(); ++i) {
    if (!state.tether_positions[i].allFinite() || !state.tether_velocities[i].allFinite()) {
      throw std::invalid_argument("PlantSimulator: a restored tether node must be finite");
    }
  }
  time_ = state.time;
  position_ = state.position;
  attitude_ = state.attitude.normalized();
  nu_ = state.nu;
  thrust_output_ = state.thrust_output;
  for (int i = 0; i < thruster_count(); ++i) thrusters_[i].reset(thrust_output_[i]);
  thrust_ = state.thrust;
  if (tether_) {
    tether_restored_ =
        state.tether_positions.size() == static_cast<std::size_t>(tether_->node_count());
    if (tether_restored_) {
      tether_->mutable_positions() = state.tether_positions;
      tether_->mutable_velocities() = state.tether_velocities;
    } else {
      const TetherEnds ends = tether_ends();
      tether_->lay_straight(ends.top, ends.bottom);
    }
    next_tether_water_time_ = time_;  // the nodes' water, asked again at the next step
  }
  nu_dot_ = derivative(position_, attitude_, nu_, thrust_output_,
                       PlantInputs::idle(thruster_count()), nullptr)
                .nu;
}

Vector6d PlantSimulator::thrust_wrench() const {
  return configuration_ * thrust_;
}

SeabedContactReport PlantSimulator::seabed_report() const {
  if (!contact_) return {};
  return contact_->report(position_, attitude_.toRotationMatrix(), nu_);
}

}  // namespace rovsim
