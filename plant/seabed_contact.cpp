#include "plant/seabed_contact.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace rovsim {

namespace {

struct PointContact {
  bool touching = false;
  double penetration = 0.0;           // δ [m]
  double clearance = 0.0;             // h − p_z [m]
  double normal_force = 0.0;          // F_n [N]
  Vector3d force = Vector3d::Zero();  // F [N] NED
};

PointContact at_point(const Seabed& seabed, const SeabedContactParams& k, const Vector3d& position,
                      const Matrix3d& rotation, const Vector6d& nu, const Vector3d& r) {
  PointContact c;
  const Vector3d p = position + rotation * r;
  const double h = seabed.depth(p.x(), p.y());
  c.clearance = h - p.z();
  if (c.clearance >= 0.0) return c;
  const Vector3d g = seabed.gradient(p.x(), p.y());
  const double norm = std::sqrt(1.0 + g.x() * g.x() + g.y() * g.y());
  const Vector3d n(g.x() / norm, g.y() / norm, -1.0 / norm);
  c.touching = true;
  c.penetration = -c.clearance / norm;
  const Vector3d v = rotation * (nu.head<3>() + nu.tail<3>().cross(r));
  const double rate = -v.dot(n);
  c.normal_force = std::max(0.0, k.stiffness_n_m * c.penetration + k.damping_n_s_m * rate);
  const Vector3d v_t = v - v.dot(n) * n;
  const double speed = v_t.norm();
  const Vector3d coulomb =
      -(k.friction_coefficient * c.normal_force / std::max(speed, k.stiction_speed_m_s)) * v_t;
  c.force = c.normal_force * n + coulomb - k.viscous_friction_n_s_m * v_t;
  return c;
}

}  // namespace

double contact_stiffest_rate(const SeabedContactParams& k, int points, const VehicleParams& v) {
  const double m = v.mass - v.added_mass.head<3>().maxCoeff();  // added mass ≤ 0 (Fossen)
  const double n = points;
  const double spring = std::sqrt(n * k.stiffness_n_m / m);
  const double damper = n * k.damping_n_s_m / m;
  const double friction =
      (k.friction_coefficient * std::abs(v.weight - v.buoyancy) / k.stiction_speed_m_s +
       n * k.viscous_friction_n_s_m) /
      m;
  return std::max({spring, damper, friction});
}

SeabedContact::SeabedContact(const Seabed& seabed, const SeabedContactParams& params,
                             std::vector<Vector3d> points_body)
    : seabed_(seabed), params_(params), points_(std::move(points_body)) {
  if (points_.empty()) throw std::invalid_argument("SeabedContact: no contact points");
}

bool SeabedContact::add_wrench(const Vector3d& position, const Matrix3d& rotation,
                               const Vector6d& nu, Vector6d& tau) const {
  if (!position.allFinite() || !nu.allFinite()) {
    throw std::runtime_error(
        "the vehicle's state went non-finite on the seabed: the contact's constants are beyond "
        "what the physics step integrates (a higher rates.physics_hz, or softer constants)");
  }
  bool touched = false;
  for (const Vector3d& r : points_) {
    const PointContact c = at_point(seabed_, params_, position, rotation, nu, r);
    if (!c.touching) continue;
    const Vector3d f = rotation.transpose() * c.force;
    tau.head<3>() += f;
    tau.tail<3>() += r.cross(f);
    touched = true;
  }
  return touched;
}

Vector6d SeabedContact::wrench(const Vector3d& position, const Matrix3d& rotation,
                               const Vector6d& nu) const {
  Vector6d w = Vector6d::Zero();
  add_wrench(position, rotation, nu, w);
  return w;
}

SeabedContactReport SeabedContact::report(const Vector3d& position, const Matrix3d& rotation,
                                          const Vector6d& nu) const {
  SeabedContactReport out;
  out.seabed_depth_m = seabed_.depth(position.x(), position.y());
  out.altitude_m = out.seabed_depth_m - position.z();
  bool first = true;
  for (const Vector3d& r : points_) {
    const PointContact c = at_point(seabed_, params_, position, rotation, nu, r);
    out.lowest_clearance_m = first ? c.clearance : std::min(out.lowest_clearance_m, c.clearance);
    first = false;
    if (!c.touching) continue;
    ++out.points_in_contact;
    out.normal_force_n += c.normal_force;
    out.force_ned += c.force;
    out.max_penetration_m = std::max(out.max_penetration_m, c.penetration);
  }
  out.wrench_body = wrench(position, rotation, nu);
  return out;
}

}  // namespace rovsim
