#include "tether/tether_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rovsim {
namespace {

constexpr double kPi = 3.14159265358979323846;
const Vector3d kDown(0.0, 0.0, 1.0);

}  // namespace

TetherModel::TetherModel(const TetherParams& params, double density, double gravity)
    : params_(params), rho_(density), g_(gravity) {
  if (params.segments < 2 || !(params.length_m > 0.0) || !std::isfinite(params.length_m)) {
    throw std::invalid_argument("TetherModel: needs a length > 0 and at least 2 segments");
  }
  l0_ = params.segment_length_m();
  node_mass_ = params.mass_per_m_kg * l0_;
  node_volume_ = kPi * params.diameter_m * params.diameter_m / 4.0 * l0_;
  normal_added_mass_ = params.normal_added_mass_coefficient * rho_ * node_volume_;
  const std::size_t n = static_cast<std::size_t>(params.segments) + 1;
  x_.assign(n, Vector3d::Zero());
  v_.assign(n, Vector3d::Zero());
  water_u_.assign(n, Vector3d::Zero());
  water_a_.assign(n, Vector3d::Zero());
  surface_z_.assign(n, 0.0);
  xs_ = x_;
  vs_ = v_;
  for (int s = 0; s < 4; ++s) {
    kx_[s] = x_;
    kv_[s] = v_;
  }
}

void TetherModel::lay_straight(const Vector3d& top, const Vector3d& bottom) {
  const int n = params_.segments;
  for (int i = 0; i <= n; ++i) {
    x_[i] = top + (bottom - top) * (static_cast<double>(i) / n);
    v_[i].setZero();
  }
}

void TetherModel::update_water(const Vector3d& current, const WaveField* waves, double t) {
  const bool calm = waves == nullptr || waves->calm();
  for (std::size_t i = 0; i < x_.size(); ++i) {
    water_u_[i] = current;
    water_a_[i].setZero();
    surface_z_[i] = 0.0;
    if (calm) continue;
    const WaveKinematics k = waves->at(x_[i], t);
    water_u_[i] += k.velocity_ned;
    water_a_[i] = k.acceleration_ned;
    surface_z_[i] = -k.elevation_m;
  }
}

double TetherModel::segment_tension(const std::vector<Vector3d>& x, const std::vector<Vector3d>& v,
                                    int j, Vector3d& e) const {
  const Vector3d d = x[j + 1] - x[j];
  const double l = d.norm();
  if (!(l > 0.0)) {
    e.setZero();
    return 0.0;
  }
  e = d / l;
  const double strain = l / l0_ - 1.0;
  if (strain <= 0.0) return 0.0;
  const double rate = e.dot(v[j + 1] - v[j]) / l0_;
  return std::max(0.0, params_.axial_stiffness_n * strain + params_.internal_damping_n_s * rate);
}

double TetherModel::submerged(const Vector3d& p, int i) const {
  const double depth = p[2] - surface_z_[i];  // below the surface: > 0
  return std::clamp(0.5 + depth / params_.diameter_m, 0.0, 1.0);
}

Vector3d TetherModel::drag(int i, const Vector3d& t, const Vector3d& velocity, double share) const {
  const Vector3d u = water_u_[i] - velocity;
  const Vector3d ut = u.dot(t) * t;
  const Vector3d un = u - ut;
  return share * 0.5 * rho_ * params_.diameter_m * l0_ *
         (params_.normal_drag_coefficient * un.norm() * un +
          kPi * params_.tangential_drag_coefficient * ut.norm() * ut);
}

