// The five real processes over Fast DDS run a shortened paper scenario in real time.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/integration/process_group.h"

namespace rovsim::testing {
namespace {

const std::string kScenario = std::string(ROVSIM_SOURCE_DIR) + "/config/paper/";

// Spiral dive, ASM, 800 N: the summary meets issue 2's bounds and every topic was recorded.
TEST(ClosedLoopDdsTest, FiveProcessesTrackTheSpiral) {
  constexpr double kDuration = 15.0;  // [s] sim time: 10 s settling, 5 s scored
  const std::string domain = "61";
  const std::string dir = fresh_dir("closed_loop");
  ProcessGroup group;
  // Started in an order that is not the data flow's, on purpose.
  group.start(binary("rov_controller"),
              {"--config", kScenario + "controller.yaml", "--domain", domain},
              dir + "/controller.log");
  group.start(binary("rov_allocator"),
              {"--config", kScenario + "allocator.yaml", "--domain", domain},
              dir + "/allocator.log");
  const int monitor = group.start(binary("rov_monitor"),
                                  {"--config", kScenario + "monitor.yaml", "--domain", domain,
                                   "--duration", std::to_string(kDuration), "--timeout", "120",
                                   "--summary", dir + "/summary.json", "--csv", dir + "/csv"},
                                  dir + "/monitor.log");
  group.start(binary("rov_disturbance"),
              {"--config", kScenario + "disturbance.yaml", "--domain", domain},
              dir + "/disturbance.log");
  group.start(binary("rov_plant"), {"--config", kScenario + "plant.yaml", "--domain", domain},
              dir + "/plant.log");

  const ExitStatus monitor_exit = group.wait(monitor, 150.0);
  group.stop_all();
  ASSERT_TRUE(monitor_exit.exited) << read_file(dir + "/monitor.log");
  ASSERT_EQ(monitor_exit.code, 0) << read_file(dir + "/monitor.log");
  for (int i = 0; i < 5; ++i) {
    EXPECT_TRUE(group.status(i).exited && group.status(i).code == 0)
        << "process " << i << " did not stop cleanly on SIGINT";
  }

  const nlohmann::json summary = nlohmann::json::parse(read_file(dir + "/summary.json"));
  SCOPED_TRACE(summary.dump(2));
  for (const char* axis : {"x", "y", "z"}) {
    EXPECT_LE(summary["max_rel_error_pct"][axis].get<double>(), 1.0) << axis;
  }
  EXPECT_LE(summary["peak_thrust_n"].get<double>(), 5000.0);
  EXPECT_EQ(summary["controller"], "asm");
  EXPECT_EQ(summary["disturbance"], "medium");
  // 200 Hz over 15 s is 3000 states; at least 95 % must be in the record.
  EXPECT_GE(summary["samples"]["state"].get<int>(), 0.95 * 200 * kDuration);
  EXPECT_GE(summary["samples"]["controller_status"].get<int>(), 0.90 * 200 * kDuration);
  EXPECT_GE(summary["samples"]["thrust_cmd"].get<int>(), 0.90 * 200 * kDuration);
  EXPECT_GE(summary["samples"]["disturbance"].get<int>(), 0.90 * 50 * kDuration);
  // Every process reports its achieved rate when it stops.
  EXPECT_NE(read_file(dir + "/plant.log").find("Hz achieved"), std::string::npos);
  EXPECT_NE(read_file(dir + "/csv/state.csv").find("seq,sim_time"), std::string::npos);
}

}  // namespace
}  // namespace rovsim::testing
