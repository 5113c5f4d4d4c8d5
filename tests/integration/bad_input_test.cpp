// Bad configuration and bad samples: clear errors, exit code 2, nothing started; corrupt
// samples dropped and counted, never integrated.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <mutex>
#include <thread>
#include <utility>

#include <gtest/gtest.h>

#include "common/latest.h"
#include "common/topic_endpoints.h"
#include "tests/integration/paper_samples.h"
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
  const std::string from = ": vehicle.yaml", to = ": " + kScenario + "vehicle.yaml";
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

// `domain` is where the node would run if it wrongly started (62, or 100-119 for new cases).
void expect_rejected(const std::string& node, const std::string& path, const std::string& expected,
                     int domain = 62) {
  std::string output;
  const std::string d = std::to_string(domain);
  const ExitStatus status = run_to_exit(binary(node), {"--config", path, "--domain", d}, output);
  EXPECT_TRUE(status.exited) << node << " did not exit";
  EXPECT_EQ(status.code, 2) << node << ": " << output;
  EXPECT_NE(output.find(expected), std::string::npos) << node << " said: " << output;
  EXPECT_EQ(output.find("domain " + d), std::string::npos) << node << " started anyway: " << output;
  // One line: the node's name, the file, the key and what is wrong.
  EXPECT_EQ(output.find('\n'), output.size() - 1) << node << " said: " << output;
}

bool log_has(const std::string& path, const std::string& text) {
  return read_file(path).find(text) != std::string::npos;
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
  const std::string rate = write_file(dir, "controller_rate.yaml",
                                      "model_file: " + std::string(ROVSIM_SOURCE_DIR) +
                                          "/config/paper/vehicle.yaml\nrate_hz: -5\n");
  expect_rejected("rov_controller", rate,
                  "controller_rate.yaml: key 'rate_hz': must be > 0, got -5");
  const std::string physics =
      write_file(dir, "plant_rate.yaml",
                 "vehicle_file: " + std::string(ROVSIM_SOURCE_DIR) +
                     "/config/paper/vehicle.yaml\nrates: {physics_hz: -1000}\n");
  expect_rejected("rov_plant", physics, "key 'rates.physics_hz': must be > 0, got -1000");
}

// A recorder lead longer than the writers' history could lose samples: refused, named.
TEST(BadInputTest, RecorderLeadBeyondTheWritersHistoryIsRefused) {
  const std::string dir = fresh_dir("bad_recorder_lead");
  const std::string plant =
      write_file(dir, "plant.yaml",
                 "vehicle_file: " + std::string(ROVSIM_SOURCE_DIR) +
                     "/config/paper/vehicle.yaml\nlockstep: {recorder_lead_s: 10}\n");
  expect_rejected("rov_plant", plant,
                  "key 'lockstep.recorder_lead_s': must be below 1024 state periods");
}

// A CPU list that is not one, or names a CPU this machine does not give the process, is refused
// before anything starts: from the file with its key named, from --cpus with the option named.
TEST(BadInputTest, CpusThisProcessMayNotUseAreNamed) {
  const std::string dir = fresh_dir("bad_cpus");
  for (int i = 0; i < 5; ++i) {
    const std::string name = kConfigs[i];
    const std::string base = relocated(name);
    const std::string shipped_key = "cpus: \"\"";
    const std::size_t at = base.find(shipped_key);
    ASSERT_NE(at, std::string::npos) << name << ".yaml has no cpus key";
    auto with_cpus = [&](const std::string& value) {
      return std::string(base).replace(at, shipped_key.size(), "cpus: \"" + value + "\"");
    };
    const std::string absent = write_file(dir, name + "_cpu.yaml", with_cpus("1023"));
    expect_rejected(kNodes[i], absent,
                    name + "_cpu.yaml: key 'cpus': CPU 1023 is not one this process may run on");
    const std::string malformed = write_file(dir, name + "_list.yaml", with_cpus("0-x"));
    expect_rejected(kNodes[i], malformed, "key 'cpus': '0-x' is not a CPU list");
  }
  std::string output;
  const ExitStatus status = run_to_exit(
      binary("rov_plant"),
      {"--config", kScenario + "plant.yaml", "--domain", "62", "--cpus", "1023"}, output);
  EXPECT_TRUE(status.exited && status.code == 2) << output;
  EXPECT_NE(output.find("rov_plant: --cpus 1023: CPU 1023 is not one this process may run on"),
            std::string::npos)
      << output;
}

