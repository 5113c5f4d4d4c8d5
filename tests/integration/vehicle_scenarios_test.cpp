// Vehicles from YAML over the real processes (issue 18, domains 84-86): each shipped scenario
// runs in lockstep and is scored against its own reference from the plant's pose, and a
// ten-thruster vehicle written to a temporary folder runs with no code of its own.
#include <cmath>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/integration/inject_test_support.h"
#include "tests/integration/process_group.h"
#include "vehicle/vehicle_file.h"

namespace rovsim::testing {
namespace {

const std::string kConfig = std::string(ROVSIM_SOURCE_DIR) + "/config/";
const char* kNodes[] = {"plant", "disturbance", "controller", "allocator"};

// The five processes of `scenario` (a folder) in lockstep on `domain` until duration_s of sim
// time; the record in dir/csv, the summary in dir/summary.json. Returns the monitor's exit.
ExitStatus run_lockstep(const std::string& scenario, const std::string& domain,
                        const std::string& dir, double duration_s) {
  ProcessGroup group;
  for (const char* node : kNodes) {
    group.start(
        binary(std::string("rov_") + node),
        {"--config", scenario + "/" + node + ".yaml", "--domain", domain, "--clock", "lockstep"},
        dir + "/" + node + ".log");
  }
  const int monitor =
      group.start(binary("rov_monitor"),
                  {"--config", scenario + "/monitor.yaml", "--domain", domain, "--clock",
                   "lockstep", "--duration", std::to_string(duration_s), "--timeout", "90", "--csv",
                   dir + "/csv", "--summary", dir + "/summary.json"},
                  dir + "/monitor.log");
  const ExitStatus status = group.wait(monitor, 100.0);
  group.stop_all();
  return status;
}

// What a record must show for `vehicle`: exactly its thrust columns in state.csv and thrust_cmd
// (f1..fN, sat1..satN), and no delivered thrust beyond any thruster's own limits.
void expect_thrust_within_limits(const std::string& dir, const VehicleDescription& vehicle) {
  const int n = vehicle.layout.count();
  const CsvTable state = CsvTable::read(dir + "/csv/state.csv");
  const CsvTable thrust = CsvTable::read(dir + "/csv/thrust_cmd.csv");
  ASSERT_GT(state.rows(), 0u);
  EXPECT_EQ(thrust_columns(state), n);
  EXPECT_EQ(thrust_columns(thrust), n);
  EXPECT_TRUE(thrust.has("sat" + std::to_string(n)));
  EXPECT_FALSE(thrust.has("sat" + std::to_string(n + 1)));
  for (std::size_t r = 0; r < state.rows(); ++r) {
    for (int i = 0; i < n; ++i) {
      const double f = state.number(r, "f" + std::to_string(i + 1));
      ASSERT_LE(f, vehicle.layout.thrusters[i].max_forward_n) << "row " << r << " f" << i + 1;
      ASSERT_GE(f, -vehicle.layout.thrusters[i].max_reverse_n) << "row " << r << " f" << i + 1;
    }
  }
}

// The scaled spiral of config/bluerov2*/controller.yaml, written out again: a = 1 m², b = 0.4 m²,
// v_z = 0.05 m/s, ω = 0.05π.
SpiralShape bluerov2_spiral() {
  SpiralShape s;
  s.radius_sq_base_m2 = 1.0;
  s.radius_sq_wave_m2 = 0.4;
  s.vertical_rate_m_s = 0.05;
  return s;
}

void run_shipped(const std::string& name, const std::string& domain) {
  const std::string dir = fresh_dir(name);
  const std::string scenario = kConfig + name;
  const ExitStatus status = run_lockstep(scenario, domain, dir, 30.0);
  ASSERT_TRUE(status.exited && status.code == 0) << read_file(dir + "/monitor.log");
  const VehicleDescription vehicle = VehicleDescription::load(scenario + "/vehicle.yaml");
  expect_thrust_within_limits(dir, vehicle);
  // Scored on the plant's pose (DESIGN.md §6) after the 10 s settle: issue 18's bar is 2 %.
  // Measured 1.60 % (heavy) and 1.65 % (six thrusters) with vehicle.yaml's T200 thruster dynamics
  // (0.87 % each with ideal thrusters; docs/thruster-dynamics.md), the initial offset's transient
  // aside.
  const CsvTable state = CsvTable::read(dir + "/csv/state.csv");
  const double tracked = spiral_tracking_record(state, bluerov2_spiral()).max_pct(10.0, 30.0);
  std::printf("%s: tracking from state.csv %.3f %%\n", name.c_str(), tracked);
  EXPECT_LE(tracked, 2.0);
  const nlohmann::json summary = nlohmann::json::parse(read_file(dir + "/summary.json"));
  EXPECT_EQ(summary["samples"]["state"], 6000);
  EXPECT_LE(summary["peak_thrust_n"].get<double>(), 51.4);
}

// Proves the BlueROV2 Heavy (eight T200, all DOF) follows its scaled spiral within 2 %.
TEST(VehicleScenariosTest, BlueRov2HeavyTracksItsSpiral) {
  run_shipped("bluerov2-heavy", "84");
}

// Proves the six-thruster BlueROV2, pitch left to its passive stability, follows its spiral within
// 2 % with six thrust columns in the record.
TEST(VehicleScenariosTest, SixThrusterBlueRov2TracksItsSpiral) {
  run_shipped("bluerov2", "85");
}

// Proves a new vehicle is YAML only: config/paper's files copied to a temporary folder beside a
// vehicle.yaml of ten thrusters (the paper's eight plus two lateral ones amidships, 3000 N each
// way) run the loop; every process reads the count from the file, the record has f1..f10, and the
// paper's spiral is tracked as with eight (≤ 0.22 %, the bound of ClosedLoopDdsTest).
TEST(VehicleScenariosTest, TenThrusterVehicleNeedsYamlOnly) {
  const std::string dir = fresh_dir("ten_thrusters");
  const std::string scenario = dir + "/scenario";
  std::filesystem::create_directories(scenario);
  for (const char* f : {"plant", "disturbance", "controller", "allocator", "monitor"}) {
    std::filesystem::copy_file(kConfig + "paper/" + f + ".yaml", scenario + "/" + f + ".yaml");
  }
  std::string vehicle = read_file(kConfig + "paper/vehicle.yaml");
  const std::string marker = "uncontrolled_dof:";
  vehicle.insert(vehicle.rfind(marker),
                 "  - {position: [0, 0.9, 0], direction: [0, 1, 0], max_forward_n: 3000, "
                 "max_reverse_n: 3000}\n"
                 "  - {position: [0, -0.9, 0], direction: [0, -1, 0], max_forward_n: 3000, "
                 "max_reverse_n: 3000}\n");
  vehicle.replace(vehicle.find("name: paper-rov"), 15, "name: ten-thrusters");
  std::ofstream(scenario + "/vehicle.yaml") << vehicle;
  const VehicleDescription loaded = VehicleDescription::load(scenario + "/vehicle.yaml");
  ASSERT_EQ(loaded.layout.count(), 10);

  const ExitStatus status = run_lockstep(scenario, "86", dir, 15.0);
  ASSERT_TRUE(status.exited && status.code == 0) << read_file(dir + "/monitor.log");
  expect_thrust_within_limits(dir, loaded);
  EXPECT_NE(read_file(dir + "/plant.log").find("ten-thrusters, 10 thrusters"), std::string::npos)
      << read_file(dir + "/plant.log");
  EXPECT_NE(read_file(dir + "/allocator.log").find("10 thrusters"), std::string::npos);
  const CsvTable state = CsvTable::read(dir + "/csv/state.csv");
  const double tracked = spiral_tracking_record(state).max_pct(10.0, 15.0);
  std::printf("ten thrusters: tracking from state.csv %.4f %%\n", tracked);
  EXPECT_LE(tracked, 0.22);
  // The lateral pair works: some state has thrust on thruster 9.
  double peak9 = 0.0;
  for (std::size_t r = 0; r < state.rows(); ++r) {
    peak9 = std::max(peak9, std::abs(state.number(r, "f9")));
  }
  EXPECT_GT(peak9, 1.0);
}

}  // namespace
}  // namespace rovsim::testing
