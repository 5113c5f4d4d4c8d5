// Processes of the loop killed with SIGKILL and started again with their same command line, in
// real time (domains 175-179).
#include <csignal>
#include <cstdio>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "tests/integration/inject_test_support.h"

namespace rovsim::testing {
namespace {

// "[rov_allocator] stopped: …; 1550 allocations, …" → 1550; -1 if absent.
long allocations(const std::string& log) {
  const std::string key = "; ";
  const auto at = log.find(" allocations,");
  if (at == std::string::npos) return -1;
  const auto from = log.rfind(key, at);
  return std::stol(log.substr(from + key.size(), at - from - key.size()));
}

// Rows of `table` with from < sim_time <= to.
int rows_between(const CsvTable& table, double from, double to) {
  int n = 0;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    const double t = table.number(r, "sim_time");
    n += t > from && t <= to;
  }
  return n;
}

// Issue 8's deaf allocator: rov_allocator killed at 12 s; while it is gone two rov_monitor echo
// runs die early (SIGPIPE from `head`, then timeout's SIGTERM); 1 s later the allocator is
// started again. Before the fix (no Fast DDS shared-memory transport, common/dds_participant.cpp)
// it logged 0 allocations for the rest of the run in 5 runs of 5: the controller's writer kept
// delivering into the orphaned SHM port. Now it allocates again and the monitor records it.
TEST(RestartTest, AllocatorRestartedAfterDyingEchoesAllocatesAgain) {
  constexpr double kKillAt = 12.0;  // [s] sim time, as in the issue
  LoopOptions options;
  options.domain = 175;
  options.duration_s = 24.0;
  LiveLoop loop("restart_allocator_echoes", options);
  ASSERT_TRUE(loop.wait_for_sim_time(kKillAt, 60.0)) << loop.log("plant");
  loop.kill("allocator");
  const std::string echo = binary("rov_monitor") + " echo %s --domain " +
                           std::to_string(loop.domain()) + " | grep -E '%s' | head -%d";
  char command[512];
  std::string output;
  std::snprintf(command, sizeof(command), ("timeout 3 " + echo).c_str(), "state",
                "^(sim_time|thrust|running)", 6);
  run_to_exit("/bin/sh", {"-c", command}, output, 10.0);
  std::snprintf(command, sizeof(command), ("timeout 2 " + echo).c_str(), "thrust_cmd",
                "^(sim_time|seq)", 4);
  run_to_exit("/bin/sh", {"-c", command}, output, 10.0);
  std::this_thread::sleep_for(std::chrono::seconds(1));  // the sequence: "1 s later"
  const double restarted_at = loop.sim_time();
  loop.restart("allocator");
  const ExitStatus monitor = loop.finish(90.0);
  ASSERT_TRUE(monitor.exited && monitor.code == 0) << loop.log("monitor");

  const long allocated = allocations(loop.log("allocator.restarted"));
  const CsvTable thrust = loop.csv("thrust_cmd"), state = loop.csv("state");
  const double end = state.number(state.rows() - 1, "sim_time");
  const int answered = rows_between(thrust, restarted_at + 1.0, end);
  const int states = rows_between(state, restarted_at + 1.0, end);
  std::printf(
      "restarted at t = %.3f s: %ld allocations; %d thrust commands for %d states from "
      "1 s after the restart to t = %.3f s\n",
      restarted_at, allocated, answered, states, end);
  EXPECT_GT(restarted_at, kKillAt);
  EXPECT_LT(restarted_at + 5.0, end) << "the run ended too soon after the restart";
  EXPECT_GT(allocated, 0) << loop.log("allocator.restarted");
  // Deaf, it would be 0. The controller answers most states in real time (every state once
  // issue 10's event-driven chain is in); half of them is far from 0 and safe from jitter.
  EXPECT_GT(answered, states / 2);
}

}  // namespace
}  // namespace rovsim::testing
