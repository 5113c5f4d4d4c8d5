// Writes one message of each well-known type rov_foxglove emits, from a VehicleScene of the
// paper's vehicle after a few states and references, into DIR/<schemaName>.json (what the ctest
// foxglove_scene_matches_schemas checks against @foxglove/schemas' own definitions), and the
// seabed's mesh and the DVL's beams as DIR/foxglove.SceneUpdate.{seabed,dvl_beams}.json.
//   foxglove_scene_sample DIR
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "foxglove/scene.h"
#include "foxglove/seabed_scene.h"
#include "foxglove/tether_scene.h"

using namespace rovsim;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: foxglove_scene_sample DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  const ThrusterLayout layout = ThrusterLayout::paper_default();
  foxglove::VehicleScene scene("rov1", Vector3d(3.0, 2.0, 1.5), layout, {});
  std::vector<double> thrust(static_cast<std::size_t>(layout.count()));
  for (int k = 0; k < 50; ++k) {
    const double t = 0.1 * k;
    Vector6d eta;
    eta << std::cos(t), std::sin(t), 0.1 * t, 0.01, -0.02, 0.5 * t;
    for (std::size_t i = 0; i < thrust.size(); ++i) thrust[i] = 1000.0 * std::sin(t + i);
    scene.on_state(t, eta, thrust);
    scene.on_reference(t, eta);
  }
  Vector6d error;
  error << 0.1, -0.2, 0.3, 0.01, 0.02, -0.03;
  // The tether's entity (foxglove/tether_scene.h) rides in the same SceneUpdate sample, so the
  // check covers its line and label too.
  foxglove::TetherSceneSample cable;
  cable.t = 4.9;
  for (int i = 0; i <= 10; ++i) cable.nodes.emplace_back(-20.0 + 2.0 * i, 0.1 * i, 0.5 * i);
  cable.vehicle_tension_n = 2.5;
  cable.top_tension_n = 3.0;
  nlohmann::json update = nlohmann::json::parse(scene.scene_update_json());
  const nlohmann::json tether =
      nlohmann::json::parse(foxglove::tether_scene_update_json("rov1/tether", cable));
  for (const auto& e : tether["entities"]) update["entities"].push_back(e);
  // The seabed's mesh (a small tilted grid) and the DVL's beams (one of each colour).
  DepthGrid grid;
  grid.nx = 3;
  grid.ny = 4;
  grid.cell_m = 2.0;
  for (int k = 0; k < grid.nx * grid.ny; ++k) grid.depth.push_back(20.0 + 0.1 * k);
  const Seabed seabed = Seabed::grid(grid, OutsideGrid::kEdge);
  const foxglove::SeabedSceneSettings seabed_settings;
  const std::string mesh = foxglove::seabed_scene_update_json(
      4.9, foxglove::seabed_mesh(seabed, seabed_settings, Vector3d::Zero()));
  const std::string beams = foxglove::dvl_beams_scene_update_json(
      4.9, "rov1", "rov1/base_link", dvl_beam_directions(DvlBeamsConfig()), {2.0, 2.1, 0.0, 2.3},
      {true, false, false, true}, seabed_settings);
  const std::pair<const char*, std::string> samples[] = {
      {"foxglove.FrameTransform", scene.frame_transform_json()},
      {"foxglove.SceneUpdate", update.dump()},
      {"foxglove.SceneUpdate.seabed", mesh},
      {"foxglove.SceneUpdate.dvl_beams", beams},
      {foxglove::kTrackingErrorSchemaName, foxglove::tracking_error_json(4.9, error)}};
  for (const auto& [name, text] : samples) {
    std::ofstream out(dir + "/" + name + ".json");
    out << text << "\n";
    if (!out) {
      std::fprintf(stderr, "cannot write %s/%s.json\n", dir.c_str(), name);
      return 1;
    }
  }
  return 0;
}
