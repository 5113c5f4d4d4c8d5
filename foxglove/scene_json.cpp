#include "foxglove/scene_json.h"

#include "foxglove/scene.h"

namespace rovsim::foxglove {

using nlohmann::json;

json time_json(double t) {
  const FoxgloveTime ft = foxglove_time(t);
  return {{"sec", ft.sec}, {"nsec", ft.nsec}};
}

json vector_json(const Vector3d& v) {
  return {{"x", v.x()}, {"y", v.y()}, {"z", v.z()}};
}

json quaternion_json(const Eigen::Quaterniond& q) {
  return {{"x", q.x()}, {"y", q.y()}, {"z", q.z()}, {"w", q.w()}};
}

json pose_json(const Vector3d& position, const Eigen::Quaterniond& q) {
  return {{"position", vector_json(position)}, {"orientation", quaternion_json(q)}};
}

json color_json(double r, double g, double b, double a) {
  return {{"r", r}, {"g", g}, {"b", b}, {"a", a}};
}

json entity_json(double t, const std::string& frame, const std::string& id, bool frame_locked) {
  return {{"timestamp", time_json(t)},
          {"frame_id", frame},
          {"id", id},
          {"lifetime", {{"sec", 0}, {"nsec", 0}}},
          {"frame_locked", frame_locked},
          {"metadata", json::array()},
          {"arrows", json::array()},
          {"cubes", json::array()},
          {"spheres", json::array()},
          {"cylinders", json::array()},
          {"lines", json::array()},
          {"triangles", json::array()},
          {"texts", json::array()},
          {"models", json::array()}};
}

}  // namespace rovsim::foxglove
