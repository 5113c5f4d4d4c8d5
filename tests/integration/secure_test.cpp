// DDS Security over the real processes (issue 11, docs/security.md): the secure loop tracks,
// a participant without credentials hears and steers nothing, the permissions hold, the wire
// carries no plaintext, and bad credentials stop a process before it starts. Domains 200-219.
//
// One secure run and one open run (the positive controls) are shared by the tests of
// SecureLoopTest; both are on UDP loopback (the only transport, common/dds_participant.cpp), so
// every sample is on `lo`.

#include <algorithm>
#include <array>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include <fstream>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "common/dds_participant.h"
#include "common/topic_endpoints.h"
#include "tests/integration/paper_samples.h"
#include "tests/integration/process_group.h"
#include "tests/integration/secure_test_support.h"

namespace rovsim::testing {
namespace {

using namespace eprosima::fastdds::dds;

constexpr int kSecureDomain = 200;
constexpr int kOpenDomain = 201;
constexpr int kPermissionsDomain = 202;
constexpr int kBadCredentialsDomain = 203;

// state.csv's sim_time and delivered thrust f1–f8 columns.
struct StateRecord {
  std::vector<double> sim_time;
  std::vector<std::array<double, 8>> thrust;
};

StateRecord read_state(const std::string& path) {
  StateRecord record;
  std::istringstream in(read_file(path));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::stringstream cells(line); std::getline(cells, line, ',');) header.push_back(line);
  const auto column = [&header](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const std::size_t time_column = column("sim_time");
  const std::size_t f1_column = column("f1");
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    for (std::stringstream row(line); std::getline(row, line, ',');) cells.push_back(line);
    if (cells.size() != header.size()) continue;
    record.sim_time.push_back(std::stod(cells[time_column]));
    std::array<double, 8> f{};
    for (int i = 0; i < 8; ++i) f[i] = std::stod(cells[f1_column + i]);
    record.thrust.push_back(f);
  }
  return record;
}

int states_with_intruder_thrust(const StateRecord& record) {
  int count = 0;
  for (const auto& f : record.thrust) {
    if (std::all_of(f.begin(), f.end(), [](double v) { return v == kIntruderThrustN; })) ++count;
  }
  return count;
}

// One run of the five processes over UDP only, with a capture and an intruder beside it.
struct LoopRun {
  std::string dir;
  ExitStatus monitor;
  std::string not_whole;  // why the loop never came together (see wait_until_whole), "" if it did
  std::string monitor_log;
  std::string plant_log;
  nlohmann::json summary;
  StateRecord state;
  std::vector<std::string> payloads;
  std::string capture_error;
  std::set<std::string> intruder_topics;
  int intruder_matched = 0;
  ExitStatus inject;
  std::string inject_output;
  std::string cyclone_output;  // the Cyclone peer's decoded samples ("" without Cyclone)
  std::string disturbance_log;
};

// The command id the Cyclone stranger sends its preset with (its law switch is id + 1).
constexpr std::uint64_t kCycloneCommandId = 900001;

// Lines of `output` that start with `prefix`.
int lines_starting(const std::string& output, const std::string& prefix) {
  int n = 0;
  std::istringstream in(output);
  for (std::string line; std::getline(in, line);) n += line.rfind(prefix, 0) == 0 ? 1 : 0;
  return n;
}

// [s] of wall time within which a healthy loop's monitor shows every topic live (1-2 s measured).
constexpr double kWholeWithinS = 12.0;

// "" once the monitor's log has a running dashboard line with no STALE topic; otherwise, after
// kWholeWithinS, why not (its last line): a pair of participants that never matched.
std::string wait_until_whole(const std::string& monitor_log) {
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(kWholeWithinS);
  std::string last;
  while (std::chrono::steady_clock::now() < deadline) {
    std::istringstream in(read_file(monitor_log));
    for (std::string line; std::getline(in, line);) {
      if (line.rfind("t=", 0) != 0) continue;
      if (line.find(" run ") != std::string::npos && line.find("STALE=") == std::string::npos) {
        return "";
      }
      last = line;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  return "the loop was not whole after " + std::to_string(static_cast<int>(kWholeWithinS)) +
         " s: " + last.substr(0, std::min<std::size_t>(last.size(), 300));
}

LoopRun run_loop(int domain_id, double duration_s, const std::string& credentials) {
  LoopRun run;
  run.dir = fresh_dir(credentials.empty() ? "open_udp_loop" : "secure_loop");
  const std::string domain = std::to_string(domain_id);
  LoopbackCapture capture(domain_id);
  Intruder intruder(domain_id);
  ProcessGroup group;
  const auto start = [&](const std::string& name, std::vector<std::string> extra) {
    // accept_any_writer: the loop's readers take every writer (common/writer_lock.h), so that
    // what keeps the intruder out of the secure loop is security, and the open loop (the
    // control) hears it whichever writer came first.
    std::vector<std::string> args = {
        "--config",
        scenario_copy(run.dir, name, "dds", "{loopback_only: true, accept_any_writer: true}"),
        "--domain", domain};
    if (!credentials.empty()) args.insert(args.end(), {"--secure", credentials});
    args.insert(args.end(), extra.begin(), extra.end());
    return group.start(binary("rov_" + name), args, run.dir + "/" + name + ".log");
  };
  // At once, in scripts/launch's order, and once: the start that used to leave a pair of
  // participants unmatched now and then (docs/security.md "Starts that never finish").
  for (const char* name : {"plant", "disturbance", "allocator", "controller"}) start(name, {});
  const int monitor =
      start("monitor", {"--duration", std::to_string(duration_s), "--timeout", "60", "--summary",
                        run.dir + "/summary.json", "--csv", run.dir + "/csv"});
#ifdef ROVSIM_CYCLONE_CONFIG
  // A second stranger, of another vendor and without credentials (tests/interop/cyclone_peer):
  // it reads state and status and sends a preset and a law switch. Beside the open loop it is
  // done soon after its --send-after (20 s is only an upper bound); beside the secure loop it
  // hears nothing and so runs to its timeout: as long as the loop's run, not 5 s past it.
  ::setenv("CYCLONEDDS_URI", "file://" ROVSIM_CYCLONE_CONFIG, 1);
  const double cyclone_timeout_s = credentials.empty() ? std::max(duration_s, 20.0) : duration_s;
  const int cyclone = group.start(
      binary("cyclone_peer"),
      {"--domain", domain, "--samples", "3", "--command-id", std::to_string(kCycloneCommandId),
       "--preset", "large", "--send-after", "2", "--timeout", std::to_string(cyclone_timeout_s)},
      run.dir + "/cyclone_peer.log");
#endif
  run.not_whole = wait_until_whole(run.dir + "/monitor.log");
  if (run.not_whole.empty()) {
    if (!credentials.empty()) {
      // A command with rov_inject's identity, confirmed by the secure disturbance generator;
      // scale 1 leaves the scenario as it is. It may wait 20 s to find the generator, not the
      // shipped 10 s: its participant must first authenticate to every participant of the
      // loop, and one clean-clone run here found no generator within 10 s.
      const std::string inject_config = run.dir + "/inject.yaml";
      std::ofstream(inject_config) << "match_timeout_s: 20.0\n";
      run.inject = run_to_exit(binary("rov_inject"),
                               {"--config", inject_config, "--domain", domain, "--secure",
                                credentials, "--timeout", "20", "scale", "1"},
                               run.inject_output, 45.0);
    }
    run.monitor = group.wait(monitor, 70.0);
#ifdef ROVSIM_CYCLONE_CONFIG
    group.wait(cyclone, 25.0);
#endif
  }
  intruder.stop();
  run.intruder_topics = intruder.topics_seen();
  run.intruder_matched = intruder.matched_readers();
  group.stop_all();
  capture.stop();
  run.payloads = capture.payloads();
  run.capture_error = capture.error();
  run.monitor_log = read_file(run.dir + "/monitor.log");
  run.plant_log = read_file(run.dir + "/plant.log");
  run.disturbance_log = read_file(run.dir + "/disturbance.log");
#ifdef ROVSIM_CYCLONE_CONFIG
  run.cyclone_output = read_file(run.dir + "/cyclone_peer.log");
#endif
  if (std::filesystem::exists(run.dir + "/summary.json")) {
    run.summary = nlohmann::json::parse(read_file(run.dir + "/summary.json"));
  }
  run.state = read_state(run.dir + "/csv/state.csv");
  return run;
}

// What went wrong in a run's start, "" if nothing: a pair of participants that never matched
// (Fast DDS 2.9.1 under security, docs/security.md "Starts that never finish"), seen as a topic
// the monitor recorded nothing of, or as the plant starting without an input.
std::string discovery_failure(const LoopRun& run) {
  if (!run.not_whole.empty()) return run.not_whole;
  if (!run.summary.contains("samples")) return "the monitor wrote no summary";
  for (const auto& [topic, count] : run.summary["samples"].items()) {
    if (count.get<int>() == 0) return "the monitor recorded no " + topic;
  }
  const std::size_t without = run.plant_log.find("starting without it");
  if (without != std::string::npos) {
    const std::size_t line = run.plant_log.rfind('\n', without);
    return "the plant logged: " + run.plant_log.substr(line + 1, without - line - 1) + "…";
  }
  return "";
}

class SecureLoopTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::string dir = fresh_dir("secure_credentials");
    credentials_ = make_credentials(dir + "/credentials");
    secure_ = new LoopRun(run_loop(kSecureDomain, 15.0, credentials_));  // 10 s settle, 5 scored
    open_ = new LoopRun(run_loop(kOpenDomain, 3.0, ""));
  }
  static void TearDownTestSuite() {
    delete secure_;
    delete open_;
  }
  static std::string credentials_;
  static LoopRun* secure_;
  static LoopRun* open_;
};
std::string SecureLoopTest::credentials_;
LoopRun* SecureLoopTest::secure_ = nullptr;
LoopRun* SecureLoopTest::open_ = nullptr;

// The secure loop came together on its one start: every pair of its participants matched.
TEST_F(SecureLoopTest, LoopIsWholeOnItsFirstStart) {
  EXPECT_EQ(discovery_failure(*secure_), "");
}

// The five processes with DDS Security track the paper's spiral within issue 2's 1 %.
TEST_F(SecureLoopTest, SecureLoopTracksThePaperScenario) {
  ASSERT_TRUE(secure_->monitor.exited && secure_->monitor.code == 0) << secure_->monitor_log;
  SCOPED_TRACE(secure_->summary.dump(2));
  for (const char* axis : {"x", "y", "z"}) {
    EXPECT_LE(secure_->summary["max_rel_error_pct"][axis].get<double>(), 1.0) << axis;
  }
  EXPECT_EQ(secure_->summary["disturbance"], "medium");
  EXPECT_GE(secure_->summary["samples"]["state"].get<int>(), 0.95 * 200 * 15.0);
}

// rov_inject with its own identity sends a command the secure generator confirms.
TEST_F(SecureLoopTest, InjectIdentitySendsCommands) {
  EXPECT_TRUE(secure_->inject.exited && secure_->inject.code == 0) << secure_->inject_output;
}

// A participant without credentials discovers none of the secure loop's topics; the same
// participant beside the open loop discovers them (the control).
TEST_F(SecureLoopTest, UnauthenticatedParticipantDiscoversNoTopic) {
  std::string seen;
  for (const auto& t : secure_->intruder_topics) seen += t + " ";
  EXPECT_TRUE(secure_->intruder_topics.empty()) << seen;
  EXPECT_EQ(secure_->intruder_matched, 0);
  EXPECT_GT(open_->intruder_topics.count("rovsim/state"), 0u);
  EXPECT_GT(open_->intruder_matched, 0);
}

// Its thrust commands never reach the secure plant: no recorded state delivers them, while the
// open plant, which takes the latest command of any writer (accept_any_writer), delivered them.
TEST_F(SecureLoopTest, UnauthenticatedThrustChangesNothing) {
  ASSERT_GE(secure_->state.sim_time.size(), 2000u);
  EXPECT_EQ(states_with_intruder_thrust(secure_->state), 0);
  ASSERT_GT(open_->state.sim_time.size(), 100u) << open_->monitor_log;
  EXPECT_GT(states_with_intruder_thrust(open_->state), 0);
}

// The Cyclone DDS peer without credentials decodes no state or status of the secure loop, and
// the preset it sends 2 s after it started is never applied; beside the open loop it decodes
// states and the generator applies the same command (the control).
TEST_F(SecureLoopTest, CycloneStrangerHearsAndSteersNothing) {
#ifndef ROVSIM_CYCLONE_CONFIG
  GTEST_SKIP() << "built without Cyclone DDS";
#else
  const std::string applied = "command " + std::to_string(kCycloneCommandId) + " applied";
  EXPECT_EQ(lines_starting(secure_->cyclone_output, "state "), 0) << secure_->cyclone_output;
  EXPECT_EQ(lines_starting(secure_->cyclone_output, "status "), 0) << secure_->cyclone_output;
  EXPECT_EQ(lines_starting(secure_->cyclone_output, "sent disturbance_cmd"), 1)
      << secure_->cyclone_output;
  EXPECT_EQ(secure_->disturbance_log.find(applied), std::string::npos) << secure_->disturbance_log;
  EXPECT_GT(lines_starting(open_->cyclone_output, "state "), 0) << open_->cyclone_output;
  EXPECT_NE(open_->disturbance_log.find(applied), std::string::npos) << open_->disturbance_log;
#endif
}

// No published sim_time (its IEEE-754 bytes, every one of them as state.csv recorded it) is in
// the secure loop's UDP traffic; the open loop's traffic carries nearly all of them. (A round
// value such as 1.5, 00 00 00 00 00 00 f8 3f, is no good marker: the plant's "1.5 s" is
// 1.4999999999999456, and those mostly-zero bytes turned up once in a secure capture anyway.)
TEST_F(SecureLoopTest, CaptureHoldsNoPlaintextSimTime) {
  if (!secure_->capture_error.empty()) GTEST_SKIP() << secure_->capture_error;
  const auto published = [](const LoopRun& run) {
    std::vector<double> times;
    for (double t : run.state.sim_time) {
      if (t > 0.0) times.push_back(t);
    }
    return times;
  };
  const std::vector<double> secure_times = published(*secure_);
  const std::vector<double> open_times = published(*open_);
  ASSERT_GT(secure_times.size(), 2000u);
  ASSERT_GT(open_times.size(), 100u);
  EXPECT_GT(secure_->payloads.size(), 1000u);  // the capture saw the secure loop
  EXPECT_EQ(doubles_found(secure_->payloads, secure_times), 0);
  EXPECT_GE(doubles_found(open_->payloads, open_times), 0.9 * open_times.size());
}

DdsSettings secure_settings(const std::string& credentials, const std::string& identity) {
  DdsSettings s;
  s.domain_id = kPermissionsDomain;
  s.security = {credentials, identity};
  return s;
}

template <typename PubSubType>
bool can_write(DdsParticipant& participant, const std::string& topic) {
  try {
    TopicWriter<PubSubType> writer(participant, topic, TopicQos::kLatched);
    return true;
  } catch (const std::runtime_error&) {
    return false;
  }
}
template <typename PubSubType>
bool can_read(DdsParticipant& participant, const std::string& topic) {
  try {
    TopicReader<PubSubType> reader(participant, topic, TopicQos::kLatched, [](const auto&) {});
    return true;
  } catch (const std::runtime_error&) {
    return false;
  }
}

class SecurePermissionsTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    credentials_ = make_credentials(fresh_dir("secure_permissions") + "/credentials");
  }
  static std::string credentials_;
};
std::string SecurePermissionsTest::credentials_;

