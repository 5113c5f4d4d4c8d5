#include "foxglove/scene.h"

#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/dds_settings.h"
#include "foxglove/client_command.h"
#include "foxglove/foxglove_config.h"
#include "foxglove/well_known_schemas.h"

namespace rovsim::foxglove {
namespace {

using nlohmann::json;
constexpr double kTol = 1e-12;

// NED → the viewer's z-up world: north stays x, east becomes −y, depth becomes −z.
TEST(SceneTest, WorldFromNed) {
  const Vector3d w = world_from_ned(Vector3d(1.0, 2.0, 3.0));
  EXPECT_NEAR(w.x(), 1.0, kTol);
  EXPECT_NEAR(w.y(), -2.0, kTol);
  EXPECT_NEAR(w.z(), -3.0, kTol);
}

// Heading ψ = 90° (bow to the east): the body's forward axis is the world's −y (east), its
// up axis (FLU z) the world's +z; a pitch of +10° (bow up in NED) lifts the bow in the viewer.
TEST(SceneTest, OrientationKeepsHeadingAndPitchMeaning) {
  const Eigen::Quaterniond east = world_orientation(Vector3d(0.0, 0.0, M_PI / 2));
  const Vector3d forward = east * Vector3d::UnitX();
  EXPECT_NEAR(forward.x(), 0.0, 1e-9);
  EXPECT_NEAR(forward.y(), -1.0, 1e-9);
  EXPECT_NEAR((east * Vector3d::UnitZ()).z(), 1.0, 1e-9);
  const Eigen::Quaterniond up = world_orientation(Vector3d(0.0, 10.0 * M_PI / 180.0, 0.0));
  EXPECT_NEAR((up * Vector3d::UnitX()).z(), std::sin(10.0 * M_PI / 180.0), 1e-9);
}

// The transform is world → rov1/base_link at the converted pose, stamped with sim time.
TEST(SceneTest, FrameTransformFromPose) {
  VehicleScene scene("rov1", Vector3d(3.0, 2.0, 1.5), ThrusterLayout::paper_default(), {});
  Vector6d eta;
  eta << 1.0, 2.0, 3.0, 0.0, 0.0, 0.0;
  scene.on_state(12.5, eta, std::vector<double>(8, 0.0));
  const json tf = json::parse(scene.frame_transform_json());
  EXPECT_EQ(tf["parent_frame_id"], "world");
  EXPECT_EQ(tf["child_frame_id"], "rov1/base_link");
  EXPECT_EQ(tf["timestamp"]["sec"], 12);
  EXPECT_EQ(tf["timestamp"]["nsec"], 500000000);
  EXPECT_NEAR(tf["translation"]["y"].get<double>(), -2.0, kTol);
  EXPECT_NEAR(tf["translation"]["z"].get<double>(), -3.0, kTol);
  // NED and FLU are both x-turned: zero Euler angles are the identity rotation.
  EXPECT_NEAR(std::abs(tf["rotation"]["w"].get<double>()), 1.0, kTol);
}

// The box has the vehicle's size; thruster 1 at half its forward limit has an arrow half the
// full length, pointing along its direction in FLU (y flipped); the paths grow only by
// path_spacing_m steps.
TEST(SceneTest, SceneUpdateBoxArrowsPaths) {
  SceneSettings settings;
  settings.arrow_full_thrust_m = 2.0;
  settings.path_spacing_m = 0.5;
  const ThrusterLayout layout = ThrusterLayout::paper_default();
  VehicleScene scene("rov1", Vector3d(3.0, 2.0, 1.5), layout, settings);
  std::vector<double> thrust(8, 0.0);
  thrust[0] = 0.5 * layout.thrusters[0].max_forward_n;
  Vector6d eta = Vector6d::Zero();
  scene.on_state(1.0, eta, thrust);
  eta[0] = 0.2;  // closer than 0.5 m: not kept
  scene.on_state(1.1, eta, thrust);
  eta[0] = 1.0;
  scene.on_state(1.2, eta, thrust);
  const json update = json::parse(scene.scene_update_json());
  ASSERT_EQ(update["entities"].size(), 2u);
  const json& body = update["entities"][0];
  EXPECT_EQ(body["frame_id"], "rov1/base_link");
  EXPECT_EQ(body["cubes"][0]["size"]["x"], 3.0);
  EXPECT_EQ(body["cubes"][0]["size"]["z"], 1.5);
  ASSERT_EQ(body["arrows"].size(), 8u);
  const json& arrow = body["arrows"][0];
  const double length = arrow["shaft_length"].get<double>() + arrow["head_length"].get<double>();
  EXPECT_NEAR(length, 0.5 * settings.arrow_full_thrust_m, kTol);
  const json& q = arrow["pose"]["orientation"];
  const Eigen::Quaterniond rotation(q["w"].get<double>(), q["x"].get<double>(),
                                    q["y"].get<double>(), q["z"].get<double>());
  const Vector3d along = rotation * Vector3d::UnitX();
  const Vector3d expected = flu_from_frd(layout.thrusters[0].direction);
  EXPECT_NEAR((along - expected).norm(), 0.0, 1e-9);
  const json& paths = update["entities"][1];
  EXPECT_EQ(paths["frame_id"], "world");
  EXPECT_EQ(paths["lines"][1]["points"].size(), 2u);  // x = 0 and x = 1
}

// The error message carries e per axis and |e_xyz| = √(3² + 4²) = 5 m.
TEST(SceneTest, TrackingError) {
  Vector6d e;
  e << 3.0, 4.0, 0.0, 0.1, 0.2, 0.3;
  const json j = json::parse(tracking_error_json(2.0, e));
  EXPECT_EQ(j["position_norm"], 5.0);
  EXPECT_EQ(j["yaw"], 0.3);
  EXPECT_EQ(json::parse(tracking_error_schema())["title"], kTrackingErrorSchemaName);
}

// The compiled-in schemas are the package's JSON (checked against npm by a ctest); an unknown
// name throws.
TEST(SceneTest, WellKnownSchemasCompiledIn) {
  EXPECT_EQ(json::parse(well_known_schema("foxglove.SceneUpdate"))["title"],
            "foxglove.SceneUpdate");
  EXPECT_EQ(json::parse(well_known_schema("foxglove.FrameTransform"))["title"],
            "foxglove.FrameTransform");
  EXPECT_THROW(well_known_schema("foxglove.Nothing"), std::invalid_argument);
}

std::string publish(InjectRequest::Target target, const std::string& payload, bool* ok) {
  const ClientCommand c = parse_client_command(
      target, reinterpret_cast<const std::uint8_t*>(payload.data()), payload.size());
  *ok = c.request.has_value();
  return c.error;
}

// clientPublish takes rov_inject's words and refuses what rov_inject refuses, and a command on
// the other command topic.
TEST(ClientCommandTest, RovInjectWords) {
  bool ok = false;
  publish(InjectRequest::Target::kDisturbance, R"({"command":"preset medium"})", &ok);
  EXPECT_TRUE(ok);
  publish(InjectRequest::Target::kController, R"({"command":"waypoint 1 2 3 90"})", &ok);
  EXPECT_TRUE(ok);
  EXPECT_FALSE(
      publish(InjectRequest::Target::kDisturbance, R"({"command":"preset huge"})", &ok).empty());
  EXPECT_FALSE(ok);
  EXPECT_FALSE(
      publish(InjectRequest::Target::kDisturbance, R"({"command":"current 11 0"})", &ok).empty());
  EXPECT_FALSE(ok);
  EXPECT_FALSE(publish(InjectRequest::Target::kDisturbance, R"({"command":"hold"})", &ok).empty());
  EXPECT_FALSE(ok);
  EXPECT_FALSE(publish(InjectRequest::Target::kDisturbance, "preset medium", &ok).empty());
  EXPECT_FALSE(ok);
}

// The shipped file loads with the defaults documented in it; a bad port names file and key.
TEST(FoxgloveConfigTest, ShippedFileAndErrors) {
  const ConfigNode file = ConfigNode::load_file(ROVSIM_SOURCE_DIR "/config/paper/foxglove.yaml");
  DdsSettings::from_config(file.section("dds"));  // what node_main reads before the node
  file.get("cpus", std::string());
  const FoxgloveConfig c = FoxgloveConfig::from_config(file);
  EXPECT_EQ(c.address, "127.0.0.1");
  EXPECT_EQ(c.port, 8765);
  EXPECT_TRUE(c.vehicles.empty());
  EXPECT_EQ(c.max_channel_hz, 250.0);
  try {
    FoxgloveConfig::from_config(ConfigNode::from_string("port: 70000\n", "fox.yaml"));
    FAIL() << "port 70000 accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("fox.yaml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("port"), std::string::npos) << e.what();
  }
  EXPECT_THROW(FoxgloveConfig::from_config(ConfigNode::from_string("vehicles: [x]\n", "f.yaml")),
               ConfigError);
  EXPECT_THROW(FoxgloveConfig::from_config(ConfigNode::from_string("prot: 1\n", "f.yaml")),
               ConfigError);
}

}  // namespace
}  // namespace rovsim::foxglove
