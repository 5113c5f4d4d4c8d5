// Tests of plant/plant_config.h's thruster dynamics: the vehicle file's reach the plant, and
// plant.yaml's older global lag works alone but not beside them.
#include "plant/plant_config.h"

#include <string>

#include <gtest/gtest.h>

namespace rovsim {
namespace {

const std::string kConfig = std::string(ROVSIM_SOURCE_DIR) + "/config/";

PlantConfig load(const std::string& scenario, const std::string& yaml) {
  return PlantConfig::from_config(
      ConfigNode::from_string(yaml, kConfig + scenario + "/plant.yaml"));
}

// Proves the BlueROV2's vehicle.yaml dynamics (τ 0.15 s, T200 curves) are what the plant gets,
// one per thruster, and the paper's are ideal.
TEST(PlantConfigTest, VehicleFileDynamicsReachThePlant) {
  const PlantConfig blue = load("bluerov2", "vehicle_file: vehicle.yaml\n");
  ASSERT_EQ(blue.thruster_dynamics.size(), 6u);
  for (const ThrusterDynamicsParams& p : blue.thruster_dynamics) {
    EXPECT_EQ(p.time_constant_s, 0.15);
    EXPECT_FALSE(p.forward.identity());
    EXPECT_FALSE(p.reverse.identity());
  }
  const PlantConfig paper = load("paper", "vehicle_file: vehicle.yaml\n");
  ASSERT_EQ(paper.thruster_dynamics.size(), 8u);
  for (const ThrusterDynamicsParams& p : paper.thruster_dynamics) EXPECT_TRUE(p.ideal());
}

// Proves plant.yaml's thruster_time_constant_s still puts that lag, and nothing else, on every
// thruster of a vehicle file without dynamics (the paper's), and is refused, naming the key,
// beside a vehicle file that has them.
TEST(PlantConfigTest, GlobalLagOnlyWithoutVehicleDynamics) {
  const PlantConfig paper =
      load("paper", "vehicle_file: vehicle.yaml\nthruster_time_constant_s: 0.2\n");
  for (const ThrusterDynamicsParams& p : paper.thruster_dynamics) {
    EXPECT_EQ(p.time_constant_s, 0.2);
    EXPECT_EQ(p.dead_band_n, 0.0);
    EXPECT_TRUE(p.forward.identity());
  }
  try {
    load("bluerov2", "vehicle_file: vehicle.yaml\nthruster_time_constant_s: 0.2\n");
    ADD_FAILURE() << "a global lag beside the vehicle file's dynamics was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("key 'thruster_time_constant_s': must be 0 when the "
                                         "vehicle file"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace rovsim
