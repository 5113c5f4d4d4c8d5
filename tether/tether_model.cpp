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
  inverse_l0_ = 1.0 / l0_;
  inverse_node_mass_ = 1.0 / node_mass_;
  inverse_diameter_ = 1.0 / params.diameter_m;
  drag_scale_ = 0.5 * rho_ * params.diameter_m * l0_;
  tangential_drag_ = kPi * params.tangential_drag_coefficient;
  displaced_mass_ = rho_ * node_volume_;
  weight_in_air_ = params.mass_per_m_kg * g_ * l0_;
  weight_in_water_ = params.weight_in_water_n_per_m * l0_;
  const std::size_t n = static_cast<std::size_t>(params.segments) + 1;
  x_.assign(n, Vector3d::Zero());
  v_.assign(n, Vector3d::Zero());
  water_u_.resize(n);
  water_a_.resize(n);
  surface_z_.assign(n, 0.0);
  xs_.resize(n);
  for (int s = 0; s < 4; ++s) {
    kx_[s].resize(n);
    kv_[s].resize(n);
  }
  work_.resize(n);
  wave_anchors_.resize(n);
  measure_x_.resize(n);
  measure_v_.resize(n);
  measure_a_.resize(n);
  measure_work_.resize(n);
}

void TetherModel::Work::resize(std::size_t nodes) {
  e.resize(nodes);
  tension.assign(nodes, 0.0);
  force.resize(nodes);
  tangent.resize(nodes);
  submerged.assign(nodes, 0.0);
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
  if (!calm) waves->clock(t, wave_clock_);
  for (std::size_t i = 0; i < x_.size(); ++i) {
    Vector3d u = current;
    Vector3d a = Vector3d::Zero();
    surface_z_[i] = 0.0;
    if (!calm) {
      const WaveKinematics k = waves->at(x_[i], wave_clock_, wave_anchors_[i]);
      u += k.velocity_ned;
      a = k.acceleration_ned;
      surface_z_[i] = -k.elevation_m;
    }
    for (int k = 0; k < 3; ++k) {
      water_u_.c[k][i] = u[k];
      water_a_.c[k][i] = a[k];
    }
  }
}

double TetherModel::submerged(const Vector3d& p, int i) const {
  const double depth = p[2] - surface_z_[i];  // below the surface: > 0
  return std::clamp(0.5 + depth * inverse_diameter_, 0.0, 1.0);
}

