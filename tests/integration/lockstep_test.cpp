// clock: lockstep over the real processes: deterministic records, and a stall (never a run
// ahead) when a peer goes missing.
#include <signal.h>

#include <chrono>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "common/latest.h"
#include "common/topic_endpoints.h"
#include "tests/integration/process_group.h"

namespace rovsim::testing {
namespace {

const std::string kScenario = std::string(ROVSIM_SOURCE_DIR) + "/config/paper/";
const char* kTopics[] = {"state", "wrench_cmd", "thrust_cmd", "disturbance", "controller_status"};

// Starts the five processes in lockstep; the monitor stops after duration_s of sim time.
void run_lockstep(const std::string& domain, const std::string& dir, double duration_s) {
  ProcessGroup group;
  const std::vector<std::string> common = {"--domain", domain, "--clock", "lockstep"};
  auto args = [&](const std::string& name) {
    std::vector<std::string> a = {"--config", kScenario + name + ".yaml"};
    a.insert(a.end(), common.begin(), common.end());
    return a;
  };
  std::vector<std::string> monitor_args = args("monitor");
  for (const std::string& a : {std::string("--duration"), std::to_string(duration_s),
                               std::string("--timeout"), std::string("60"), std::string("--csv"),
                               dir + "/csv", std::string("--summary"), dir + "/summary.json"}) {
    monitor_args.push_back(a);
  }
  const int monitor = group.start(binary("rov_monitor"), monitor_args, dir + "/monitor.log");
  for (const char* name : {"plant", "disturbance", "controller", "allocator"}) {
    group.start(binary(std::string("rov_") + name), args(name), dir + "/" + name + ".log");
  }
  const ExitStatus status = group.wait(monitor, 90.0);
  group.stop_all();
  ASSERT_TRUE(status.exited && status.code == 0) << read_file(dir + "/monitor.log");
}

// A CSV without its wall-clock column (source_time_ns, the third).
std::string without_wall_clock(const std::string& csv) {
  std::istringstream in(csv);
  std::string line, out;
  while (std::getline(in, line)) {
    const size_t first = line.find(',');
    const size_t second = line.find(',', first + 1);
    const size_t third = line.find(',', second + 1);
    out += line.substr(0, second) + line.substr(third) + "\n";
  }
  return out;
}

// Two lockstep runs with the same seed record the same samples, bit for bit, on every topic.
TEST(LockstepTest, TwoRunsRecordIdenticalSamples) {
  constexpr double kDuration = 5.0;  // [s] sim time
  const std::string first = fresh_dir("lockstep_a"), second = fresh_dir("lockstep_b");
  run_lockstep("71", first, kDuration);
  run_lockstep("72", second, kDuration);
  for (const char* topic : kTopics) {
    const std::string a = read_file(first + "/csv/" + topic + ".csv");
    const std::string b = read_file(second + "/csv/" + topic + ".csv");
    ASSERT_FALSE(a.empty()) << topic;
    EXPECT_EQ(without_wall_clock(a), without_wall_clock(b)) << topic << " differs between runs";
    EXPECT_NE(a, b) << topic << ": the wall-clock column should differ, or the test compares "
                    << "nothing";
  }
  // Every state of the 200 Hz plant over 5 s is there: 1000 samples.
  const auto summary = nlohmann::json::parse(read_file(first + "/summary.json"));
  EXPECT_EQ(summary["samples"]["state"].get<int>(), 1000);
  EXPECT_EQ(summary["samples"]["thrust_cmd"].get<int>(), 1000);
  EXPECT_EQ(summary["samples"]["disturbance"].get<int>(), 250);
}

// With the allocator gone the plant stops at the current step and says what it waits for.
TEST(LockstepTest, MissingPeerStallsTheRunWithAMessage) {
  const std::string dir = fresh_dir("lockstep_stall");
  const std::string domain = "73";
  ProcessGroup group;
  const std::vector<std::string> common = {"--domain", domain, "--clock", "lockstep"};
  int allocator = -1;
  for (const char* name : {"plant", "disturbance", "controller", "allocator"}) {
    std::vector<std::string> args = {"--config", kScenario + name + ".yaml"};
    args.insert(args.end(), common.begin(), common.end());
    if (std::string(name) == "plant") {
      // Report a stall after 1 s instead of the default, to keep the test short; no monitor
      // runs here, so no recorder to wait for.
      args[1] = scenario_copy(dir, "plant", "lockstep",
                              "{resend_s: 0.2, stall_report_s: 1.0, recorders: 0}");
    }
    const int index =
        group.start(binary(std::string("rov_") + name), args, dir + "/" + name + ".log");
    if (std::string(name) == "allocator") allocator = index;
  }

  DdsSettings settings;
  settings.domain_id = std::stoi(domain);
  DdsParticipant participant(settings, "lockstep_test");
  Latest<double> sim_time;
  TopicReader<msg::VehicleStatePubSubType> states(
      participant, topics::kState, TopicQos::kLoop,
      [&](const msg::VehicleState& s) { sim_time.set(s.sim_time()); });
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  double t = 0.0;
  while ((!sim_time.get(t) || t < 2.0) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_GE(t, 2.0) << "the lockstep loop did not run: " << read_file(dir + "/plant.log");

  group.stop(allocator);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  double stalled_at = 0.0;
  sim_time.get(stalled_at);
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));
  double later = 0.0;
  sim_time.get(later);
  EXPECT_EQ(later, stalled_at) << "sim time ran ahead without the allocator";