// A negative mass in the vehicle file is named with that file's path.
TEST(BadInputTest, NegativeMassInVehicleFileIsNamed) {
  const std::string dir = fresh_dir("bad_mass");
  std::string vehicle = read_file(std::string(ROVSIM_SOURCE_DIR) + "/config/paper/vehicle.yaml");
  vehicle.replace(vehicle.find("mass_kg: 2500"), 13, "mass_kg: -2500");
  const std::string vehicle_path = write_file(dir, "vehicle.yaml", vehicle);
  const std::string plant = write_file(dir, "plant.yaml", "vehicle_file: vehicle.yaml\n");
  expect_rejected("rov_plant", plant,
                  vehicle_path + ": key 'mass_kg': must be in [1e-06, 1e+06], got -2500");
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

// Every rate above what this machine can honour is refused, naming its own key (state_hz: 1e9
// used to be blamed on lockstep.recorder_lead_s), and so is a physics rate that is no whole
// multiple of the state rate.
TEST(BadInputTest, RatesBeyondTheirBoundsAreNamed) {
  const std::string dir = fresh_dir("bad_rates");
  struct RateCase {
    const char* node;
    const char* config;
    const char* section;
    const char* value;
    const char* expected;
  };
  const RateCase cases[] = {
      {"rov_plant", "plant", "rates", "{physics_hz: 1e9}",
       "plant.yaml: key 'rates.physics_hz': must be <= 10000 Hz"},
      {"rov_plant", "plant", "rates", "{state_hz: 1e9}",
       "plant.yaml: key 'rates.state_hz': must be <= 1000 Hz"},
      {"rov_plant", "plant", "rates", "{physics_hz: 1000, state_hz: 300}",
       "plant.yaml: key 'rates.physics_hz': must be a whole multiple of state_hz"},
      {"rov_controller", "controller", "rate_hz", "1e9",
       "controller.yaml: key 'rate_hz': must be <= 1000 Hz"},
      {"rov_allocator", "allocator", "rate_hz", "1e9",
       "allocator.yaml: key 'rate_hz': must be <= 1000 Hz"},
      {"rov_disturbance", "disturbance", "rate_hz", "1e9",
       "disturbance.yaml: key 'rate_hz': must be <= 1000 Hz"},
      {"rov_monitor", "monitor", "display_hz", "1e9",
       "monitor.yaml: key 'display_hz': must be <= 30 Hz"},
  };
  for (const RateCase& c : cases) {
    const std::string path = scenario_copy(dir, c.config, c.section, c.value);
    expect_rejected(c.node, path, c.expected, 100);
  }
}

// Waves over a seabed that is above the surface under the origin are refused naming the
// disturbance's seabed_file key and the seabed file (the dispersion relation took such a depth as
// deep water, or threw with no key named).
TEST(BadInputTest, WavesOverASeabedAboveTheSurfaceAreRefused) {
  const std::string dir = fresh_dir("bad_wave_depth");
  const std::string seabed = write_file(dir, "dry.yaml", "kind: flat\ndepth_m: -5\n");
  const std::string path = scenario_copy(dir, "disturbance", "seabed_file", "\"" + seabed + "\"");
  expect_rejected("rov_disturbance", path,
                  "disturbance.yaml: key 'seabed_file': " + seabed +
                      ": the seabed under the origin is at -5.000000 m, not below the surface",
                  100);
}

// A start no vehicle could have is refused with its key, before anything starts (issue 18 found
// that an initial speed of 1e308 m/s, a position of 1e308 m and a thruster time constant of
// 1e308 s each started the plant).
TEST(BadInputTest, PhysicallyImpossibleStartIsRefused) {
  const std::string dir = fresh_dir("bad_start");
  const std::pair<const char*, const char*> cases[][2] = {
      {{"initial", "{eta: [1e308, 0, 0, 0, 0, 0]}"},
       {"key 'initial.eta': x, y, z must be within ±10000 m", ""}},
      {{"initial", "{nu: [1e308, 0, 0, 0, 0, 0]}"},
       {"key 'initial.nu': u, v, w must be within ±10 m/s", ""}},
      {{"initial", "{nu: [0, 0, 0, 0, 0, 50]}"},
       {"key 'initial.nu': p, q, r must be within ±10 rad/s", ""}},
      {{"initial", "{eta: [0, 0, 0, 0, 0, 7]}"},
       {"key 'initial.eta': φ, θ, ψ must be within ±π rad", ""}},
      {{"thruster_time_constant_s", "1e308"},
       {"key 'thruster_time_constant_s': must be in [0, 10], got 1e+308", ""}},
  };
  for (const auto& c : cases) {
    expect_rejected("rov_plant", scenario_copy(dir, "plant", c[0].first, c[0].second), c[1].first,
                    100);
  }
}

// A vehicle file that is empty, or lists no thrusters, is refused by every process that reads it
// (it used to fall back silently to the built-in layout).
TEST(BadInputTest, EmptyThrusterLayoutIsRefused) {
  const std::string dir = fresh_dir("bad_layout");
  const std::string empty = write_file(dir, "empty_vehicle.yaml", "# nothing here\n");
  const std::string none = write_file(dir, "no_thrusters.yaml", "thrusters: []\n");
  const char* readers[][2] = {{"plant", "vehicle_file"},
                              {"allocator", "vehicle_file"},
                              {"controller", "model_file"},
                              {"disturbance", "vehicle_file"},
                              {"monitor", "vehicle_file"}};
  for (const auto& [node, key] : readers) {
    const std::string binary_name = std::string("rov_") + node;
    expect_rejected(
        binary_name, scenario_copy(dir, node, key, empty),
        empty + ": key 'thrusters': missing: a vehicle file lists its 4 to 16 thrusters", 100);
    expect_rejected(binary_name, scenario_copy(dir, node, key, none),
                    none + ": key 'thrusters': expected 4 to 16 thrusters, got 0", 100);
  }
}

// A directory given as --config (or as a file the config names) is refused as a directory.
TEST(BadInputTest, DirectoryAsConfigIsRefusedAsSuch) {
  const std::string dir = fresh_dir("bad_config_dir");
  for (const char* node : kNodes) {
    expect_rejected(node, dir, dir + ": is a directory, not a YAML file", 100);
  }
  expect_rejected("rov_plant", scenario_copy(dir, "plant", "vehicle_file", dir),
                  dir + ": is a directory, not a YAML file", 100);
}

// The plant alone, fed by a rogue writer: a 6 kN command is clamped to its limit (5000 N
// delivered, exactly, and counted in the state); a 50 kN command (beyond thrust_reject_factor
// 2 × 5000 N) and a 6 m/s current (beyond input_bounds.current_m_s) are dropped and counted,
// and no state ever shows more than 5000 N on any thruster.
TEST(BadInputTest, RogueThrustIsLimitedByTheVehicle) {
  const std::string dir = fresh_dir("rogue_thrust");
  ProcessGroup group;
  // The test writes each command once and holds it: a failsafe longer than the test, or the
  // plant would apply zero thrust 0.2 s after each (docs/failsafes-and-restarts.md "Failsafes").
  const std::string plant_yaml = scenario_copy(dir, "plant", "failsafe", "{timeout_s: 60}");
  const int plant = group.start(binary("rov_plant"), {"--config", plant_yaml, "--domain", "101"},
                                dir + "/plant.log");
  DdsSettings settings;
  settings.domain_id = 101;
  DdsParticipant participant(settings, "bad_input_test");
  Latest<msg::VehicleState> latest_state;
  std::mutex peak_mutex;
  ThrustVector peak = ThrustVector::Zero(8);  // [N] largest |thrust| of any state, per thruster
  TopicReader<msg::VehicleStatePubSubType> states(
      participant, topics::kState, TopicQos::kLoop, [&](const msg::VehicleState& s) {
        {
          std::lock_guard<std::mutex> lock(peak_mutex);
          for (int i = 0; i < peak.size(); ++i) {
            peak[i] = std::max(peak[i], std::abs(s.thrust()[i]));
          }
        }
        latest_state.set(s);
      });
  TopicWriter<msg::ThrusterCommandPubSubType> thrust(participant, topics::kThrustCommand,
                                                     TopicQos::kLoop);
  TopicWriter<msg::DisturbancePubSubType> disturbance(participant, topics::kDisturbance,
                                                      TopicQos::kLoop);
  ASSERT_TRUE(eventually([&] { return thrust.matched() > 0 && disturbance.matched() > 0; }))
      << read_file(dir + "/plant.log");

  msg::Disturbance calm, torrent;
  torrent.current_ned()[0] = 6.0;  // [m/s]
  msg::ThrusterCommand over = paper_thrust_command(), rogue = paper_thrust_command(),
                       marker = paper_thrust_command();
  over.thrust()[0] = 6000.0;    // within 2 × 5000 N: clamped
  rogue.thrust()[1] = 50000.0;  // beyond: dropped, thruster 1's 6 kN stays held
  rogue.thrust()[0] = 6000.0;
  marker.thrust()[0] = 6000.0;
  marker.thrust()[2] = 100.0;
  msg::VehicleState state;
  // Written until the plant has it: the loop's readers are best-effort, and a sample written
  // in the instant between the writer's match and the reader's is not delivered.
  EXPECT_TRUE(eventually([&] {
    disturbance.write(calm);
    thrust.write(over);
    return latest_state.get(state) && state.running() && state.thrust_clamped_steps() > 0;
  })) << read_file(dir + "/plant.log");
  EXPECT_EQ(state.thrust()[0], 5000.0) << "a 6 kN command delivers exactly max_forward_n";

  constexpr int kRogue = 20;
  // Paced (a rate, not a wait): the plant's loop reader keeps only the newest sample.
  for (int k = 0; k < kRogue; ++k) {
    thrust.write(rogue);
    disturbance.write(torrent);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  thrust.write(marker);
  disturbance.write(calm);
  // Samples of one writer arrive in order: once the marker is in, every rogue one was handled.
  EXPECT_TRUE(eventually([&] { return latest_state.get(state) && state.thrust()[2] == 100.0; }));
  EXPECT_EQ(state.thrust()[0], 5000.0);
  {
    std::lock_guard<std::mutex> lock(peak_mutex);
    EXPECT_EQ(peak.maxCoeff(), 5000.0) << peak.transpose();
    EXPECT_EQ(peak[1], 0.0) << "a 50 kN command reached the physics";
  }

  group.stop_all();
  EXPECT_EQ(group.status(plant).code, 0);
  const std::string log = read_file(dir + "/plant.log");
  EXPECT_NE(log.find("dropped a sample on rovsim/thrust_cmd: thrust beyond thrust_reject_factor"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("dropped a sample on rovsim/disturbance: current beyond"), std::string::npos)
      << log;
  EXPECT_NE(log.find("dropped samples: thrust_cmd " + std::to_string(kRogue) + ", disturbance " +
                     std::to_string(kRogue)),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("thrust clamped to the thrusters' limits in "), std::string::npos) << log;
}

// The allocator alone: a 1e9 N wrench (beyond wrench_reject_factor × what the thrusters can
// produce) is dropped and counted and never allocated; the good commands around it are.
TEST(BadInputTest, RogueWrenchIsRefusedByTheAllocator) {
  const std::string dir = fresh_dir("rogue_wrench");
  ProcessGroup group;
  const int allocator = group.start(binary("rov_allocator"),
                                    {"--config", kScenario + "allocator.yaml", "--domain", "102"},
                                    dir + "/allocator.log");
  DdsSettings settings;
  settings.domain_id = 102;
  DdsParticipant participant(settings, "bad_input_test");
  std::mutex mutex;
  double peak_request = 0.0;  // [N] largest |requested surge| the allocator answered
  Latest<msg::ThrusterCommand> latest_thrust;
  TopicReader<msg::ThrusterCommandPubSubType> thrusts(
      participant, topics::kThrustCommand, TopicQos::kLoop, [&](const msg::ThrusterCommand& s) {
        {
          std::lock_guard<std::mutex> lock(mutex);
          peak_request = std::max(peak_request, std::abs(s.requested_wrench()[0]));
        }
        latest_thrust.set(s);
      });
  TopicWriter<msg::WrenchCommandPubSubType> wrench(participant, topics::kWrenchCommand,
                                                   TopicQos::kLoop);
  ASSERT_TRUE(eventually([&] { return wrench.matched() > 0 && thrusts.matched() > 0; }))
      << read_file(dir + "/allocator.log");

  msg::WrenchCommand good, rogue, marker;
  good.tau()[0] = 1000.0;
  rogue.tau()[0] = 1e9;
  marker.tau()[1] = 500.0;
  msg::ThrusterCommand out;
  EXPECT_TRUE(eventually([&] {
    wrench.write(good);  // until answered: see RogueThrustIsLimitedByTheVehicle
    return latest_thrust.get(out) && out.requested_wrench()[0] > 0;
  })) << read_file(dir + "/allocator.log");
  constexpr int kRogue = 20;
  for (int k = 0; k < kRogue; ++k) {  // paced like the plant's: the reader keeps the newest
    wrench.write(rogue);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  wrench.write(marker);
  EXPECT_TRUE(eventually([&] { return latest_thrust.get(out) && out.requested_wrench()[1] > 0; }));
  {
    std::lock_guard<std::mutex> lock(mutex);
    EXPECT_EQ(peak_request, 1000.0) << "a 1e9 N wrench was allocated";
  }

  group.stop_all();
  EXPECT_EQ(group.status(allocator).code, 0);
  const std::string log = read_file(dir + "/allocator.log");
  EXPECT_NE(log.find("dropped a sample on rovsim/wrench_cmd: wrench beyond wrench_reject_factor"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("dropped samples: wrench " + std::to_string(kRogue)), std::string::npos)
      << log;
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
  EXPECT_TRUE(eventually([&] { return log_has(dir + "/plant.log", "holding t = 0: waiting for"); }))
      << read_file(dir + "/plant.log");

  msg::Disturbance calm;
  msg::ThrusterCommand good = paper_thrust_command();
  msg::ThrusterCommand corrupt = paper_thrust_command();
  good.thrust()[0] = 1000.0;
  corrupt.thrust()[2] = std::numeric_limits<double>::quiet_NaN();
  corrupt.thrust()[3] = std::numeric_limits<double>::infinity();
  msg::VehicleState state;
  // Good samples until the plant runs: then its readers have matched ours, and none of the
  // counted samples below can fall in the instant between the two matches (best-effort).
  EXPECT_TRUE(eventually([&] {
    disturbance.write(calm);
    thrust.write(good);
    return latest_state.get(state) && state.running();
  })) << read_file(dir + "/plant.log");
  // Paced (a rate, not a wait): the plant's loop reader keeps only the newest sample, and the
  // count below needs each one to reach it.
  for (int k = 0; k < 100; ++k) {
    disturbance.write(calm);
    thrust.write(k % 2 == 0 ? good : corrupt);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_TRUE(eventually([&] { return latest_state.get(state) && state.nu()[0] > 0.0; }));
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