// (|u_t| = |u·t|: t is a unit vector.)
Vector3d TetherModel::drag(int i, const Vector3d& t, const Vector3d& velocity, double share) const {
  const Vector3d water(water_u_.c[0][i], water_u_.c[1][i], water_u_.c[2][i]);
  const Vector3d u = water - velocity;
  const double along = u.dot(t);
  const Vector3d ut = along * t;
  const Vector3d un = u - ut;
  return share * drag_scale_ *
         (params_.normal_drag_coefficient * un.norm() * un +
          tangential_drag_ * std::abs(along) * ut);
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

void TetherModel::add_seabed_forces(const Coordinates& x, const Coordinates& v, Work& w) const {
  const int n = params_.segments;
  for (int i = 1; i < n; ++i) {
    const Vector3d f = seabed_force(Vector3d(x.c[0][i], x.c[1][i], x.c[2][i]),
                                    Vector3d(v.c[0][i], v.c[1][i], v.c[2][i]));
    for (int k = 0; k < 3; ++k) w.force.c[k][i] += f[k];
  }
}

// Three passes over plain arrays (each loop vectorises): the segments' tensions, the interior
// nodes' forces (seabed contact added apart: it asks the seabed's grid), their accelerations.
Vector3d TetherModel::accelerations(Coordinates& xc, Coordinates& vc, const TetherEnds& ends,
                                    Coordinates& ac, Work& w) const {
  const int n = params_.segments;
  for (int k = 0; k < 3; ++k) {
    xc.c[k][0] = ends.top[k];
    vc.c[k][0] = ends.top_velocity[k];
    xc.c[k][n] = ends.bottom[k];
    vc.c[k][n] = ends.bottom_velocity[k];
  }
  const double* x = xc.c[0].data();
  const double* y = xc.c[1].data();
  const double* z = xc.c[2].data();
  const double* vx = vc.c[0].data();
  const double* vy = vc.c[1].data();
  const double* vz = vc.c[2].data();
  double* ex = w.e.c[0].data();
  double* ey = w.e.c[1].data();
  double* ez = w.e.c[2].data();
  double* tension = w.tension.data();
  const double ea = params_.axial_stiffness_n;
  const double damping = params_.internal_damping_n_s;
  const double inverse_l0 = inverse_l0_;
  // Segment j (nodes j, j + 1): e_j and T_j (0 when slack, or of no length).
#pragma GCC ivdep  // (separate arrays: no iteration writes what another reads)
  for (int j = 0; j < n; ++j) {
    const double dx = x[j + 1] - x[j];
    const double dy = y[j + 1] - y[j];
    const double dz = z[j + 1] - z[j];
    const double l = std::sqrt(dx * dx + dy * dy + dz * dz);
    const bool has_length = l > 0.0;
    const double inverse = 1.0 / l;
    const double ux = has_length ? dx * inverse : 0.0;
    const double uy = has_length ? dy * inverse : 0.0;
    const double uz = has_length ? dz * inverse : 0.0;
    const double strain = l * inverse_l0 - 1.0;
    const double rate =
        (ux * (vx[j + 1] - vx[j]) + uy * (vy[j + 1] - vy[j]) + uz * (vz[j + 1] - vz[j])) *
        inverse_l0;
    const double taut = std::max(0.0, ea * strain + damping * rate);
    ex[j] = ux;
    ey[j] = uy;
    ez[j] = uz;
    tension[j] = has_length && strain > 0.0 ? taut : 0.0;
  }
  const double* wux = water_u_.c[0].data();
  const double* wuy = water_u_.c[1].data();
  const double* wuz = water_u_.c[2].data();
  const double* wax = water_a_.c[0].data();
  const double* way = water_a_.c[1].data();
  const double* waz = water_a_.c[2].data();
  const double* surface = surface_z_.data();
  double* fx = w.force.c[0].data();
  double* fy = w.force.c[1].data();
  double* fz = w.force.c[2].data();
  double* tx = w.tangent.c[0].data();
  double* ty = w.tangent.c[1].data();
  double* tz = w.tangent.c[2].data();
  double* submerged_share = w.submerged.data();
  const double inverse_diameter = inverse_diameter_;
  const double weight_in_air = weight_in_air_;
  const double weight_loss = weight_in_air_ - weight_in_water_;
  const double drag_scale = drag_scale_;
  const double normal_drag = params_.normal_drag_coefficient;
  const double tangential_drag = tangential_drag_;
  const double displaced = displaced_mass_;
  const double added = normal_added_mass_;
  // Interior node i: the pull of its two segments, its weight, drag and the waves' inertia.
#pragma GCC ivdep  // (separate arrays: no iteration writes what another reads)
  for (int i = 1; i < n; ++i) {
    double gx = tension[i] * ex[i] - tension[i - 1] * ex[i - 1];
    double gy = tension[i] * ey[i] - tension[i - 1] * ey[i - 1];
    double gz = tension[i] * ez[i] - tension[i - 1] * ez[i - 1];
    const double cx = x[i + 1] - x[i - 1];
    const double cy = y[i + 1] - y[i - 1];
    const double cz = z[i + 1] - z[i - 1];
    const double length = std::sqrt(cx * cx + cy * cy + cz * cz);
    const bool has_length = length > 0.0;
    const double inverse = 1.0 / length;
    const double sx = has_length ? cx * inverse : ex[i];
    const double sy = has_length ? cy * inverse : ey[i];
    const double sz = has_length ? cz * inverse : ez[i];
    const double f = std::clamp(0.5 + (z[i] - surface[i]) * inverse_diameter, 0.0, 1.0);
    gz += weight_in_air - f * weight_loss;
    // Drag (zero above the surface, f = 0).
    const double ux = wux[i] - vx[i];
    const double uy = wuy[i] - vy[i];
    const double uz = wuz[i] - vz[i];
    const double along = ux * sx + uy * sy + uz * sz;
    const double utx = along * sx;
    const double uty = along * sy;
    const double utz = along * sz;
    const double unx = ux - utx;
    const double uny = uy - uty;
    const double unz = uz - utz;
    const double normal_speed = std::sqrt(unx * unx + uny * uny + unz * unz);
    const double normal = normal_drag * normal_speed;
    const double tangential = tangential_drag * std::abs(along);
    const double share = f * drag_scale;
    gx += share * (normal * unx + tangential * utx);
    gy += share * (normal * uny + tangential * uty);
    gz += share * (normal * unz + tangential * utz);
    // Froude–Krylov and the normal added mass of the waves' acceleration.
    const double a_along = wax[i] * sx + way[i] * sy + waz[i] * sz;
    gx += f * (displaced * wax[i] + added * (wax[i] - a_along * sx));
    gy += f * (displaced * way[i] + added * (way[i] - a_along * sy));
    gz += f * (displaced * waz[i] + added * (waz[i] - a_along * sz));
    fx[i] = gx;
    fy[i] = gy;
    fz[i] = gz;
    tx[i] = sx;
    ty[i] = sy;
    tz[i] = sz;
    submerged_share[i] = f;
  }
  if (seabed_) add_seabed_forces(xc, vc, w);
  double* ax = ac.c[0].data();
  double* ay = ac.c[1].data();
  double* az = ac.c[2].data();
  const double inverse_mass = inverse_node_mass_;
  const double mass = node_mass_;
#pragma GCC ivdep  // (separate arrays: no iteration writes what another reads)
  for (int i = 1; i < n; ++i) {
    // (m l₀ I + C_an ρ V f (I − t tᵀ))⁻¹ F: along t by the mass, across it with the added mass.
    const double along = fx[i] * tx[i] + fy[i] * ty[i] + fz[i] * tz[i];
    const double inverse_across = 1.0 / (mass + submerged_share[i] * added);
    ax[i] = along * tx[i] * inverse_mass + (fx[i] - along * tx[i]) * inverse_across;
    ay[i] = along * ty[i] * inverse_mass + (fy[i] - along * ty[i]) * inverse_across;
    az[i] = along * tz[i] * inverse_mass + (fz[i] - along * tz[i]) * inverse_across;
  }
  for (int k = 0; k < 3; ++k) {
    ac.c[k][0] = 0.0;
    ac.c[k][n] = 0.0;
  }
  // The vehicle: the last segment's pull and its node's half segment.
  const Vector3d last(ex[n - 1], ey[n - 1], ez[n - 1]);
  const double f = submerged(ends.bottom, n);
  Vector3d on_vehicle = -tension[n - 1] * last + 0.5 * (weight_in_air - f * weight_loss) * kDown;
  if (f > 0.0) on_vehicle += drag(n, last, ends.bottom_velocity, 0.5 * f);
  return on_vehicle;
}

Vector3d TetherModel::stage(int s, double h, const TetherEnds& ends) {
  static constexpr double kFraction[4] = {0.0, 0.5, 0.5, 1.0};
  const std::size_t n = x_.size();
  Coordinates& v = kx_[s];  // stage s's velocities are its position slope
  if (s == 0) {
    for (int k = 0; k < 3; ++k) {
      for (std::size_t i = 0; i < n; ++i) {
        xs_.c[k][i] = x_[i][k];
        v.c[k][i] = v_[i][k];
      }
    }
  } else {
    const double c = kFraction[s] * h;
    for (int k = 0; k < 3; ++k) {
      const double* dx = kx_[s - 1].c[k].data();
      const double* dv = kv_[s - 1].c[k].data();
      for (std::size_t i = 0; i < n; ++i) {
        xs_.c[k][i] = x_[i][k] + c * dx[i];
        v.c[k][i] = v_[i][k] + c * dv[i];
      }
    }
  }
  return accelerations(xs_, v, ends, kv_[s], work_);
}

void TetherModel::finish(double h, const TetherEnds& end_of_step) {
  const double w = h / 6.0;
  const std::size_t n = x_.size();
  for (int k = 0; k < 3; ++k) {
    const double *x1 = kx_[0].c[k].data(), *x2 = kx_[1].c[k].data();
    const double *x3 = kx_[2].c[k].data(), *x4 = kx_[3].c[k].data();
    const double *v1 = kv_[0].c[k].data(), *v2 = kv_[1].c[k].data();
    const double *v3 = kv_[2].c[k].data(), *v4 = kv_[3].c[k].data();
    for (std::size_t i = 1; i + 1 < n; ++i) {
      x_[i][k] += w * (x1[i] + 2.0 * x2[i] + 2.0 * x3[i] + x4[i]);
      v_[i][k] += w * (v1[i] + 2.0 * v2[i] + 2.0 * v3[i] + v4[i]);
    }
  }
  x_[0] = end_of_step.top;
  v_[0] = end_of_step.top_velocity;
  x_[n - 1] = end_of_step.bottom;
  v_[n - 1] = end_of_step.bottom_velocity;
}

TetherModel::Measurement TetherModel::measure(const TetherEnds& ends) const {
  const std::size_t nodes = x_.size();
  Coordinates& x = measure_x_;
  Coordinates& v = measure_v_;
  for (int k = 0; k < 3; ++k) {
    for (std::size_t i = 0; i < nodes; ++i) {
      x.c[k][i] = x_[i][k];
      v.c[k][i] = v_[i][k];
    }
  }
  Coordinates& a = measure_a_;
  Work& w = measure_work_;
  Measurement m;
  m.vehicle_force = accelerations(x, v, ends, a, w);
  const int n = params_.segments;
  for (int j = 0; j < n; ++j) m.max_tension_n = std::max(m.max_tension_n, w.tension[j]);
  // The top carries its node's half segment too, as the vehicle does.
  const Vector3d e(w.e.c[0][0], w.e.c[1][0], w.e.c[2][0]);
  const double f = submerged(ends.top, 0);
  m.top_force =
      w.tension[0] * e + 0.5 * (weight_in_air_ - f * (weight_in_air_ - weight_in_water_)) * kDown;
  if (f > 0.0) m.top_force += drag(0, e, ends.top_velocity, 0.5 * f);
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