  group.stop_all();
  const std::string log = read_file(dir + "/plant.log");
  EXPECT_NE(log.find("stalled at t = "), std::string::npos) << log;
  EXPECT_NE(log.find("no rovsim/thrust_cmd for this step"), std::string::npos) << log;
}

// The plant holds t = 0 until its recorder is ready, and a recorder that falls behind (here: frozen
// with SIGSTOP for 2 s) holds the plant instead of losing samples: every sample is recorded.
TEST(LockstepTest, AFrozenRecorderHoldsThePlantAndMissesNothing) {
  const std::string dir = fresh_dir("lockstep_recorder");
  const std::string domain = "74";
  constexpr double kDuration = 10.0;  // [s] sim time
  ProcessGroup group;
  const std::vector<std::string> common = {"--domain", domain, "--clock", "lockstep"};
  auto args = [&](const std::string& name) {
    std::vector<std::string> a = {"--config", kScenario + name + ".yaml"};
    a.insert(a.end(), common.begin(), common.end());
    return a;
  };
  for (const char* name : {"plant", "disturbance", "controller", "allocator"}) {
    group.start(binary(std::string("rov_") + name), args(name), dir + "/" + name + ".log");
  }
  DdsSettings settings;
  settings.domain_id = std::stoi(domain);
  DdsParticipant participant(settings, "lockstep_test");
  Latest<double> sim_time;
  TopicReader<msg::VehicleStatePubSubType> states(
      participant, topics::kState, TopicQos::kLoop,
      [&](const msg::VehicleState& s) { sim_time.set(s.sim_time()); });
  auto sim_time_now = [&] {
    double t = -1.0;
    sim_time.get(t);
    return t;
  };
  auto wait_for_sim_time = [&](double t, double timeout_s) {
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (sim_time_now() < t && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return sim_time_now() >= t;
  };

  // No recorder yet: the loop is up (states at t = 0 arrive) but sim time does not start.
  ASSERT_TRUE(wait_for_sim_time(0.0, 30.0)) << read_file(dir + "/plant.log");
  std::this_thread::sleep_for(std::chrono::seconds(2));
  EXPECT_EQ(sim_time_now(), 0.0) << "the plant started without its recorder";

  std::vector<std::string> monitor_args = args("monitor");
  for (const std::string& a : {std::string("--duration"), std::to_string(kDuration),
                               std::string("--timeout"), std::string("60"), std::string("--csv"),
                               dir + "/csv", std::string("--summary"), dir + "/summary.json"}) {
    monitor_args.push_back(a);
  }
  const int monitor = group.start(binary("rov_monitor"), monitor_args, dir + "/monitor.log");
  ASSERT_TRUE(wait_for_sim_time(2.0, 30.0)) << read_file(dir + "/plant.log");
  group.signal(monitor, SIGSTOP);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const double frozen_at = sim_time_now();
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  EXPECT_EQ(sim_time_now(), frozen_at) << "the plant ran ahead of a frozen recorder";
  EXPECT_LT(frozen_at, kDuration);
  group.signal(monitor, SIGCONT);

  const ExitStatus status = group.wait(monitor, 60.0);
  group.stop_all();
  ASSERT_TRUE(status.exited && status.code == 0) << read_file(dir + "/monitor.log");
  const std::string plant_log = read_file(dir + "/plant.log");
  EXPECT_NE(plant_log.find("holding t = 0: 0 of 1 recorder ready"), std::string::npos) << plant_log;
  // 200 Hz states, thrust and status and 50 Hz disturbance over 10 s: every one of them.
  const auto summary = nlohmann::json::parse(read_file(dir + "/summary.json"));
  EXPECT_EQ(summary["samples"]["state"].get<int>(), 2000);
  EXPECT_EQ(summary["samples"]["thrust_cmd"].get<int>(), 2000);
  EXPECT_EQ(summary["samples"]["wrench_cmd"].get<int>(), 2000);
  EXPECT_EQ(summary["samples"]["controller_status"].get<int>(), 2000);
  EXPECT_EQ(summary["samples"]["disturbance"].get<int>(), 500);
}

}  // namespace
}  // namespace rovsim::testing
