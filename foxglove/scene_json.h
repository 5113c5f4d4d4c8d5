// The pieces of the foxglove.SceneUpdate JSON that every scene (the vehicle's, the tether's, the
// seabed's) builds from: times, vectors, poses, colours and an entity with every field of the
// schema (FOXGLOVE-NOTES.md), its primitive lists empty.
#pragma once

#include <string>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "common/types.h"

namespace rovsim::foxglove {

nlohmann::json time_json(double t);  // {sec, nsec} of sim time t [s]
nlohmann::json vector_json(const Vector3d& v);
nlohmann::json quaternion_json(const Eigen::Quaterniond& q);
nlohmann::json pose_json(const Vector3d& position,
                         const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity());
nlohmann::json color_json(double r, double g, double b, double a);
nlohmann::json entity_json(double t, const std::string& frame, const std::string& id,
                           bool frame_locked);

}  // namespace rovsim::foxglove
