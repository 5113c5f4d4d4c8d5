// clock: lockstep over the real processes: deterministic records, and a stall (never a run
// ahead) when a peer goes missing.
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/cpu_affinity.h"
#include "common/datasharing_segments.h"
#include "common/latest.h"
#include "common/topic_endpoints.h"
#include "tests/integration/process_group.h"

namespace rovsim::testing {
namespace {

const std::string kScenario = std::string(ROVSIM_SOURCE_DIR) + "/config/paper/";
const char* kTopics[] = {"state", "wrench_cmd", "thrust_cmd", "disturbance", "controller_status"};

// Command line of one node of config/paper in lockstep on `domain`.
std::vector<std::string> node_args(const std::string& name, const std::string& domain) {
  return {"--config", kScenario + name + ".yaml", "--domain", domain, "--clock", "lockstep"};
}

// The monitor recording into dir/csv and dir/summary.json until duration_s of sim time.
std::vector<std::string> recording_monitor_args(const std::string& domain, const std::string& dir,
                                                double duration_s) {
  std::vector<std::string> args = node_args("monitor", domain);
  for (const std::string& a : {std::string("--duration"), std::to_string(duration_s),
                               std::string("--timeout"), std::string("60"), std::string("--csv"),
                               dir + "/csv", std::string("--summary"), dir + "/summary.json"}) {
    args.push_back(a);
  }
  return args;
}

// The plant's sim time as this test hears it on rovsim/state (-1 before the first state).
class SimClock {
 public:
  explicit SimClock(const std::string& domain)
      : participant_(settings(domain), "lockstep_test"),
        states_(participant_, topics::kState, TopicQos::kLoop,
                [this](const msg::VehicleState& s) { sim_time_.set(s.sim_time()); }) {}

