// The tether in Foxglove's 3D panel (issue 30): a foxglove.SceneUpdate of one entity, <prefix>/
// tether in the world frame, a LINE_STRIP through the cable's nodes (rovsim/tether's
// node_position_ned, node 0 at the top) and a label at the vehicle's end with the tension there
// and at the top. Past the breaking strength the line turns red and the label says so. Sent on
// the scene channel beside VehicleScene's entities (a SceneUpdate replaces the entities it names
// and leaves the others). No DDS: the node hands it each sample's numbers.
//
// Thread safety: on_tether() from a DDS callback, take_update() from the node's own thread; the
// text is built in take_update(), outside the lock.
#pragma once

#include <mutex>
#include <string>
#include <vector>

#include "common/types.h"

namespace rovsim::foxglove {

struct TetherSceneSample {
  double t = 0.0;                  // [s] sim time
  std::vector<Vector3d> nodes;     // [m] NED, node 0 at the top
  double vehicle_tension_n = 0.0;  // [N]
  double top_tension_n = 0.0;      // [N]
  double max_tension_n = 0.0;      // [N]
  double breaking_strength_n = 0.0;
  bool over_breaking_strength = false;
};

// The SceneUpdate of one sample: entity `entity_id` (e.g. "rov1/tether").
std::string tether_scene_update_json(const std::string& entity_id, const TetherSceneSample& s);

class TetherScene {
 public:
  explicit TetherScene(std::string entity_id) : entity_id_(std::move(entity_id)) {}

  // A sample: x, y, z per node in `node_position_ned` (a count not a multiple of 3, or fewer
  // than two nodes: ignored, false). A non-finite position is not drawn: ignored, false.
  bool on_tether(double t, const std::vector<double>& node_position_ned, double vehicle_tension_n,
                 double top_tension_n, double max_tension_n, double breaking_strength_n,
                 bool over_breaking_strength);
  // The SceneUpdate of the latest sample if it is newer than the last one taken, else "";
  // `t` [s] gets its sim time.
  std::string take_update(double& t);

 private:
  std::string entity_id_;
  std::mutex mutex_;
  TetherSceneSample latest_;
  bool fresh_ = false;
};

}  // namespace rovsim::foxglove
