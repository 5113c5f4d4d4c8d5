#include "foxglove/seabed_scene.h"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/dds_settings.h"
#include "foxglove/foxglove_config.h"
#include "foxglove/scene.h"
#include "seabed/seabed_file.h"

namespace rovsim::foxglove {
namespace {

// A 7 × 5 grid at 2 m cells from (−3, 4): a slope with a bump, so no two rows are alike.
Seabed bumpy_grid() {
  DepthGrid g;
  g.nx = 7;
  g.ny = 5;
  g.x0 = -3.0;
  g.y0 = 4.0;
  g.cell_m = 2.0;
  for (int i = 0; i < g.nx; ++i) {
    for (int j = 0; j < g.ny; ++j) g.depth.push_back(20.0 + 0.3 * i - 0.1 * j + (i == 3) * 1.5);
  }
  return Seabed::grid(g, OutsideGrid::kEdge);
}

// Every triangle's normal (b − a) × (c − a) in the viewer's world points up (+z): its front,
// counter-clockwise seen from above, faces the water.
void expect_facing_up(const SeabedMesh& mesh) {
  ASSERT_EQ(mesh.indices.size() % 3, 0u);
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const Vector3d& a = mesh.vertices.at(mesh.indices[t]);
    const Vector3d& b = mesh.vertices.at(mesh.indices[t + 1]);
    const Vector3d& c = mesh.vertices.at(mesh.indices[t + 2]);
    const Vector3d n = (b - a).cross(c - a);
    EXPECT_GT(n.z(), 0.0) << "triangle " << t / 3;
    EXPECT_GT(n.z() / n.norm(), 0.5) << "triangle " << t / 3;  // no steeper than 60° here
  }
}

// A grid's samples are the vertices, at the library's depth, two triangles a cell.
TEST(SeabedSceneTest, GridMeshIsTheSamples) {
  const Seabed seabed = bumpy_grid();
  const SeabedMesh mesh = seabed_mesh(seabed, {}, Vector3d(100.0, 100.0, 0.0));
  const DepthGrid& g = seabed.samples();
  ASSERT_EQ(mesh.vertices.size(), static_cast<std::size_t>(g.nx * g.ny));
  EXPECT_EQ(mesh.indices.size(), static_cast<std::size_t>(6 * (g.nx - 1) * (g.ny - 1)));
  EXPECT_EQ(mesh.stride, 1);
  for (int i = 0; i < g.nx; ++i) {
    for (int j = 0; j < g.ny; ++j) {
      const std::size_t k = static_cast<std::size_t>(i * g.ny + j);
      const double x = g.x0 + i * g.cell_m, y = g.y0 + j * g.cell_m;
      const Vector3d expected = world_from_ned(Vector3d(x, y, seabed.depth(x, y)));
      EXPECT_NEAR((mesh.vertices[k] - expected).norm(), 0.0, 1e-12) << i << "," << j;
      EXPECT_DOUBLE_EQ(mesh.depth[k], g.depth[k]);  // the file's sample itself
      EXPECT_DOUBLE_EQ(-mesh.vertices[k].z(), seabed.depth(x, y));
    }
  }
  for (std::size_t index : mesh.indices) EXPECT_LT(index, mesh.vertices.size());
  expect_facing_up(mesh);
}

// Too many samples: every stride-th one (the last row and column kept), still the library's.
TEST(SeabedSceneTest, LargeGridIsThinnedKeepingItsEdges) {
  const Seabed seabed = bumpy_grid();
  SeabedSceneSettings settings;
  settings.max_vertices = 12;  // 7 × 5 = 35 > 12; stride 2: 4 × 3 = 12
  const SeabedMesh mesh = seabed_mesh(seabed, settings, Vector3d::Zero());
  EXPECT_EQ(mesh.stride, 2);
  ASSERT_EQ(mesh.vertices.size(), 12u);
  EXPECT_EQ(mesh.indices.size(), static_cast<std::size_t>(6 * 3 * 2));
  const DepthGrid& g = seabed.samples();
  const Vector3d far_corner = mesh.vertices.back();  // sample (6, 4)
  EXPECT_DOUBLE_EQ(far_corner.x(), g.x0 + 6 * g.cell_m);
  EXPECT_DOUBLE_EQ(far_corner.y(), -(g.y0 + 4 * g.cell_m));
  EXPECT_DOUBLE_EQ(-far_corner.z(), g.depth.back());
  for (std::size_t k = 0; k < mesh.vertices.size(); ++k) {
    const Vector3d ned = world_from_ned(mesh.vertices[k]);  // its own inverse
    EXPECT_DOUBLE_EQ(ned.z(), seabed.depth(ned.x(), ned.y()));
  }
  expect_facing_up(mesh);
}

// Flat: a square patch about the vehicle, at the depth.
TEST(SeabedSceneTest, FlatSeabedIsAPatchAboutTheVehicle) {
  SeabedSceneSettings settings;
  settings.flat_patch_half_m = 10.0;
  const SeabedMesh mesh = seabed_mesh(Seabed::flat(30.0), settings, Vector3d(5.0, -2.0, 7.0));
  ASSERT_EQ(mesh.vertices.size(), 4u);
  EXPECT_EQ(mesh.indices.size(), 6u);
  for (const Vector3d& v : mesh.vertices) {
    EXPECT_DOUBLE_EQ(v.z(), -30.0);
    EXPECT_DOUBLE_EQ(std::abs(v.x() - 5.0), 10.0);
    EXPECT_DOUBLE_EQ(std::abs(-v.y() - -2.0), 10.0);
  }
  expect_facing_up(mesh);
}

// The shipped survey's grid (config/bluerov2-survey/ridge.asc) whole, and its message.
TEST(SeabedSceneTest, SurveyGridMessage) {
  const SeabedDescription d =
      SeabedDescription::load(ROVSIM_SOURCE_DIR "/config/bluerov2-survey/seabed.yaml");
  const SeabedMesh mesh = seabed_mesh(d.seabed, {}, Vector3d::Zero());
  EXPECT_EQ(mesh.vertices.size(), 41u * 51u);
  expect_facing_up(mesh);
  const std::string text = seabed_scene_update_json(0.0, mesh);
  std::printf("survey seabed mesh: %zu vertices, %zu triangles, one message of %zu bytes\n",
              mesh.vertices.size(), mesh.indices.size() / 3, text.size());
  const nlohmann::json update = nlohmann::json::parse(text);
  ASSERT_EQ(update["entities"].size(), 1u);
  const auto& entity = update["entities"][0];
  EXPECT_EQ(entity["id"], "seabed");
  EXPECT_EQ(entity["frame_id"], "world");
  ASSERT_EQ(entity["triangles"].size(), 1u);
  const auto& triangles = entity["triangles"][0];
  EXPECT_EQ(triangles["points"].size(), mesh.vertices.size());
  EXPECT_EQ(triangles["colors"].size(), mesh.vertices.size());
  EXPECT_EQ(triangles["indices"].size(), mesh.indices.size());
  EXPECT_DOUBLE_EQ(triangles["points"][0]["z"].get<double>(), mesh.vertices[0].z());
}

// Each beam from the body origin along its direction to its range, in FLU; green valid, red
// invalid with a hit, grey no_hit_length_m long without one.
TEST(SeabedSceneTest, DvlBeamsAreSegmentsToTheirHits) {
  const DvlBeamsConfig config;
  const auto directions = dvl_beam_directions(config);
  SeabedSceneSettings settings;
  settings.no_hit_length_m = 1.5;
  const std::array<double, kDvlBeams> range{2.2, 3.0, 0.0, 2.5};
  const std::array<bool, kDvlBeams> valid{true, false, false, true};
  const nlohmann::json update = nlohmann::json::parse(dvl_beams_scene_update_json(
      1.25, "rov1", "rov1/base_link", directions, range, valid, settings));
  const auto& entity = update["entities"][0];
  EXPECT_EQ(entity["id"], "rov1/dvl_beams");
  EXPECT_EQ(entity["frame_id"], "rov1/base_link");
  EXPECT_TRUE(entity["frame_locked"].get<bool>());
  ASSERT_EQ(entity["lines"].size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    const auto& line = entity["lines"][k];
    EXPECT_EQ(line["type"], 2);
    ASSERT_EQ(line["points"].size(), 2u);
    EXPECT_EQ(line["points"][0]["x"], 0.0);
    const Vector3d end(line["points"][1]["x"], line["points"][1]["y"], line["points"][1]["z"]);
    const double length = range[k] > 0.0 ? range[k] : 1.5;
    EXPECT_NEAR((end - flu_from_frd(directions[k] * length)).norm(), 0.0, 1e-12);
    EXPECT_LT(end.z(), 0.0);  // down, below the vehicle
    const double g = line["color"]["g"], r = line["color"]["r"];
    if (k == 0 || k == 3) {
      EXPECT_GT(g, r) << k;  // green
    } else if (k == 1) {
      EXPECT_GT(r, g) << k;  // red
    } else {
      EXPECT_DOUBLE_EQ(r, g) << k;  // grey
    }
  }
}

// The mesh is latched once: a grid's at once and never again; a flat patch at the vehicle's first
// state, and again only when it strays more than half the patch's half-width from its centre.
TEST(SeabedSceneTest, SeabedViewLatchesTheMeshOnce) {
  ServerOptions options;
  options.port = 0;
  WsServer server(options, [](const ClientChannel&, const std::uint8_t*, std::size_t) {
    return std::string();
  });
  const std::uint32_t channel =
      server.add_channel({0, "rovsim/seabed", "json", "foxglove.SceneUpdate", "{}", "jsonschema"});
  server.start();
  SeabedView grid(bumpy_grid(), {}, server, channel);
  EXPECT_EQ(grid.publications(), 1);
  for (int k = 0; k < 100; ++k) grid.follow(0.1 * k, Vector3d(5.0 * k, 0.0, 10.0));
  EXPECT_EQ(grid.publications(), 1);
  SeabedSceneSettings settings;
  settings.flat_patch_half_m = 10.0;
  SeabedView flat(Seabed::flat(30.0), settings, server, channel);
  EXPECT_EQ(flat.publications(), 0);  // no vehicle yet
  flat.follow(0.0, Vector3d(1.0, 2.0, 5.0));
  EXPECT_EQ(flat.publications(), 1);
  for (int k = 0; k <= 40; ++k) flat.follow(0.1 * k, Vector3d(1.0 + 0.1 * k, 2.0, 5.0));  // 4 m
  EXPECT_EQ(flat.publications(), 1);
  flat.follow(5.0, Vector3d(6.5, 2.0, 5.0));  // 5.5 m from the centre: past 5 m
  EXPECT_EQ(flat.publications(), 2);
  flat.follow(5.1, Vector3d(6.6, 2.0, 5.0));
  EXPECT_EQ(flat.publications(), 2);
  server.stop();
}

// The survey's foxglove.yaml names its seabed and its sensors (the beams' geometry); a seabed
// file that is not there stops the node, naming it.
TEST(SeabedSceneTest, FoxgloveConfigFindsTheSeabed) {
  const ConfigNode file =
      ConfigNode::load_file(ROVSIM_SOURCE_DIR "/config/bluerov2-survey/foxglove.yaml");
  DdsSettings::from_config(file.section("dds"));
  file.get("cpus", std::string());
  const FoxgloveConfig c = FoxgloveConfig::from_config(file);
  ASSERT_TRUE(c.seabed.has_value());
  EXPECT_FALSE(c.seabed->is_flat());
  EXPECT_EQ(c.seabed->samples().nx * c.seabed->samples().ny, 41 * 51);
  ASSERT_TRUE(c.dvl_beams.has_value());
  EXPECT_DOUBLE_EQ(c.dvl_beams->angle_deg, 25.0);
  try {
    FoxgloveConfig::from_config(
        ConfigNode::from_string("seabed_file: nowhere.yaml\n", "/tmp/f.yaml"));
    FAIL() << "a missing seabed file accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("nowhere.yaml"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rovsim::foxglove
