// The 3D scene and the plottable error of one vehicle, as Foxglove's well-known JSON messages
// (schemas as @foxglove/schemas ships them, foxglove/schemas/; the tests check every message
// against them):
//   foxglove.FrameTransform  world → rov<N>/base_link, from the state's pose
//   foxglove.SceneUpdate     entity rov<N>: the hull's box (vehicle.yaml size_m) and one arrow
//                            per thruster, its length ∝ the thrust the plant delivered
//                            (VehicleState.thrust / the thruster's limit that way), pointing
//                            along the thrust; entity rov<N>/paths: the reference path (η_d
//                            from controller_status) and the travelled path, in world
//   rovsim.TrackingError     e = η − η_d (controller_status.error) per axis, and |e_xyz|
// No DDS: the node converts samples to these library types and sends the text.
//
// Frames (the viewer's world is right-handed with z up; rovsim's is NED with a body frame x
// forward, y starboard, z down). Both are turned by 180° about their x axis:
//   world:  x = North, y = West, z = Up              p_world = (n, −e, −d)
//   body:   x = forward, y = port, z = up            v_flu = (x, −y, −z)
//   q_world←body = q_x(π) · q_NED←body(φ, θ, ψ) · q_x(π)
// so a vehicle heading ψ = +90° (East) points along the viewer's −y, and
// depth shows as negative z. Heading and pitch keep their meaning; the picture is not mirrored.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "common/types.h"
#include "vehicle/thruster_layout.h"

namespace rovsim::foxglove {

// NED → the viewer's world (z up); body FRD → FLU.
Vector3d world_from_ned(const Vector3d& ned);
Vector3d flu_from_frd(const Vector3d& frd);
// Orientation of the body (FLU) in the viewer's world, from zyx Euler angles φ θ ψ (NED, FRD).
Eigen::Quaterniond world_orientation(const Vector3d& euler);

struct SceneSettings {
  double path_spacing_m = 0.05;      // [m] a path point is kept when this far from the last
  std::size_t path_points = 1000;    // the longest a path grows; the oldest points go first
  double arrow_full_thrust_m = 1.0;  // [m] an arrow's length at the thruster's limit
};

// A polyline that keeps a point when it is path_spacing_m from the last kept one, at most
// `capacity` points (the oldest dropped).
class PathTrace {
 public:
  PathTrace(double spacing_m, std::size_t capacity) : spacing_m_(spacing_m), capacity_(capacity) {}
  void add(const Vector3d& point);
  const std::deque<Vector3d>& points() const { return points_; }

 private:
  double spacing_m_;
  std::size_t capacity_;
  std::deque<Vector3d> points_;
};

class VehicleScene {
 public:
  // `frame_prefix` "rov1": frames rov1/base_link; `size` [m] the hull's box (x, y, z body).
  VehicleScene(std::string frame_prefix, const Vector3d& size, ThrusterLayout layout,
               const SceneSettings& settings);

  // A state at sim time t [s]: pose η (NED, zyx Euler) and the delivered thrust per thruster [N].
  void on_state(double t, const Vector6d& eta, const std::vector<double>& thrust);
  // The controller's desired pose η_d at t.
  void on_reference(double t, const Vector6d& eta_d);

  std::string frame_transform_json() const;  // of the latest state
  std::string scene_update_json() const;     // of the latest state and the paths so far
  const std::string& base_frame() const { return base_frame_; }
  double time() const { return t_; }  // [s] of the latest state

 private:
  std::string prefix_;
  std::string base_frame_;
  Vector3d size_;
  ThrusterLayout layout_;
  SceneSettings settings_;
  double t_ = 0.0;
  Vector6d eta_ = Vector6d::Zero();
  std::vector<double> thrust_;
  PathTrace travelled_;
  PathTrace reference_;
};

// rovsim.TrackingError at t from e = η − η_d [m, rad] (NED; angles wrapped).
std::string tracking_error_json(double t, const Vector6d& error);
// Its JSON schema (schemaName "rovsim.TrackingError").
const char* tracking_error_schema();
constexpr const char* kTrackingErrorSchemaName = "rovsim.TrackingError";

// {sec, nsec} of t [s] >= 0, as the well-known schemas' time.
struct FoxgloveTime {
  std::uint32_t sec;
  std::uint32_t nsec;
};
FoxgloveTime foxglove_time(double t);

}  // namespace rovsim::foxglove