  double now() const {
    double t = -1.0;
    sim_time_.get(t);
    return t;
  }
  // True once sim time has reached t, false at the wall-clock timeout.
  bool wait_for(double t, double timeout_s) const {
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (now() < t && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return now() >= t;
  }

 private:
  static DdsSettings settings(const std::string& domain) {
    DdsSettings s;
    s.domain_id = std::stoi(domain);
    return s;
  }
  DdsParticipant participant_;
  Latest<double> sim_time_;
  TopicReader<msg::VehicleStatePubSubType> states_;
};

// How many of this user's data-sharing files are in /dev/shm now.
int shared_memory_files() {
  int count = 0;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(kDataSharingDir, error)) {
    if (entry.path().filename().string().rfind(kDataSharingPrefix, 0) == 0) ++count;
  }
  return count;
}

// Starts the five processes in lockstep, each with `extra` on its command line; the monitor
// stops after duration_s of sim time. Returns the most data-sharing files seen while it ran.
int run_lockstep(const std::string& domain, const std::string& dir, double duration_s,
                 const std::vector<std::string>& extra = {}) {
  ProcessGroup group;
  auto with_extra = [&](std::vector<std::string> args) {
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  };
  const int monitor = group.start(binary("rov_monitor"),
                                  with_extra(recording_monitor_args(domain, dir, duration_s)),
                                  dir + "/monitor.log");
  for (const char* name : {"plant", "disturbance", "controller", "allocator"}) {
    group.start(binary(std::string("rov_") + name), with_extra(node_args(name, domain)),
                dir + "/" + name + ".log");
  }
  int shared = 0;
  ExitStatus status;
  for (int i = 0; i < 900 && !(status = group.wait(monitor, 0.1)).exited; ++i) {
    shared = std::max(shared, shared_memory_files());
  }
  group.stop_all();
  EXPECT_TRUE(status.exited && status.code == 0) << read_file(dir + "/monitor.log");
  return shared;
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

// With data-sharing (dds.data_sharing, best-effort readers, the monitor taking its samples in
// batches) the same run records the same samples as over UDP, every one of them; the processes
// did share memory while it ran. So does it with all five processes on one CPU (--cpus), where
// each hop waits for the process before it to give up the CPU.
TEST(LockstepTest, DataSharingRecordsTheSameSamples) {
  constexpr double kDuration = 5.0;  // [s] sim time
  const std::string udp = fresh_dir("lockstep_udp"), shared = fresh_dir("lockstep_shared"),
                    one_cpu = fresh_dir("lockstep_one_cpu");
  EXPECT_EQ(run_lockstep("75", udp, kDuration), 0) << "data-sharing is off by default";
  EXPECT_GE(run_lockstep("76", shared, kDuration, {"--data-sharing"}), 5)
      << "no data-sharing files in " << kDataSharingDir << " while the loop ran";
  const std::string cpu = std::to_string(allowed_cpus().back());
  EXPECT_GE(run_lockstep("77", one_cpu, kDuration, {"--data-sharing", "--cpus", cpu}), 5);
  for (const char* name : {"monitor", "plant", "disturbance", "controller", "allocator"}) {
    EXPECT_NE(read_file(one_cpu + "/" + name + ".log").find("running on CPU " + cpu),
              std::string::npos)
        << name;
  }
  EXPECT_NE(read_file(shared + "/monitor.log").find("taken in batches of 5 ms"), std::string::npos);
  for (const std::string& dir : {shared, one_cpu}) {
    for (const char* topic : kTopics) {
      const std::string a = read_file(udp + "/csv/" + topic + ".csv");
      const std::string b = read_file(dir + "/csv/" + topic + ".csv");
      ASSERT_FALSE(a.empty()) << topic;
      EXPECT_EQ(without_wall_clock(a), without_wall_clock(b)) << topic << " differs in " << dir;
    }
    const auto summary = nlohmann::json::parse(read_file(dir + "/summary.json"));
    EXPECT_EQ(summary["samples"]["state"].get<int>(), 1000) << dir;
    EXPECT_EQ(summary["samples"]["wrench_cmd"].get<int>(), 1000) << dir;
    EXPECT_EQ(summary["samples"]["thrust_cmd"].get<int>(), 1000) << dir;
    EXPECT_EQ(summary["samples"]["controller_status"].get<int>(), 1000) << dir;
    EXPECT_EQ(summary["samples"]["disturbance"].get<int>(), 250) << dir;
  }
}

// With the allocator gone the plant stops at the current step and says what it waits for.
TEST(LockstepTest, MissingPeerStallsTheRunWithAMessage) {
  const std::string dir = fresh_dir("lockstep_stall");
  const std::string domain = "73";
  ProcessGroup group;
  int allocator = -1;
  for (const char* name : {"plant", "disturbance", "controller", "allocator"}) {
    std::vector<std::string> args = node_args(name, domain);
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

  const SimClock sim_time(domain);
  ASSERT_TRUE(sim_time.wait_for(2.0, 30.0))
      << "the lockstep loop did not run: " << read_file(dir + "/plant.log");

  group.stop(allocator);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const double stalled_at = sim_time.now();
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));
  EXPECT_EQ(sim_time.now(), stalled_at) << "sim time ran ahead without the allocator";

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
  for (const char* name : {"plant", "disturbance", "controller", "allocator"}) {
    group.start(binary(std::string("rov_") + name), node_args(name, domain),
                dir + "/" + name + ".log");
  }
  const SimClock sim_time(domain);

  // No recorder yet: the loop is up (states at t = 0 arrive) but sim time does not start.
  ASSERT_TRUE(sim_time.wait_for(0.0, 30.0)) << read_file(dir + "/plant.log");
  std::this_thread::sleep_for(std::chrono::seconds(2));
  EXPECT_EQ(sim_time.now(), 0.0) << "the plant started without its recorder";

  const int monitor = group.start(
      binary("rov_monitor"), recording_monitor_args(domain, dir, kDuration), dir + "/monitor.log");
  ASSERT_TRUE(sim_time.wait_for(2.0, 30.0)) << read_file(dir + "/plant.log");
  group.signal(monitor, SIGSTOP);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const double frozen_at = sim_time.now();
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  EXPECT_EQ(sim_time.now(), frozen_at) << "the plant ran ahead of a frozen recorder";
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