// The monitor's identity reads every topic and writes only recorder_progress: no thrust.
TEST_F(SecurePermissionsTest, MonitorIdentityCannotWriteThrust) {
  DdsParticipant monitor(secure_settings(credentials_, "monitor"), "rov_monitor");
  EXPECT_FALSE(can_write<msg::ThrusterCommandPubSubType>(monitor, topics::kThrustCommand));
  EXPECT_FALSE(can_write<msg::DisturbanceCommandPubSubType>(monitor, topics::kDisturbanceCommand));
  EXPECT_TRUE(can_write<msg::RecorderProgressPubSubType>(monitor, topics::kRecorderProgress));
  EXPECT_TRUE(can_read<msg::ThrusterCommandPubSubType>(monitor, topics::kThrustCommand));
  EXPECT_TRUE(can_read<msg::ControllerCommandPubSubType>(monitor, topics::kControllerCommand));
}

// rov_inject's identity writes the two command topics and reads their echoes, and no more.
TEST_F(SecurePermissionsTest, InjectIdentityWritesCommandsButNotThrust) {
  DdsParticipant inject(secure_settings(credentials_, "inject"), "rov_inject");
  EXPECT_TRUE(can_write<msg::DisturbanceCommandPubSubType>(inject, topics::kDisturbanceCommand));
  EXPECT_TRUE(can_write<msg::ControllerCommandPubSubType>(inject, topics::kControllerCommand));
  EXPECT_FALSE(can_write<msg::ThrusterCommandPubSubType>(inject, topics::kThrustCommand));
  EXPECT_FALSE(can_write<msg::WrenchCommandPubSubType>(inject, topics::kWrenchCommand));
  EXPECT_TRUE(can_read<msg::DisturbanceActivePubSubType>(inject, topics::kDisturbanceActive));
  EXPECT_FALSE(can_read<msg::VehicleStatePubSubType>(inject, topics::kState));
}

