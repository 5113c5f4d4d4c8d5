// Processes of the loop killed with SIGKILL and started again with their same command line, in
// real time (domains 175-179).
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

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

// [s] sim time by which the start-up transient is over (the monitor's tracking error is 0.17 %
// at 5.6 s of a plain run, 11 % at 2.7 s): a process killed from here on is killed in a loop
// that tracks, and the record need not run on for 10 s first.
constexpr double kSettledAt = 5.0;

// Rows of `table` with from < sim_time <= to.
int rows_between(const CsvTable& table, double from, double to) {
  int n = 0;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    const double t = table.number(r, "sim_time");
    n += t > from && t <= to;
  }
  return n;
}

// Issue 8's deaf allocator: rov_allocator killed (at 12 s in the issue; when does not matter to
// the bug, so here once the loop tracks); while it is gone two rov_monitor echo runs die early
// (SIGPIPE from `head`, then timeout's SIGTERM); 1 s later the allocator is started again.
// Before the fix (no Fast DDS shared-memory transport, common/dds_participant.cpp) it logged 0
// allocations for the rest of the run in 5 runs of 5: the controller's writer kept delivering
// into the orphaned SHM port. Now it allocates again and the monitor records it, over the 6 s
// after the restart (the run is stopped then).
TEST(RestartTest, AllocatorRestartedAfterDyingEchoesAllocatesAgain) {
  constexpr double kKillAt = kSettledAt;  // [s] sim time
  constexpr double kRecordAfterS = 6.0;   // [s] of sim time recorded after the restart
  LoopOptions options;
  options.domain = 175;
  options.duration_s = 120.0;  // an upper bound: stopped kRecordAfterS after the restart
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
  const ExitStatus monitor = loop.finish_at(restarted_at + kRecordAfterS, 90.0);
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

// The plant killed at 5 s and started again 2 s later with its same command line: it
// continues the run from its checkpoint (sim time and pose go on, no jump over 0.1 m), the
// loop tracks again within 2 % within 5 s, and the monitor's summary reports the outage and
// any rewind. Measured: resumed 10 ms (two states) back, a 10 mm step back along the path.
TEST(RestartTest, ARestartedPlantContinuesTheRun) {
  constexpr double kKillAt = kSettledAt;  // [s] sim time
  LoopOptions options;
  options.domain = 176;
  options.duration_s = 14.0;  // the plant resumes near 5 s: scored from 10 s, 4 s of it
  LiveLoop loop("restart_plant", options);
  ASSERT_TRUE(loop.wait_for_sim_time(kKillAt, 60.0)) << loop.log("plant");
  loop.kill("plant");
  std::this_thread::sleep_for(std::chrono::seconds(2));  // the outage the summary must show
  loop.restart("plant");
  const ExitStatus monitor = loop.finish(90.0);
  ASSERT_TRUE(monitor.exited && monitor.code == 0) << loop.log("monitor");
  const std::string restarted = loop.log("plant.restarted");
  EXPECT_NE(restarted.find("resuming the run"), std::string::npos) << restarted;

  // "resuming the run that … left 2.0 s ago (…): t = 9.435 s, …"
  const auto at = restarted.find("): t = ");
  ASSERT_NE(at, std::string::npos) << restarted;
  const double resumed_from = std::strtod(restarted.c_str() + at + 7, nullptr);
  // The record in order of arrival: how far sim time went back, how far the pose moved.
  const CsvTable state = loop.csv("state");
  double largest_step_m = 0.0, back_s = 0.0;
  for (std::size_t r = 1; r < state.rows(); ++r) {
    const double dt = state.number(r, "sim_time") - state.number(r - 1, "sim_time");
    double step = 0.0;
    for (const char* c : {"x", "y", "z"}) {
      const double d = state.number(r, c) - state.number(r - 1, c);
      step += d * d;
    }
    largest_step_m = std::max(largest_step_m, std::sqrt(step));
    back_s = std::max(back_s, -dt);
  }
  const TrackingRecord tracking = spiral_tracking_record(state);
  const double end = tracking.end();
  std::printf(
      "plant resumed from t = %.3f s (sim time went back %.3f s); largest pose step between "
      "states %.4f m; max rel err %.3f %% from 5 s after the restart to t = %.3f s\n",
      resumed_from, back_s, largest_step_m, tracking.max_pct(resumed_from + 5.0, end), end);
  EXPECT_GT(resumed_from, kKillAt - 0.1) << "the run did not continue: t went back to 0?";
  EXPECT_LE(resumed_from, kKillAt + 1.0);
  EXPECT_LE(back_s, 0.1);  // at most the checkpoint period's states are replayed
  EXPECT_LE(largest_step_m, 0.1);
  EXPECT_GE(end, options.duration_s - 0.01);
  EXPECT_LE(tracking.max_pct(resumed_from + 5.0, end), 2.0);

  const nlohmann::json summary = nlohmann::json::parse(read_file(loop.dir() + "/summary.json"));
  SCOPED_TRACE(summary.dump(2));
  const nlohmann::json& record = summary["record"];
  EXPECT_EQ(record["resets"].size(), 0u);  // a rewind of a few states is possible, not a reset
  bool state_outage = false;
  for (const auto& o : record["outages"]) {
    state_outage = state_outage || (o["topic"] == "state" && o["gap_s"].get<double>() >= 1.5);
  }
  EXPECT_TRUE(state_outage);
  EXPECT_NE(loop.log("monitor").find("outage of state"), std::string::npos);
}

// A monitor killed and started again records from where it joins (the writers keep 1024
// samples, about 5 s: killed at 7 s it misses the first 2 s), and its summary says that the
// record starts late.
TEST(RestartTest, ARestartedMonitorSaysItsRecordStartsLate) {
  LoopOptions options;
  options.domain = 177;
  options.duration_s = 9.0;  // 2 s of record after the restart
  LiveLoop loop("restart_monitor", options);
  ASSERT_TRUE(loop.wait_for_sim_time(7.0, 60.0)) << loop.log("plant");
  loop.kill("monitor");
  loop.restart("monitor");
  const ExitStatus monitor = loop.finish(90.0);
  ASSERT_TRUE(monitor.exited && monitor.code == 0) << loop.log("monitor.restarted");
  const nlohmann::json summary = nlohmann::json::parse(read_file(loop.dir() + "/summary.json"));
  SCOPED_TRACE(summary.dump(2));
  EXPECT_TRUE(summary["record"]["starts_late"].get<bool>());
  EXPECT_GT(summary["record"]["starts_at_s"].get<double>(), 1.0);
  EXPECT_NE(loop.log("monitor.restarted").find("the record starts late"), std::string::npos);
}

// The disturbance generator killed at 5 s and started again 1 s later with its same command
// line: its samples resume (from the sim time of the state it reads, not from 0), the plant
// held the last disturbance meanwhile, and the loop tracks within 2 % from 5 s after.
TEST(RestartTest, ARestartedDisturbanceGeneratorResumes) {
  constexpr double kKillAt = kSettledAt;  // [s] sim time
  LoopOptions options;
  options.domain = 178;
  options.duration_s = 14.0;  // restarted near 6 s: scored from 11 s, 3 s of it
  LiveLoop loop("restart_disturbance", options);
  ASSERT_TRUE(loop.wait_for_sim_time(kKillAt, 60.0)) << loop.log("plant");
  loop.kill("disturbance");
  std::this_thread::sleep_for(std::chrono::seconds(1));
  const double restarted_at = loop.sim_time();
  loop.restart("disturbance");
  const ExitStatus monitor = loop.finish(90.0);
  ASSERT_TRUE(monitor.exited && monitor.code == 0) << loop.log("monitor");

  const CsvTable disturbance = loop.csv("disturbance");
  double last_before = -1.0, first_after = 1e9;
  int after = 0;
  for (std::size_t r = 0; r < disturbance.rows(); ++r) {
    const double t = disturbance.number(r, "sim_time");
    if (t <= restarted_at) last_before = std::max(last_before, t);
    if (t > restarted_at) first_after = std::min(first_after, t), ++after;
  }
  const TrackingRecord tracking = spiral_tracking_record(loop.csv("state"));
  std::printf(
      "disturbance killed at t = %.3f s, restarted at %.3f s: first sample after it at "
      "%.3f s, %d samples to the end; max rel err %.3f %% from 5 s after\n",
      last_before, restarted_at, first_after, after,
      tracking.max_pct(restarted_at + 5.0, tracking.end()));
  EXPECT_GT(last_before, kKillAt - 1.0);
  EXPECT_LT(first_after, restarted_at + 2.0);  // it follows the plant's sim time at once
  // 50 Hz for the rest of the run, half of it at least (it waits for discovery first).
  EXPECT_GT(after, 25 * (options.duration_s - restarted_at));
  EXPECT_LE(tracking.max_pct(restarted_at + 5.0, tracking.end()), 2.0);
  EXPECT_NE(loop.log("disturbance.restarted").find("domain 178"), std::string::npos);
}

}  // namespace
}  // namespace rovsim::testing