Vector3d TetherModel::seabed_force(const Vector3d& x, const Vector3d& v) const {
  const double h = seabed_->depth(x[0], x[1]);
  if (x[2] <= h) return Vector3d::Zero();
  const Vector3d gradient = seabed_->gradient(x[0], x[1]);
  const Vector3d n = seabed_->normal(x[0], x[1]);
  const TetherSeabedContact& c = params_.seabed_contact;
  const double depth = (x[2] - h) / std::sqrt(1.0 + gradient.squaredNorm());
  const double vn = v.dot(n);
  const double normal = std::max(0.0, l0_ * (c.stiffness_n_m2 * depth - c.damping_n_s_m2 * vn));
  const Vector3d vt = v - vn * n;
  const double speed = vt.norm();
  return normal * n - c.friction_coefficient * normal * vt / std::max(speed, c.stiction_speed_m_s);
}

Vector3d TetherModel::accelerations(std::vector<Vector3d>& x, std::vector<Vector3d>& v,
                                    const TetherEnds& ends, std::vector<Vector3d>& a) const {
  const int n = params_.segments;
  x[0] = ends.top;
  v[0] = ends.top_velocity;
  x[n] = ends.bottom;
  v[n] = ends.bottom_velocity;
  Vector3d e_previous;
  double t_previous = segment_tension(x, v, 0, e_previous);
  const double weight_in_air = params_.mass_per_m_kg * g_ * l0_;
  const double weight_in_water = params_.weight_in_water_n_per_m * l0_;
  for (int i = 1; i < n; ++i) {
    Vector3d e;
    const double tension = segment_tension(x, v, i, e);
    Vector3d force = tension * e - t_previous * e_previous;
    Vector3d tangent = x[i + 1] - x[i - 1];
    const double length = tangent.norm();
    tangent = length > 0.0 ? Vector3d(tangent / length) : e;
    const double f = submerged(x[i], i);
    force += (weight_in_air - f * (weight_in_air - weight_in_water)) * kDown;
    if (f > 0.0) {
      force += drag(i, tangent, v[i], f);
      const Vector3d& aw = water_a_[i];
      const Vector3d awn = aw - aw.dot(tangent) * tangent;
      force += f * (rho_ * node_volume_ * aw + normal_added_mass_ * awn);
    }
    if (seabed_) force += seabed_force(x[i], v[i]);
    const double along = force.dot(tangent);
    a[i] = along * tangent / node_mass_ +
           (force - along * tangent) / (node_mass_ + f * normal_added_mass_);
    e_previous = e;
    t_previous = tension;
  }
  a[0].setZero();
  a[n].setZero();
  // The vehicle: the last segment's pull and its node's half segment.
  const double f = submerged(x[n], n);
  Vector3d on_vehicle = -t_previous * e_previous +
                        0.5 * (weight_in_air - f * (weight_in_air - weight_in_water)) * kDown;
  if (f > 0.0) on_vehicle += drag(n, e_previous, v[n], 0.5 * f);
  return on_vehicle;
}

Vector3d TetherModel::stage(int s, double h, const TetherEnds& ends) {
  static constexpr double kFraction[4] = {0.0, 0.5, 0.5, 1.0};
  const std::size_t n = x_.size();
  if (s == 0) {
    for (std::size_t i = 0; i < n; ++i) {
      xs_[i] = x_[i];
      vs_[i] = v_[i];
    }
  } else {
    const double c = kFraction[s] * h;
    for (std::size_t i = 0; i < n; ++i) {
      xs_[i] = x_[i] + c * kx_[s - 1][i];
      vs_[i] = v_[i] + c * kv_[s - 1][i];
    }
  }
  const Vector3d force = accelerations(xs_, vs_, ends, kv_[s]);
  for (std::size_t i = 0; i < n; ++i) kx_[s][i] = vs_[i];
  return force;
}

void TetherModel::finish(double h, const TetherEnds& end_of_step) {
  const double w = h / 6.0;
  const std::size_t n = x_.size();
  for (std::size_t i = 1; i + 1 < n; ++i) {
    x_[i] += w * (kx_[0][i] + 2.0 * kx_[1][i] + 2.0 * kx_[2][i] + kx_[3][i]);
    v_[i] += w * (kv_[0][i] + 2.0 * kv_[1][i] + 2.0 * kv_[2][i] + kv_[3][i]);
  }
  x_[0] = end_of_step.top;
  v_[0] = end_of_step.top_velocity;
  x_[n - 1] = end_of_step.bottom;
  v_[n - 1] = end_of_step.bottom_velocity;
}

