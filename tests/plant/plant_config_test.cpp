// Tests of plant/plant_config.h's thruster dynamics: the vehicle file's reach the plant, and
// plant.yaml's older global lag works alone but not beside them.
#include "plant/plant_config.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "plant/seabed_contact.h"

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

// Proves a seabed contact too stiff or too damped for the physics step is refused at load,
// naming the plant's seabed_file key and the seabed file: explicit RK4 would multiply the hull's
// exit speed at each contact step (c = 30 kN·s/m on the BlueROV2 Heavy's 8 points: n c / m is
// 12 000 1/s over 19.9 kg, 12 at 1 kHz), and the shipped survey's constants load.
TEST(PlantConfigTest, ContactBeyondTheStepsStabilityIsRefused) {
  const std::string dir = ::testing::TempDir() + "plant_config_contact";
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/seabed.yaml") << "kind: flat\ndepth_m: 20\ncontact:\n"
                                         "  damping_n_s_m: 30000\n";
  const std::string yaml = "vehicle_file: " + kConfig +
                           "bluerov2-heavy/vehicle.yaml\nseabed_file: " + dir + "/seabed.yaml\n";
  try {
    PlantConfig::from_config(ConfigNode::from_string(yaml, dir + "/plant.yaml"));
    ADD_FAILURE() << "a contact of n c / m x h = 12 was accepted";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("seabed_file"), std::string::npos) << what;
    EXPECT_NE(what.find(dir + "/seabed.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find("RK4"), std::string::npos) << what;
  }
  const PlantConfig survey =
      load("bluerov2-survey",
           "vehicle_file: ../bluerov2-heavy/vehicle.yaml\nseabed_file: seabed.yaml\n");
  ASSERT_TRUE(survey.seabed.has_value());
  EXPECT_LT(contact_stiffest_rate(survey.seabed->contact,
                                  static_cast<int>(survey.contact_points.size()), survey.vehicle) /
                survey.physics_hz,
            2.5);
}

}  // namespace
}  // namespace rovsim
