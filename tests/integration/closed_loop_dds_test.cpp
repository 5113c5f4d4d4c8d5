// The five real processes over Fast DDS run a shortened paper scenario in real time.
#include <algorithm>
#include <cstdio>
#include <regex>
#include <set>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/integration/inject_test_support.h"
#include "tests/integration/process_group.h"

namespace rovsim::testing {
namespace {

const std::string kScenario = std::string(ROVSIM_SOURCE_DIR) + "/config/paper/";

// Samples of `table` that repeat the `key` column of an earlier one: what a failsafe publishes
// (the controller resends its last status, the allocator commands zero thrust with the last
// wrench's sim time and state_seq, at every tick while tripped). `nonzero_thrust`: how many of
// them command thrust (f1…fN) other than zero, which no failsafe sample does.
struct Repeats {
  int count = 0;
  int nonzero_thrust = 0;
};
Repeats repeats(const CsvTable& table, const std::string& key) {
  Repeats r;
  std::set<std::string> seen;
  const int thrusters = thrust_columns(table);
  for (std::size_t row = 0; row < table.rows(); ++row) {
    if (seen.insert(table.text(row, key)).second) continue;
    ++r.count;
    for (int i = 1; i <= thrusters; ++i) {
      if (table.number(row, "f" + std::to_string(i)) != 0.0) {
        ++r.nonzero_thrust;
        break;
      }
    }
  }
  return r;
}

// The number in "failsafe: N trips" of a process's closing log line; -1 if absent.
int failsafe_trips(const std::string& log) {
  std::smatch m;
  return std::regex_search(log, m, std::regex("failsafe: ([0-9]+) trips")) ? std::stoi(m[1]) : -1;
}

// "failsafe: N trips, M zero-thrust commands" of the allocator's closing line; -1 if absent.
long zero_thrust_commands(const std::string& log) {
  std::smatch m;
  return std::regex_search(log, m, std::regex("trips, ([0-9]+) zero-thrust commands"))
             ? std::stol(m[1])
             : -1;
}

// Spiral dive, ASM, 800 N: the summary meets issue 2's bounds, every topic was recorded, and
// every state was answered in time.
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
  // Scored on its own, not by the monitor: the plant's pose (state.csv) against the paper's
  // spiral written out again in the tests, over the scored window 10-15 s. Measured 0.071-0.073 %
  // (x; y 0.022, z 0.027) in five runs; the bound is 3x that.
  const CsvTable state = CsvTable::read(dir + "/csv/state.csv");
  const double tracked = spiral_tracking_record(state).max_pct(10.0, kDuration);
  const double delivered_peak = peak_delivered_thrust(state);
  EXPECT_LE(tracked, 0.22);
  // The monitor's score agrees with it (the same pose; measured equal to 4 digits), and stays
  // inside issue 2's 1 % bar.
  double worst_scored = 0.0;
  for (const char* axis : {"x", "y", "z"}) {
    worst_scored = std::max(worst_scored, summary["max_rel_error_pct"][axis].get<double>());
    EXPECT_LE(summary["max_rel_error_pct"][axis].get<double>(), 1.0) << axis;
  }
  std::printf("tracking from state.csv %.4f %% (monitor %.4f %%), delivered peak %.0f N\n", tracked,
              worst_scored, delivered_peak);
  EXPECT_NEAR(worst_scored, tracked, 0.05 * tracked);
  // The thrust the plant delivered (state.csv f1-f8), not the allocator's already clamped
  // command: within the 5000 N limit, and the start-up transient reached it (measured 5000 N).
  EXPECT_LE(delivered_peak, 5000.0);
  EXPECT_GT(delivered_peak, 2500.0);
  EXPECT_LE(summary["peak_thrust_n"].get<double>(), 5000.0);
  EXPECT_EQ(summary["controller"], "asm");
  EXPECT_EQ(summary["disturbance"], "medium");
  // 200 Hz over 15 s is 3000 states (t = 0.005 … 15 s); at least 95 % must be in the record.
  const int states = summary["samples"]["state"].get<int>();
  EXPECT_GE(states, 0.95 * 200 * kDuration);
  EXPECT_GE(summary["samples"]["disturbance"].get<int>(), 0.90 * 50 * kDuration);
  // The chain is event-driven (issue 10): the controller answers every state in its reader
  // callback, the allocator every wrench in its own, so each scored state has its status and
  // its thrust command (both carry the state's sim time, so they fall in the same window).
  // Tolerance 1: a loop reader is KEEP_LAST 1, so a state that reached the controller while
  // its callback still ran on the previous one would replace it unanswered; measured 0 in
  // every run (3000 = 3000 = 3000).
  // A machine that stalls past the 0.2 s failsafe timeout (once 0.28 s: 16 extra samples) trips
  // the controller's and the allocator's failsafes, which resend the last answer at every tick
  // while tripped: such repeats are answers to no new state, so they are counted apart, and
  // allowed only when the process logged a trip (the allocator also counts its zero-thrust
  // commands, and each repeat must be one). A process that answered a state twice without a
  // trip, or repeated a command with thrust in it, still fails here.
  const Repeats status_repeats =
      repeats(CsvTable::read(dir + "/csv/controller_status.csv"), "sim_time");
  const Repeats thrust_repeats = repeats(CsvTable::read(dir + "/csv/thrust_cmd.csv"), "state_seq");
  const std::string controller_log = read_file(dir + "/controller.log");
  const std::string allocator_log = read_file(dir + "/allocator.log");
  std::printf(
      "failsafe trips: controller %d, allocator %d (%ld zero-thrust commands); repeated "
      "samples: status %d, thrust %d\n",
      failsafe_trips(controller_log), failsafe_trips(allocator_log),
      zero_thrust_commands(allocator_log), status_repeats.count, thrust_repeats.count);
  if (failsafe_trips(controller_log) == 0) {
    EXPECT_EQ(status_repeats.count, 0) << controller_log;
  }
  EXPECT_LE(thrust_repeats.count, zero_thrust_commands(allocator_log)) << allocator_log;
  EXPECT_EQ(thrust_repeats.nonzero_thrust, 0);
  EXPECT_NEAR(summary["samples"]["controller_status"].get<int>() - status_repeats.count, states, 1);
  EXPECT_NEAR(summary["samples"]["thrust_cmd"].get<int>() - thrust_repeats.count, states, 1);
  // Every wrench command allocated (before: 4676 of 6019, the rest overwritten between ticks).
  EXPECT_EQ(summary["samples"]["thrust_cmd"].get<int>() - thrust_repeats.count,
            summary["samples"]["wrench_cmd"].get<int>());
  // Every thrust command matched to the state it answers by state_seq.
  EXPECT_EQ(summary["loop_latency_ms"]["matched"], summary["samples"]["thrust_cmd"]);
  // The plant applies, over each step, the thrust answering the state that opened it: the
  // feature itself. Before the chain was event-driven most steps applied the previous answer
  // (one period late), so a fraction far above one half can only come from it. How close to 1
  // it gets is a wall-clock figure, a benchmark's (issue 10's bar, 99 %: scripts/benchmark):
  // measured 0.997-0.9997 on this 2-core machine beside other builds, and 0.978-0.979 when the
  // machine was slow (2026-12-15 and 2026-12-21), so the test does not hold it to 0.99.
  EXPECT_GE(summary["on_time_fraction"].get<double>(), 0.9);
  // Every process reports its achieved rate when it stops; the plant also its on-time steps.
  EXPECT_NE(read_file(dir + "/plant.log").find("Hz achieved"), std::string::npos);
  EXPECT_NE(read_file(dir + "/plant.log").find("applied the thrust answering the state"),
            std::string::npos);
  EXPECT_NE(read_file(dir + "/csv/state.csv").find("seq,sim_time"), std::string::npos);
}

}  // namespace
}  // namespace rovsim::testing