TetherModel::Measurement TetherModel::measure(const TetherEnds& ends) const {
  std::vector<Vector3d> x = x_, v = v_, a(x_.size());
  Measurement m;
  m.vehicle_force = accelerations(x, v, ends, a);
  Vector3d e;
  const int n = params_.segments;
  for (int j = 0; j < n; ++j) {
    const double t = segment_tension(x, v, j, e);
    m.max_tension_n = std::max(m.max_tension_n, t);
    if (j == 0) {
      // The top carries its node's half segment too, as the vehicle does.
      const double f = submerged(x[0], 0);
      const double weight_in_air = params_.mass_per_m_kg * g_ * l0_;
      m.top_force =
          t * e +
          0.5 * (weight_in_air - f * (weight_in_air - params_.weight_in_water_n_per_m * l0_)) *
              kDown;
      if (f > 0.0) m.top_force += drag(0, e, v[0], 0.5 * f);
    }
  }
  m.top_tension_n = m.top_force.norm();
  m.bottom_tension_n = m.vehicle_force.norm();
  return m;
}

Vector3d TetherModel::node_drag(int i) const {
  const int n = params_.segments;
  Vector3d tangent;
  double share = 1.0;
  if (i == 0) {
    tangent = x_[1] - x_[0];
    share = 0.5;
  } else if (i == n) {
    tangent = x_[n] - x_[n - 1];
    share = 0.5;
  } else {
    tangent = x_[i + 1] - x_[i - 1];
  }
  const double length = tangent.norm();
  if (length > 0.0) tangent /= length;
  return drag(i, tangent, v_[i], share * submerged(x_[i], i));
}

double TetherModel::energy() const {
  double e = 0.0;
  const int n = params_.segments;
  for (int i = 1; i < n; ++i) {
    e += 0.5 * node_mass_ * v_[i].squaredNorm();
    e -= params_.weight_in_water_n_per_m * l0_ * x_[i][2];
  }
  // The ends' half segments, whose weight acts on the top and the vehicle.
  e -= 0.5 * params_.weight_in_water_n_per_m * l0_ * (x_[0][2] + x_[n][2]);
  for (int j = 0; j < n; ++j) {
    const double strain = (x_[j + 1] - x_[j]).norm() / l0_ - 1.0;
    if (strain > 0.0) e += 0.5 * params_.axial_stiffness_n * l0_ * strain * strain;
  }
  return e;
}

namespace {

// |λ| of m ẍ + c ẋ + k x = 0 at its fastest: √(k/m) while under-damped, the faster real root
// (c + √(c² − 4 m k)) / 2m when over-damped (no division by √(k/m), which may be 0).
double fastest_root(double m, double c, double k) {
  const double discriminant = c * c - 4.0 * m * k;
  if (discriminant <= 0.0) return std::sqrt(k / m);
  return (c + std::sqrt(discriminant)) / (2.0 * m);
}

}  // namespace

double TetherModel::stiffest_rate() const {
  // The highest axial mode (neighbours in opposition): m l₀ ẍ + (4 C / l₀) ẋ + (4 EA / l₀) x = 0.
  double rate = fastest_root(params_.mass_per_m_kg * l0_, 4.0 * params_.internal_damping_n_s / l0_,
                             4.0 * params_.axial_stiffness_n / l0_);
  if (seabed_) {  // a node on the bottom: m ẍ + c ẋ + k x = 0 per metre
    const TetherSeabedContact& c = params_.seabed_contact;
    rate = std::max(rate, fastest_root(params_.mass_per_m_kg, c.damping_n_s_m2, c.stiffness_n_m2));
  }
  return rate;
}

}  // namespace rovsim
