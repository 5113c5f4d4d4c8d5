#include "foxglove/tether_scene.h"

#include <cmath>
#include <cstdio>
#include <utility>

#include <nlohmann/json.hpp>

#include "foxglove/scene.h"
#include "foxglove/scene_json.h"

namespace rovsim::foxglove {

using nlohmann::json;

std::string tether_scene_update_json(const std::string& entity_id, const TetherSceneSample& s) {
  const json color = s.over_breaking_strength ? color_json(1.0, 0.1, 0.1, 1.0)   // red
                                              : color_json(1.0, 0.6, 0.1, 1.0);  // Fathom orange
  json points = json::array();
  for (const Vector3d& p : s.nodes) points.push_back(vector_json(world_from_ned(p)));
  const json line = {{"type", 0},  // LINE_STRIP
                     {"pose", pose_json(Vector3d::Zero())},
                     {"thickness", 3.0},
                     {"scale_invariant", true},
                     {"points", points},
                     {"color", color},
                     {"colors", json::array()},
                     {"indices", json::array()}};
  char label[160];
  if (s.over_breaking_strength) {
    std::snprintf(label, sizeof(label), "PAST BREAKING STRENGTH %.0f N > %.0f N", s.max_tension_n,
                  s.breaking_strength_n);
  } else {
    std::snprintf(label, sizeof(label), "tether %.1f N (top %.1f N)", s.vehicle_tension_n,
                  s.top_tension_n);
  }
  const Vector3d vehicle_end = s.nodes.empty() ? Vector3d::Zero() : s.nodes.back();
  const json text = {{"pose", pose_json(world_from_ned(vehicle_end))},
                     {"billboard", true},
                     {"font_size", 14.0},
                     {"scale_invariant", true},
                     {"color", color},
                     {"text", label}};
  json entity = entity_json(s.t, "world", entity_id, false);
  entity["lines"].push_back(line);
  entity["texts"].push_back(text);
  const json update = {{"deletions", json::array()}, {"entities", json::array({entity})}};
  return update.dump();
}

bool TetherScene::on_tether(double t, const std::vector<double>& node_position_ned,
                            double vehicle_tension_n, double top_tension_n, double max_tension_n,
                            double breaking_strength_n, bool over_breaking_strength) {
  const std::size_t values = node_position_ned.size();
  if (values % 3 != 0 || values < 6) return false;
  for (double v : node_position_ned) {
    if (!std::isfinite(v)) return false;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  latest_.t = t;
  latest_.nodes.resize(values / 3);
  for (std::size_t i = 0; i < values / 3; ++i) {
    latest_.nodes[i] = Vector3d(node_position_ned[3 * i], node_position_ned[3 * i + 1],
                                node_position_ned[3 * i + 2]);
  }
  latest_.vehicle_tension_n = vehicle_tension_n;
  latest_.top_tension_n = top_tension_n;
  latest_.max_tension_n = max_tension_n;
  latest_.breaking_strength_n = breaking_strength_n;
  latest_.over_breaking_strength = over_breaking_strength;
  fresh_ = true;
  return true;
}

std::string TetherScene::take_update(double& t) {
  TetherSceneSample copy;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!fresh_) return std::string();
    fresh_ = false;
    copy = latest_;
  }
  t = copy.t;
  return tether_scene_update_json(entity_id_, copy);
}

}  // namespace rovsim::foxglove
