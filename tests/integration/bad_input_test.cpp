// Bad configuration and bad samples: clear errors, exit code 2, nothing started; corrupt
// samples dropped and counted, never integrated.
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <thread>

#include <gtest/gtest.h>

#include "common/latest.h"
#include "common/topic_endpoints.h"
#include "tests/integration/process_group.h"

namespace rovsim::testing {
namespace {

const std::string kScenario = std::string(ROVSIM_SOURCE_DIR) + "/config/paper/";
const char* kNodes[] = {"rov_plant", "rov_disturbance", "rov_controller", "rov_allocator",
                        "rov_monitor"};
const char* kConfigs[] = {"plant", "disturbance", "controller", "allocator", "monitor"};

std::string write_file(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string shipped(const std::string& name) {
  return read_file(kScenario + name + ".yaml");
}

// A config file that is a shipped one with its paths made absolute (it lives elsewhere).
std::string relocated(const std::string& name) {
  std::string text = shipped(name);
  const std::string from = "../", to = std::string(ROVSIM_SOURCE_DIR) + "/config/";
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

struct Case {
  std::string what;
  std::string yaml;      // the file's whole text
  std::string expected;  // must appear in the error line
};

void expect_rejected(const std::string& node, const std::string& path,
                     const std::string& expected) {
  std::string output;
  const ExitStatus status = run_to_exit(binary(node), {"--config", path, "--domain", "62"}, output);
  EXPECT_TRUE(status.exited) << node << " did not exit";
  EXPECT_EQ(status.code, 2) << node << ": " << output;
  EXPECT_NE(output.find(expected), std::string::npos) << node << " said: " << output;
  EXPECT_EQ(output.find("domain 62"), std::string::npos) << node << " started anyway: " << output;
}

// A missing file, and a file that is not YAML, are named in the error.
TEST(BadInputTest, MissingOrMalformedFileIsRejected) {
  const std::string dir = fresh_dir("bad_file");
  const std::string broken = write_file(dir, "broken.yaml", "rate_hz: [1, 2\n  nope: {\n");
  for (const char* node : kNodes) {
    expect_rejected(node, dir + "/absent.yaml", dir + "/absent.yaml: file not found");
    expect_rejected(node, broken, broken + ": not valid YAML");
  }
}

// An unknown key, a wrong type and a negative rate each name the file and the key.
TEST(BadInputTest, BadKeysAreNamed) {
  const std::string dir = fresh_dir("bad_keys");
  for (int i = 0; i < 5; ++i) {
    const std::string name = kConfigs[i];
    const std::string base = relocated(name);
    const std::string unknown = write_file(dir, name + "_unknown.yaml", base + "rate_hz_typo: 3\n");
    expect_rejected(kNodes[i], unknown, "unknown key 'rate_hz_typo'");
    const std::string bad_type = write_file(dir, name + "_type.yaml", base + "dds_extra: 1\n");
    expect_rejected(kNodes[i], bad_type, "dds_extra");
    const std::string wrong_domain =
        write_file(dir, name + "_domain.yaml", "dds: {domain_id: fast}\n");
    expect_rejected(kNodes[i], wrong_domain,
                    "key 'dds.domain_id': expected an integer, got 'fast'");
  }
  const std::string rate = write_file(
      dir, "controller_rate.yaml",
      "model_file: " + std::string(ROVSIM_SOURCE_DIR) + "/config/vehicle.yaml\nrate_hz: -5\n");
  expect_rejected("rov_controller", rate,
                  "controller_rate.yaml: key 'rate_hz': must be > 0, got -5");
  const std::string physics =
      write_file(dir, "plant_rate.yaml",
                 "vehicle_file: " + std::string(ROVSIM_SOURCE_DIR) +
                     "/config/vehicle.yaml\nlayout_file: " + ROVSIM_SOURCE_DIR +
                     "/config/thrusters.yaml\nrates: {physics_hz: -1000}\n");
  expect_rejected("rov_plant", physics, "key 'rates.physics_hz': must be > 0, got -1000");
}

// A recorder lead longer than the writers' history could lose samples: refused, named.
TEST(BadInputTest, RecorderLeadBeyondTheWritersHistoryIsRefused) {
  const std::string dir = fresh_dir("bad_recorder_lead");
  const std::string plant =
      write_file(dir, "plant.yaml",
                 "vehicle_file: " + std::string(ROVSIM_SOURCE_DIR) +
                     "/config/vehicle.yaml\nlayout_file: " + ROVSIM_SOURCE_DIR +
                     "/config/thrusters.yaml\nlockstep: {recorder_lead_s: 10}\n");
  expect_rejected("rov_plant", plant,
                  "key 'lockstep.recorder_lead_s': must be below 1024 state periods");
}

// A negative mass in the vehicle file is named with that file's path.
TEST(BadInputTest, NegativeMassInVehicleFileIsNamed) {
  const std::string dir = fresh_dir("bad_mass");
  std::string vehicle = read_file(std::string(ROVSIM_SOURCE_DIR) + "/config/vehicle.yaml");
  vehicle.replace(vehicle.find("mass_kg: 2500"), 13, "mass_kg: -2500");
  const std::string vehicle_path = write_file(dir, "vehicle.yaml", vehicle);
  const std::string plant =
      write_file(dir, "plant.yaml",
                 "vehicle_file: vehicle.yaml\nlayout_file: " + std::string(ROVSIM_SOURCE_DIR) +
                     "/config/thrusters.yaml\n");
  expect_rejected("rov_plant", plant, vehicle_path + ": key 'mass_kg': must be > 0, got -2500");
}

// Bad command lines exit 2; --help exits 0 and describes the options.
TEST(BadInputTest, CommandLineIsChecked) {
  for (const char* node : kNodes) {
    std::string output;
    ExitStatus status = run_to_exit(binary(node), {"--help"}, output);
    EXPECT_EQ(status.code, 0) << node;
    EXPECT_NE(output.find("--config"), std::string::npos) << node;
    EXPECT_NE(output.find("--domain"), std::string::npos) << node;
    status = run_to_exit(binary(node), {"--bogus"}, output);
    EXPECT_EQ(status.code, 2) << node << ": " << output;
    status = run_to_exit(binary(node), {}, output);
    EXPECT_EQ(status.code, 2) << node << ": " << output;
    EXPECT_NE(output.find("--config is required"), std::string::npos) << node << ": " << output;
  }
}

// A plant alone waits and says so; NaN thrust samples are dropped and counted, and the state
// it publishes stays finite.
TEST(BadInputTest, NanSamplesNeverReachThePhysics) {
  const std::string dir = fresh_dir("nan_samples");
  ProcessGroup group;
  const int plant =
      group.start(binary("rov_plant"), {"--config", kScenario + "plant.yaml", "--domain", "63"},
                  dir + "/plant.log");
  DdsSettings settings;
  settings.domain_id = 63;
  DdsParticipant participant(settings, "bad_input_test");
  Latest<msg::VehicleState> latest_state;
  TopicReader<msg::VehicleStatePubSubType> states(
      participant, topics::kState, TopicQos::kLoop,
      [&](const msg::VehicleState& s) { latest_state.set(s); });
  TopicWriter<msg::ThrusterCommandPubSubType> thrust(participant, topics::kThrustCommand,
                                                     TopicQos::kLoop);
  TopicWriter<msg::DisturbancePubSubType> disturbance(participant, topics::kDisturbance,
                                                      TopicQos::kLoop);
  ASSERT_TRUE(
      latest_state.wait_beyond(0, std::chrono::steady_clock::now() + std::chrono::seconds(20)))
      << read_file(dir + "/plant.log");
  std::this_thread::sleep_for(std::chrono::seconds(1));
  EXPECT_NE(read_file(dir + "/plant.log").find("holding t = 0: waiting for"), std::string::npos);

  msg::Disturbance calm;
  msg::ThrusterCommand good;
  msg::ThrusterCommand corrupt;
  good.thrust()[0] = 1000.0;
  corrupt.thrust()[2] = std::numeric_limits<double>::quiet_NaN();
  corrupt.thrust()[3] = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 100; ++k) {
    disturbance.write(calm);
    thrust.write(k % 2 == 0 ? good : corrupt);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  msg::VehicleState state;
  ASSERT_TRUE(latest_state.get(state));
  EXPECT_TRUE(state.running());
  EXPECT_GT(state.sim_time(), 0.0);
  EXPECT_EQ(states.rejected(), 0u) << "the plant published a non-finite state";
  for (double v : state.nu()) EXPECT_TRUE(std::isfinite(v));
  EXPECT_GT(state.nu()[0], 0.0) << "the good 1000 N commands were applied";

  group.stop_all();
  EXPECT_EQ(group.status(plant).code, 0);
  const std::string log = read_file(dir + "/plant.log");
  EXPECT_NE(log.find("dropped a sample on rovsim/thrust_cmd: thrust is NaN/Inf"), std::string::npos)
      << log;
  EXPECT_NE(log.find("dropped samples: thrust_cmd 50"), std::string::npos) << log;
}

}  // namespace
}  // namespace rovsim::testing
