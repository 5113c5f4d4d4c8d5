// The loop composed in one process, build/bin/rov_sim (issue 19, domains 22-24, 59, 87-90, 94): the
// same record as separate processes, a component or a recorder run outside the container, and the
// failsafe of a node outside when the container dies.
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "tests/integration/inject_test_support.h"
#include "tests/integration/process_group.h"

namespace rovsim::testing {
namespace {

const std::string kScenario = std::string(ROVSIM_SOURCE_DIR) + "/config/paper";
const char* kTopics[] = {"state", "wrench_cmd", "thrust_cmd", "disturbance", "controller_status"};

std::vector<std::string> node_args(const std::string& node, const std::string& domain,
                                   const std::string& clock) {
  return {"--config", kScenario + "/" + node + ".yaml", "--domain", domain, "--clock", clock};
}

// rov_sim hosting `nodes` of config/paper on `domain`; with the monitor among them, its record
// in dir/csv.
int start_container(ProcessGroup& group, const std::string& nodes, const std::string& domain,
                    const std::string& clock, const std::string& dir, double duration_s) {
  return group.start(
      binary("rov_sim"),
      {"--scenario", kScenario, "--nodes", nodes, "--domain", domain, "--clock", clock, "--out",
       dir, "--duration", std::to_string(duration_s), "--timeout", "60", "--fresh"},
      dir + "/rov_sim.log");
}

// rov_monitor in a process of its own on `domain`, recording into dir/csv until sim time
// duration_s, giving up after timeout_s of wall time.
int start_monitor(ProcessGroup& group, const std::string& domain, const std::string& clock,
                  double duration_s, double timeout_s, const std::string& dir) {
  std::vector<std::string> args = node_args("monitor", domain, clock);
  for (const std::string& a :
       {std::string("--duration"), std::to_string(duration_s), std::string("--timeout"),
        std::to_string(timeout_s), std::string("--csv"), dir + "/csv"}) {
    args.push_back(a);
  }
  return group.start(binary("rov_monitor"), args, dir + "/monitor.log");
}

// The five as separate processes in lockstep, recording into dir/csv.
void run_separate(const std::string& domain, const std::string& dir, double duration_s) {
  ProcessGroup group;
  for (const char* node : {"plant", "disturbance", "controller", "allocator"}) {
    std::vector<std::string> args = node_args(node, domain, "lockstep");
    if (std::string(node) == "plant") args.push_back("--fresh");
    group.start(binary(std::string("rov_") + node), args, dir + "/" + node + ".log");
  }
  const int monitor = start_monitor(group, domain, "lockstep", duration_s, 60.0, dir);
  const ExitStatus status = group.wait(monitor, 90.0);
  ASSERT_TRUE(status.exited && status.code == 0) << read_file(dir + "/monitor.log");
}

void expect_same_record(const std::string& a, const std::string& b) {
  for (const char* topic : kTopics) {
    const std::string left = without_wall_clock(read_file(a + "/csv/" + topic + ".csv"));
    const std::string right = without_wall_clock(read_file(b + "/csv/" + topic + ".csv"));
    EXPECT_GT(left.size(), 1000u) << topic;
    EXPECT_TRUE(left == right) << topic << " differs between " << a << " and " << b;
  }
}

// Proves the composed lockstep loop is the same system: its record equals the separate
// processes' value for value (wall clock aside), and it tracks as they do (≤ 0.22 %, the bound
// of ClosedLoopDdsTest; measured 0.072 %).
TEST(ComposedLoopTest, LockstepRecordEqualsTheSeparateProcesses) {
  const std::string separate = fresh_dir("composed_separate");
  const std::string composed = fresh_dir("composed_sim");
  run_separate("87", separate, 15.0);
  ProcessGroup group;
  const int sim = start_container(group, "plant,disturbance,controller,allocator,monitor", "88",
                                  "lockstep", composed, 15.0);
  const ExitStatus status = group.wait(sim, 90.0);
  ASSERT_TRUE(status.exited && status.code == 0) << read_file(composed + "/rov_sim.log");
  expect_same_record(separate, composed);
  const CsvTable state = CsvTable::read(composed + "/csv/state.csv");
  EXPECT_LE(spiral_tracking_record(state).max_pct(10.0, 15.0), 0.22);
  const std::string log = read_file(composed + "/rov_sim.log");
  // Every component logs under its own name in the one process.
  for (const char* name : {"[rov_plant]", "[rov_controller]", "[rov_allocator]",
                           "[rov_disturbance]", "[rov_monitor]", "[rov_sim]"}) {
    EXPECT_NE(log.find(name), std::string::npos) << name << "\n" << log;
  }
}

// Proves a component outside the container works with the rest inside: the controller in a
// process of its own, the other four in rov_sim, in lockstep, track the spiral as the separate
// processes do, with the plant's, the controller's and the allocator's records equal to theirs.
// (The disturbance record once missed the run's first sample, in about 25 runs, so its count may
// be one short: docs/running.md.)
TEST(ComposedLoopTest, ControllerOutsideTheContainerTracksAsSeparateProcesses) {
  const std::string separate = fresh_dir("composed_reference");
  const std::string split = fresh_dir("composed_split");
  run_separate("89", separate, 12.0);
  ProcessGroup group;
  group.start(binary("rov_controller"), node_args("controller", "90", "lockstep"),
              split + "/controller.log");
  const int sim =
      start_container(group, "plant,disturbance,allocator,monitor", "90", "lockstep", split, 12.0);
  const ExitStatus status = group.wait(sim, 90.0);
  ASSERT_TRUE(status.exited && status.code == 0) << read_file(split + "/rov_sim.log");
  for (const char* topic : {"state", "wrench_cmd", "thrust_cmd", "controller_status"}) {
    EXPECT_TRUE(without_wall_clock(read_file(separate + "/csv/" + topic + ".csv")) ==
                without_wall_clock(read_file(split + "/csv/" + topic + ".csv")))
        << topic;
  }
  const CsvTable disturbance = CsvTable::read(split + "/csv/disturbance.csv");
  EXPECT_GE(disturbance.rows() + 1, CsvTable::read(separate + "/csv/disturbance.csv").rows());
  EXPECT_LE(spiral_tracking_record(CsvTable::read(split + "/csv/state.csv")).max_pct(10.0, 12.0),
            0.22);
}

// Proves a recorder outside the container records it as it records separate processes: the four
// in rov_sim and rov_monitor in a process of its own, in lockstep, give the separate processes'
// record value for value. Inside the container the loop topics go by direct calls, and the
// writers write to DDS only once the monitor's readers are discovered, their history first
// (common/local_bus.h): a sample kept back and not handed over would be missing here.
TEST(ComposedLoopTest, MonitorOutsideTheContainerRecordsAsSeparateProcesses) {
  const std::string separate = fresh_dir("composed_monitor_reference");
  const std::string split = fresh_dir("composed_monitor_outside");
  run_separate("22", separate, 12.0);
  ProcessGroup group;
  group.start(binary("rov_sim"),
              {"--scenario", kScenario, "--nodes", "plant,disturbance,controller,allocator",
               "--domain", "23", "--clock", "lockstep", "--timeout", "60", "--fresh"},
              split + "/rov_sim.log");
  const int monitor = start_monitor(group, "23", "lockstep", 12.0, 60.0, split);
  const ExitStatus status = group.wait(monitor, 90.0);
  ASSERT_TRUE(status.exited && status.code == 0) << read_file(split + "/monitor.log");
  expect_same_record(separate, split);
}

// Proves a recorder that joins a composed loop late gets the writers' history, as from separate
// processes: the four in rov_sim in real time for 2 s before rov_monitor starts, whose record
// still begins at the run's first state (t = 5 ms) with no seq missing. The container's writers
// kept those samples and wrote them to DDS when they discovered the monitor's readers.
TEST(ComposedLoopTest, LateRecorderOutsideGetsTheHistory) {
  const std::string dir = fresh_dir("composed_late_recorder");
  ProcessGroup group;
  group.start(binary("rov_sim"),
              {"--scenario", kScenario, "--nodes", "plant,disturbance,controller,allocator",
               "--domain", "24", "--clock", "realtime", "--timeout", "60", "--fresh"},
              dir + "/rov_sim.log");
  ASSERT_TRUE(eventually(
      [&] { return read_file(dir + "/rov_sim.log").find("sim time starts") != std::string::npos; },
      20.0))
      << read_file(dir + "/rov_sim.log");
  std::this_thread::sleep_for(std::chrono::seconds(2));
  const int monitor = start_monitor(group, "24", "realtime", 3.0, 30.0, dir);
  const ExitStatus status = group.wait(monitor, 45.0);
  ASSERT_TRUE(status.exited && status.code == 0) << read_file(dir + "/monitor.log");
  const CsvTable state = CsvTable::read(dir + "/csv/state.csv");
  ASSERT_GT(state.rows(), 500u) << read_file(dir + "/monitor.log");
  EXPECT_NEAR(state.number(0, "sim_time"), 0.005, 1e-9);
  for (std::size_t r = 1; r < state.rows(); ++r) {
    ASSERT_EQ(state.number(r, "seq"), state.number(r - 1, "seq") + 1) << "row " << r;
  }
}

// Proves a crash takes the container down but not the failsafes outside it: with the plant and
// the disturbance generator in rov_sim and the controller and allocator outside, in real time,
// a kill -9 of the container leaves the controller without states, and it says so and stops
// commanding within its 0.2 s timeout (checked within 3 s); the allocator, without wrenches,
// commands zero thrust.
TEST(ComposedLoopTest, KilledContainerTripsTheFailsafesOutsideIt) {
  const std::string dir = fresh_dir("composed_killed");
  ProcessGroup group;
  group.start(binary("rov_controller"), node_args("controller", "87", "realtime"),
              dir + "/controller.log");
  group.start(binary("rov_allocator"), node_args("allocator", "87", "realtime"),
              dir + "/allocator.log");
  const int sim = start_container(group, "plant,disturbance", "87", "realtime", dir, 0.0);
  ASSERT_TRUE(eventually(
      [&] { return read_file(dir + "/rov_sim.log").find("sim time starts") != std::string::npos; },
      20.0))
      << read_file(dir + "/rov_sim.log");
  std::this_thread::sleep_for(std::chrono::seconds(2));
  group.signal(sim, SIGKILL);
  group.wait(sim, 5.0);
  EXPECT_TRUE(eventually(
      [&] {
        return read_file(dir + "/controller.log").find("failsafe: no rovsim/state") !=
               std::string::npos;
      },
      3.0))
      << read_file(dir + "/controller.log");
  EXPECT_TRUE(eventually(
      [&] {
        return read_file(dir + "/allocator.log").find("failsafe: no rovsim/wrench_cmd") !=
               std::string::npos;
      },
      3.0))
      << read_file(dir + "/allocator.log");
}

// --timeout ends a container that has no monitor to end it (the plant and controller alone,
// waiting for their peers for ever): exit 1 after about that much wall time, said in the log.
TEST(ComposedLoopTest, TimeoutStopsAContainerWithoutAMonitor) {
  const std::string dir = fresh_dir("composed_timeout");
  ProcessGroup group;
  const int sim = group.start(binary("rov_sim"),
                              {"--scenario", kScenario, "--nodes", "plant,controller", "--domain",
                               "94", "--clock", "lockstep", "--timeout", "1"},
                              dir + "/rov_sim.log");
  const ExitStatus status = group.wait(sim, 20.0);
  const std::string log = read_file(dir + "/rov_sim.log");
  ASSERT_TRUE(status.exited) << log;
  EXPECT_EQ(status.code, 1) << log;
  EXPECT_NE(log.find("timed out after 1 s of wall time"), std::string::npos) << log;
}

// Proves a real-time record in a container starts at t = 0 even when its monitor is slow to
// start (in a fleet of 100, 8 monitors were, by up to 0.17 s): the container's bus gives a late
// reader no history, so the plant holds t = 0 until the container's monitor of its vehicle is
// ready. Here the monitor is held up for 2 s before it makes its readers: one of its CSV files
// is a FIFO, whose open waits for the test to read it. (Before the fix the loop started at once
// and the record began 2 s into the run.)
TEST(ComposedLoopTest, RealTimeRecordStartsAtZeroWhenItsMonitorIsSlow) {
  const std::string dir = fresh_dir("composed_slow_monitor");
  std::filesystem::create_directories(dir + "/csv");
  const std::string fifo = dir + "/csv/disturbance.csv";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  ProcessGroup group;
  const int sim = start_container(group, "plant,disturbance,controller,allocator,monitor", "59",
                                  "realtime", dir, 1.0);
  // The monitor now waits in the FIFO's open; the loop must not start meanwhile.
  const bool started_early = eventually(
      [&] { return read_file(dir + "/rov_sim.log").find("sim time starts") != std::string::npos; },
      2.0);
  std::string disturbance;
  std::thread reader([&] {  // until the monitor closes its file
    const int fd = ::open(fifo.c_str(), O_RDONLY);
    char buffer[4096];
    for (ssize_t n; fd >= 0 && (n = ::read(fd, buffer, sizeof(buffer))) > 0;) {
      disturbance.append(buffer, static_cast<std::size_t>(n));
    }
    if (fd >= 0) ::close(fd);
  });
  const ExitStatus status = group.wait(sim, 45.0);
  const int release = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);  // a reader still in open()
  if (release >= 0) ::close(release);
  reader.join();
  const std::string log = read_file(dir + "/rov_sim.log");
  ASSERT_TRUE(status.exited && status.code == 0) << log;
  EXPECT_FALSE(started_early) << log;
  EXPECT_NE(log.find("holding t = 0: 0 of 1 recorder ready"), std::string::npos) << log;
  EXPECT_EQ(log.find("the record starts late"), std::string::npos) << log;
  const CsvTable state = CsvTable::read(dir + "/csv/state.csv");
  ASSERT_GT(state.rows(), 150u) << log;
  EXPECT_NEAR(state.number(0, "sim_time"), 0.005, 1e-9) << log;
  EXPECT_EQ(disturbance.rfind("seq,sim_time,", 0), 0u) << disturbance.substr(0, 200);
  EXPECT_GT(std::count(disturbance.begin(), disturbance.end(), '\n'), 40) << disturbance.size();
}

}  // namespace
}  // namespace rovsim::testing
