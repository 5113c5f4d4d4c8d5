#include "foxglove/scene.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <nlohmann/json.hpp>

#include "common/frames.h"
#include "foxglove/scene_json.h"

namespace rovsim::foxglove {

using nlohmann::json;

namespace {

// q_x(π): the 180° turn about x that takes NED to the viewer's world and FRD to FLU.
const Eigen::Quaterniond& x_turn() {
  static const Eigen::Quaterniond q(Eigen::AngleAxisd(M_PI, Vector3d::UnitX()));
  return q;
}

// A LINE_STRIP (type 0) through `points` (NED), in world.
json line_json(const std::deque<Vector3d>& points, const json& color, double thickness) {
  json list = json::array();
  for (const Vector3d& p : points) list.push_back(vector_json(world_from_ned(p)));
  return {{"type", 0},
          {"pose", pose_json(Vector3d::Zero(), Eigen::Quaterniond::Identity())},
          {"thickness", thickness},
          {"scale_invariant", true},
          {"points", list},
          {"color", color},
          {"colors", json::array()},
          {"indices", json::array()}};
}

}  // namespace

Vector3d world_from_ned(const Vector3d& ned) {
  return Vector3d(ned.x(), -ned.y(), -ned.z());
}
Vector3d flu_from_frd(const Vector3d& frd) {
  return Vector3d(frd.x(), -frd.y(), -frd.z());
}

Eigen::Quaterniond world_orientation(const Vector3d& euler) {
  return (x_turn() * quaternion_from_euler(euler) * x_turn()).normalized();
}

FoxgloveTime foxglove_time(double t) {
  const double clamped = std::max(0.0, t);
  const auto ns = static_cast<std::uint64_t>(std::llround(clamped * 1e9));
  return {static_cast<std::uint32_t>(ns / 1000000000ull),
          static_cast<std::uint32_t>(ns % 1000000000ull)};
}

void PathTrace::add(const Vector3d& point) {
  if (!point.allFinite()) return;
  if (!points_.empty() && (point - points_.back()).norm() < spacing_m_) return;
  points_.push_back(point);
  while (points_.size() > capacity_) points_.pop_front();
}

VehicleScene::VehicleScene(std::string frame_prefix, const Vector3d& size, ThrusterLayout layout,
                           const SceneSettings& settings)
    : prefix_(std::move(frame_prefix)),
      base_frame_(prefix_ + "/base_link"),
      size_(size),
      layout_(std::move(layout)),
      settings_(settings),
      thrust_(static_cast<std::size_t>(layout_.count()), 0.0),
      travelled_(settings.path_spacing_m, settings.path_points),
      reference_(settings.path_spacing_m, settings.path_points) {}

void VehicleScene::on_state(double t, const Vector6d& eta, const std::vector<double>& thrust) {
  t_ = t;
  eta_ = eta;
  for (std::size_t i = 0; i < thrust_.size(); ++i) thrust_[i] = i < thrust.size() ? thrust[i] : 0.0;
  travelled_.add(eta.head<3>());
}

void VehicleScene::on_reference(double, const Vector6d& eta_d) {
  reference_.add(eta_d.head<3>());
}

std::string VehicleScene::frame_transform_json() const {
  const json transform = {{"timestamp", time_json(t_)},
                          {"parent_frame_id", "world"},
                          {"child_frame_id", base_frame_},
                          {"translation", vector_json(world_from_ned(eta_.head<3>()))},
                          {"rotation", quaternion_json(world_orientation(eta_.tail<3>()))}};
  return transform.dump();
}

std::string VehicleScene::scene_update_json() const {
  json body = entity_json(t_, base_frame_, prefix_, true);
  body["cubes"].push_back({{"pose", pose_json(Vector3d::Zero(), Eigen::Quaterniond::Identity())},
                           {"size", vector_json(size_)},
                           {"color", color_json(0.95, 0.75, 0.1, 0.6)}});
  for (int i = 0; i < layout_.count(); ++i) {
    const Thruster& th = layout_.thrusters[static_cast<std::size_t>(i)];
    const double f = thrust_[static_cast<std::size_t>(i)];
    const double limit = f >= 0.0 ? th.max_forward_n : th.max_reverse_n;
    const double fraction = std::min(1.0, std::abs(f) / limit);
    const Vector3d along = flu_from_frd(f >= 0.0 ? th.direction : Vector3d(-th.direction));
    const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitX(), along);
    const double length = fraction * settings_.arrow_full_thrust_m;
    body["arrows"].push_back({{"pose", pose_json(flu_from_frd(th.position), q)},
                              {"shaft_length", 0.7 * length},
                              {"shaft_diameter", 0.06},
                              {"head_length", 0.3 * length},
                              {"head_diameter", 0.15},
                              {"color", color_json(0.1, 0.5, 1.0, 0.9)}});
  }
  json paths = entity_json(t_, "world", prefix_ + "/paths", false);
  paths["lines"].push_back(line_json(reference_.points(), color_json(0.2, 0.9, 0.2, 1.0), 2.0));
  paths["lines"].push_back(line_json(travelled_.points(), color_json(1.0, 0.3, 0.2, 1.0), 2.0));
  const json update = {{"deletions", json::array()}, {"entities", {body, paths}}};
  return update.dump();
}

std::string tracking_error_json(double t, const Vector6d& error) {
  const json e = {{"timestamp", time_json(t)},
                  {"sim_time", t},
                  {"x", error[0]},
                  {"y", error[1]},
                  {"z", error[2]},
                  {"roll", error[3]},
                  {"pitch", error[4]},
                  {"yaw", error[5]},
                  {"position_norm", error.head<3>().norm()}};
  return e.dump();
}

const char* tracking_error_schema() {
  return R"json({
  "title": "rovsim.TrackingError",
  "description": "Tracking error e = eta - eta_d of one vehicle (rovsim controller_status.error): NED position [m] and zyx Euler angles [rad], wrapped",
  "type": "object",
  "properties": {
    "timestamp": {"type": "object", "title": "time", "properties": {"sec": {"type": "integer", "minimum": 0}, "nsec": {"type": "integer", "minimum": 0, "maximum": 999999999}}},
    "sim_time": {"type": "number", "description": "[s] sim time"},
    "x": {"type": "number", "description": "[m] north error"},
    "y": {"type": "number", "description": "[m] east error"},
    "z": {"type": "number", "description": "[m] down error"},
    "roll": {"type": "number", "description": "[rad] roll error"},
    "pitch": {"type": "number", "description": "[rad] pitch error"},
    "yaw": {"type": "number", "description": "[rad] yaw error"},
    "position_norm": {"type": "number", "description": "[m] |(x, y, z)|"}
  },
  "required": ["timestamp", "sim_time", "x", "y", "z", "roll", "pitch", "yaw", "position_norm"]
})json";
}

}  // namespace rovsim::foxglove
