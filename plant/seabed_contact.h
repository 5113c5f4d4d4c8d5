// The hull meeting the seabed (seabed/seabed.h): a penalty contact at each of the hull's contact
// points (the vehicle file's contact_points, or the corners of its size_m box), with the
// constants of seabed.yaml's contact section (seabed/seabed_file.h). Stateless: the wrench is a
// function of the pose and velocity, so RK4 evaluates it in each stage like the hydrodynamics.
//
// At a point r (body) the NED position is p = η₁ + R r, its velocity over ground
// v = R (ν₁ + ν₂ × r). With h the seabed's depth and n its unit normal (into the water) at
// (p_x, p_y):
//   penetration  δ = (p_z − h) / √(1 + |∇h|²)   (along the normal to the tangent plane; > 0 in
//                the seabed)
//   normal       F_n = max(0, k δ + c δ̇),  δ̇ = −v·n       (a spring-damper that only pushes)
//   friction     v_t = v − (v·n) n,  F_t = −μ F_n v_t / max(|v_t|, v_s) − c_t v_t
//                (Coulomb, regularised below the stiction speed v_s so that it is continuous,
//                plus viscous friction along the surface)
//   force        F = F_n n + F_t (NED), on the body f = Rᵀ F, moment r × f.
// Nothing allocates after construction.
#pragma once

#include <vector>

#include "common/types.h"
#include "seabed/seabed.h"
#include "seabed/seabed_file.h"
#include "vehicle/vehicle_model.h"

namespace rovsim {

// What the contact did at one pose, for rovsim/seabed_contact.
struct SeabedContactReport {
  int points_in_contact = 0;
  double normal_force_n = 0.0;              // [N] Σ F_n
  Vector3d force_ned = Vector3d::Zero();    // [N] Σ F (NED)
  Vector6d wrench_body = Vector6d::Zero();  // [N, N·m] about the body origin, body axes
  double max_penetration_m = 0.0;           // [m] deepest δ (0: none in the seabed)
  double lowest_clearance_m = 0.0;          // [m] min over the points of h − p_z (< 0: below)
  double seabed_depth_m = 0.0;              // [m] h below the body origin
  double altitude_m = 0.0;                  // [m] h − z of the body origin (true)
};

// The fastest rate [1/s] the contact adds to the vehicle's translation, for the stability bound
// of explicit RK4 (rate x step below about 2.5): every one of the `points` touching at once,
// on the vehicle's lightest translation (m − the least added mass):
//   max(√(n k / m), n c / m, (μ |W − B| / v_s + n c_t) / m)
// the spring's frequency, the damper's and the friction's regularised slope (the resting load
// |W − B| on the Coulomb term). Rotational modes are not in it (their lever arms depend on the
// pose); docs/seabed.md.
double contact_stiffest_rate(const SeabedContactParams& params, int points,
                             const VehicleParams& vehicle);

class SeabedContact {
 public:
  // `points_body` [m] body axes, from the body origin. Throws std::invalid_argument if empty.
  SeabedContact(const Seabed& seabed, const SeabedContactParams& params,
                std::vector<Vector3d> points_body);

  // The seabed's wrench on the hull [N, N·m] (body axes, about the body origin); zero when no
  // point is in the seabed.
  Vector6d wrench(const Vector3d& position, const Matrix3d& rotation, const Vector6d& nu) const;
  // Adds each touching point's share to `tau` (and nothing, not even a zero, when none touches:
  // a run that never reaches the seabed keeps its bits). Returns whether a point touched.
  bool add_wrench(const Vector3d& position, const Matrix3d& rotation, const Vector6d& nu,
                  Vector6d& tau) const;
  SeabedContactReport report(const Vector3d& position, const Matrix3d& rotation,
                             const Vector6d& nu) const;

  const Seabed& seabed() const { return seabed_; }
  const std::vector<Vector3d>& points() const { return points_; }

 private:
  Seabed seabed_;
  SeabedContactParams params_;
  std::vector<Vector3d> points_;
};

}  // namespace rovsim