// The allocator's grant covers per-vehicle and ROS 2 names of thrust_cmd, not other topics.
TEST_F(SecurePermissionsTest, GrantsCoverPerVehicleAndRos2Names) {
  DdsParticipant allocator(secure_settings(credentials_, "allocator"), "rov_allocator");
  using Thrust = msg::ThrusterCommandPubSubType;
  EXPECT_TRUE(can_write<Thrust>(allocator, "rovsim/thrust_cmd"));
  EXPECT_TRUE(can_write<Thrust>(allocator, "rovsim/rov2/thrust_cmd"));
  EXPECT_TRUE(can_write<Thrust>(allocator, "rt/rovsim/thrust_cmd"));
  EXPECT_TRUE(can_write<Thrust>(allocator, "rt/rovsim/rov2/thrust_cmd"));
  EXPECT_FALSE(can_write<Thrust>(allocator, "rovsim/thrust_cmd_raw"));
  EXPECT_FALSE(can_write<Thrust>(allocator, "other/thrust_cmd"));
  EXPECT_FALSE(can_write<msg::VehicleStatePubSubType>(allocator, "rovsim/rov2/state"));
}

// A peer with another vehicle's grant (secure-setup --vehicles 2): vehicle 2's allocator writes
// vehicle 2's thrust (its per-vehicle and ROS 2 names) and cannot write vehicle 1's or 3's;
// vehicle 1's reads and writes vehicle 1's names only; a vehicle's plant cannot hear another's.
TEST(SecureVehicleGrantTest, AVehiclesIdentitySteersOnlyThatVehicle) {
  const std::string credentials = fresh_dir("secure_vehicle_grants") + "/credentials";
  std::string output;
  const ExitStatus setup = run_to_exit(kSetup, {credentials, "--vehicles", "2"}, output, 180.0);
  ASSERT_TRUE(setup.exited && setup.code == 0) << output;
  using Thrust = msg::ThrusterCommandPubSubType;
  DdsParticipant second(secure_settings(credentials, "allocator-rov2"), "rov_allocator");
  EXPECT_TRUE(can_write<Thrust>(second, "rovsim/rov2/thrust_cmd"));
  EXPECT_TRUE(can_write<Thrust>(second, "rt/rovsim/rov2/thrust_cmd"));
  EXPECT_FALSE(can_write<Thrust>(second, "rovsim/thrust_cmd"));
  EXPECT_FALSE(can_write<Thrust>(second, "rt/rovsim/thrust_cmd"));
  EXPECT_FALSE(can_write<Thrust>(second, "rovsim/rov3/thrust_cmd"));
  DdsParticipant first(secure_settings(credentials, "allocator-rov1"), "rov_allocator");
  EXPECT_TRUE(can_write<Thrust>(first, "rovsim/thrust_cmd"));
  EXPECT_FALSE(can_write<Thrust>(first, "rovsim/rov2/thrust_cmd"));
  DdsParticipant plant(secure_settings(credentials, "plant-rov1"), "rov_plant");
  EXPECT_TRUE(can_read<Thrust>(plant, "rovsim/thrust_cmd"));
  EXPECT_FALSE(can_read<Thrust>(plant, "rovsim/rov2/thrust_cmd"));
}

// rov_plant with --secure DIR: its exit status and output.
std::pair<ExitStatus, std::string> plant_with(const std::string& credentials) {
  std::string output;
  const ExitStatus status =
      run_to_exit(binary("rov_plant"),
                  {"--config", std::string(ROVSIM_SOURCE_DIR) + "/config/paper/plant.yaml",
                   "--domain", std::to_string(kBadCredentialsDomain), "--secure", credentials},
                  output, 30.0);
  return {status, output};
}

int line_count(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

// A missing folder, a missing or unsigned file, an expired certificate: one line, exit 2.
TEST(SecureCredentialsTest, BadCredentialsStopTheProcessWithOneLine) {
  const std::string dir = fresh_dir("secure_bad");
  {
    const auto [status, output] = plant_with(dir + "/nowhere");
    EXPECT_TRUE(status.exited && status.code == 2) << output;
    EXPECT_NE(output.find("rov_plant: security: " + dir + "/nowhere: no such folder"),
              std::string::npos)
        << output;
    EXPECT_EQ(line_count(output), 1) << output;
  }
  const std::string good = make_credentials(dir + "/good");
  const auto spoilt = [&](const std::string& name) {
    const std::string copy = dir + "/" + name;
    std::filesystem::copy(good, copy, std::filesystem::copy_options::recursive);
    return copy;
  };
  {
    const std::string missing = spoilt("missing");
    std::filesystem::remove(missing + "/plant/key.pem");
    const auto [status, output] = plant_with(missing);
    EXPECT_TRUE(status.exited && status.code == 2) << output;
    EXPECT_NE(output.find(missing + "/plant/key.pem: missing"), std::string::npos) << output;
    EXPECT_EQ(line_count(output), 1) << output;
  }
  {
    const std::string unsigned_dir = spoilt("unsigned");
    std::filesystem::copy_file(unsigned_dir + "/plant/permissions.xml",
                               unsigned_dir + "/plant/permissions.p7s",
                               std::filesystem::copy_options::overwrite_existing);
    const auto [status, output] = plant_with(unsigned_dir);
    EXPECT_TRUE(status.exited && status.code == 2) << output;
    EXPECT_NE(output.find("permissions.p7s: not signed"), std::string::npos) << output;
    EXPECT_EQ(line_count(output), 1) << output;
  }
  {
    // Signed by another CA: Fast DDS would reject it too; our check names the file first.
    const std::string foreign = spoilt("foreign");
    make_credentials(dir + "/other");
    std::filesystem::copy_file(dir + "/other/plant/permissions.p7s",
                               foreign + "/plant/permissions.p7s",
                               std::filesystem::copy_options::overwrite_existing);
    const auto [status, output] = plant_with(foreign);
    EXPECT_TRUE(status.exited && status.code == 2) << output;
    EXPECT_NE(output.find("permissions.p7s: its signature does not verify"), std::string::npos)
        << output;
  }
  {
    const std::string expired = spoilt("expired");
    std::string output;
    const std::string id = expired + "/plant";
    const ExitStatus issued = run_to_exit(
        "/bin/sh",
        {"-c", "openssl req -new -key " + id + "/key.pem -subj /O=rovsim/CN=plant -out " + id +
                   "/r.csr && openssl x509 -req -in " + id + "/r.csr -CA " + expired +
                   "/ca/cert.pem -CAkey " + expired + "/ca/key.pem -set_serial 7 -days -1 -out " +
                   id + "/cert.pem"},
        output);
    ASSERT_TRUE(issued.exited && issued.code == 0) << output;
    const auto [status, plant_output] = plant_with(expired);
    EXPECT_TRUE(status.exited && status.code == 2) << plant_output;
    EXPECT_NE(plant_output.find(id + "/cert.pem: expired"), std::string::npos) << plant_output;
    EXPECT_EQ(line_count(plant_output), 1) << plant_output;
  }
}

// A second run of scripts/secure-setup changes nothing and says so; a key is never replaced
// without --force, and --force replaces it.
TEST(SecureCredentialsTest, SetupIsIdempotentAndKeepsKeys) {
  const std::string dir = make_credentials(fresh_dir("secure_setup") + "/credentials");
  const std::string key = read_file(dir + "/plant/key.pem");
  const std::string signature = read_file(dir + "/plant/permissions.p7s");
  std::string output;
  ExitStatus status = run_to_exit(kSetup, {dir}, output, 60.0);
  EXPECT_TRUE(status.exited && status.code == 0) << output;
  EXPECT_NE(output.find("nothing changed"), std::string::npos) << output;
  EXPECT_EQ(read_file(dir + "/plant/key.pem"), key);
  EXPECT_EQ(read_file(dir + "/plant/permissions.p7s"), signature);
  status = run_to_exit(kSetup, {dir, "--force"}, output, 120.0);
  EXPECT_TRUE(status.exited && status.code == 0) << output;
  EXPECT_NE(read_file(dir + "/plant/key.pem"), key);
}

}  // namespace
}  // namespace rovsim::testing
