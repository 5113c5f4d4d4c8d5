// The loop against peers that die or lie, in real time over the real processes (domains
// 160-164): rogue writers from a separate participant, killed controller and allocator (their
// failsafes), and SIGINT to every process (docs/failsafes-and-restarts.md "Failsafes").
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "common/dds_participant.h"
#include "common/latest.h"
#include "common/topic_endpoints.h"
#include "tests/integration/inject_test_support.h"
#include "tests/integration/paper_samples.h"

namespace rovsim::testing {
namespace {

using Clock = std::chrono::steady_clock;

const std::string kPaper = std::string(ROVSIM_SOURCE_DIR) + "/config/paper/";
constexpr double kThrustLimitN =
    5000.0;  // [N] max_forward_n and max_reverse_n of every thruster (config/paper/vehicle.yaml)
constexpr double kTrackingBandPct = 2.0;  // issue 8: within 2 % of the spiral's extent
// [s] sim time by which the start-up transient is over (the monitor's tracking error is 0.17 %
// at 5.6 s of a plain run, 11 % at 2.7 s): rogues and kills from here on meet a loop that
// tracks, and the record need not run on for 10 s first.
constexpr double kSettledAt = 5.0;

DdsSettings rogue_settings(int domain, std::uint32_t vehicle) {
  DdsSettings s;
  s.domain_id = domain;
  s.vehicle_id = vehicle;
  return s;
}

// A writer on vehicle 1's thrust_cmd topic whose samples say vehicle 2: vehicles have topics of
// their own (common/topic_names.h), so only a peer that lies about the vehicle gets there, and
// the loop's readers drop such samples by their vehicle_id.
class WrongVehicleThrustWriter {
 public:
  explicit WrongVehicleThrustWriter(DdsParticipant& participant) : participant_(participant) {
    using namespace eprosima::fastdds::dds;
    Topic* topic = participant.topic(topics::kThrustCommand,
                                     TypeSupport(new msg::ThrusterCommandPubSubType()));
    DataWriterQos qos = participant.publisher()->get_default_datawriter_qos();
    qos.reliability().kind = RELIABLE_RELIABILITY_QOS;
    writer_ = participant.publisher()->create_datawriter(topic, qos);
  }
  ~WrongVehicleThrustWriter() { participant_.publisher()->delete_datawriter(writer_); }
  void write(msg::ThrusterCommand sample) {
    sample.vehicle_id(2);
    sample.seq(seq_++);
    writer_->write(&sample);
  }
  int matched() const {
    eprosima::fastdds::dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }

 private:
  DdsParticipant& participant_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  std::uint64_t seq_ = 0;
};

// Writes `sample` every `period` for `duration` (and at most `count` times), on the steady clock.
template <typename Writer, typename Sample>
int write_for(Writer& writer, Sample sample, std::chrono::microseconds period,
              std::chrono::milliseconds duration, int count) {
  const auto start = Clock::now();
  auto next = start;
  int written = 0;
  while (written < count && Clock::now() - start < duration) {
    writer.write(sample);
    ++written;
    next += period;
    std::this_thread::sleep_until(next);
  }
  return written;
}

// True once `writer` has matched a reader (within 10 s).
template <typename Writer>
bool matched_soon(const Writer& writer) {
  const auto deadline = Clock::now() + std::chrono::seconds(10);
  while (writer.matched() == 0 && Clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return writer.matched() > 0;
}

// Rogue writers on thrust_cmd and wrench_cmd from a participant of this test process: 50 kN per
// thruster, a 1e9 N wrench, a wrong vehicle_id on vehicle 1's topic, and a 5 kHz flood of zero
// thrust and of zero wrench. The loop hears only its own writers: the plant never delivers more
// than a thruster's 5000 N and the vehicle keeps to the spiral within 2 %, while the rogues
// write and for kAfterS after.
TEST(FailsafeTest, RogueWritersDoNotSteerTheVehicle) {
  constexpr double kAfterS = 3.0;  // [s] of sim time recorded after the last rogue sample
  LoopOptions options;
  options.domain = 160;
  options.duration_s = 120.0;  // an upper bound: stopped kAfterS after the rogues
  LiveLoop loop("failsafe_rogue", options);
  ASSERT_TRUE(loop.wait_for_sim_time(kSettledAt, 60.0)) << loop.log("plant");
  const double rogue_from = loop.sim_time();

  DdsParticipant rogue(rogue_settings(loop.domain(), 1), "rogue");
  DdsParticipant stranger(rogue_settings(loop.domain(), 1), "rogue_other_vehicle");
  TopicWriter<msg::ThrusterCommandPubSubType> thrust(rogue, topics::kThrustCommand,
                                                     TopicQos::kLoop);
  TopicWriter<msg::WrenchCommandPubSubType> wrench(rogue, topics::kWrenchCommand, TopicQos::kLoop);
  WrongVehicleThrustWriter other_vehicle(stranger);
  ASSERT_TRUE(matched_soon(thrust) && matched_soon(wrench) && matched_soon(other_vehicle));

  using std::chrono::microseconds;
  using std::chrono::milliseconds;
  msg::ThrusterCommand big_thrust = paper_thrust_command();
  big_thrust.thrust().assign(kPaperThrusters, 50000.0);
  big_thrust.scale(1.0);
  big_thrust.valid_until(1e9);
  msg::WrenchCommand big_wrench;
  big_wrench.tau().fill(1e9);
  big_wrench.valid_until(1e9);
  msg::ThrusterCommand stranger_thrust = paper_thrust_command();
  stranger_thrust.thrust().assign(kPaperThrusters, 4000.0);
  stranger_thrust.scale(1.0);
  stranger_thrust.valid_until(1e9);
  msg::ThrusterCommand zero_thrust = paper_thrust_command();
  zero_thrust.scale(1.0);
  zero_thrust.valid_until(1e9);
  msg::WrenchCommand zero_wrench;
  zero_wrench.valid_until(1e9);
  write_for(thrust, big_thrust, microseconds(10000), milliseconds(1000), 100);
  write_for(wrench, big_wrench, microseconds(10000), milliseconds(1000), 100);
  write_for(other_vehicle, stranger_thrust, microseconds(10000), milliseconds(1000), 100);
  const int thrust_flood =
      write_for(thrust, zero_thrust, microseconds(200), milliseconds(1000), 5000);
  const int wrench_flood =
      write_for(wrench, zero_wrench, microseconds(200), milliseconds(1000), 5000);
  const double rogue_to = loop.sim_time();

  const ExitStatus monitor = loop.finish_at(rogue_to + kAfterS, 90.0);
  ASSERT_TRUE(monitor.exited && monitor.code == 0) << loop.log("monitor");
  const CsvTable state = loop.csv("state");
  const TrackingRecord tracking = spiral_tracking_record(state);
  const double peak = peak_delivered_thrust(state);
  const double worst = tracking.max_pct(rogue_from, tracking.end());
  std::printf(
      "rogues from t = %.2f to %.2f s (floods: %d thrust, %d wrench samples): peak delivered "
      "thrust %.1f N, worst tracking error %.3f %% to t = %.2f s\n",
      rogue_from, rogue_to, thrust_flood, wrench_flood, peak, worst, tracking.end());
  EXPECT_LE(peak, kThrustLimitN);
  EXPECT_LT(worst, kTrackingBandPct);
  EXPECT_GE(tracking.end(), rogue_to + kAfterS - 0.01);
  EXPECT_NE(loop.log("plant").find("a second writer"), std::string::npos) << loop.log("plant");
  EXPECT_NE(loop.log("plant").find("of vehicle 2"), std::string::npos) << loop.log("plant");
  EXPECT_NE(loop.log("allocator").find("a second writer"), std::string::npos)
      << loop.log("allocator");
  EXPECT_NE(loop.log("monitor").find("has a second writer"), std::string::npos)
      << loop.log("monitor");
}

// The first state row at or after sim time t; rows() if none.
std::size_t first_row_from(const CsvTable& state, double t) {
  for (std::size_t r = 0; r < state.rows(); ++r) {
    if (state.number(r, "sim_time") >= t) return r;
  }
  return state.rows();
}

// Largest |f_i| the plant delivered over from <= t <= to.
double peak_delivered_between(const CsvTable& state, double from, double to) {
  double peak = 0.0;
  for (std::size_t r = 0; r < state.rows(); ++r) {
    const double t = state.number(r, "sim_time");
    if (t < from || t > to) continue;
    for (int i = 1; i <= 8; ++i) {
      peak = std::max(peak, std::abs(state.number(r, "f" + std::to_string(i))));
    }
  }
  return peak;
}

// Kills `process` with SIGKILL at t = 5 s, restarts it 2 s later: the plant delivers zero
// thrust within 0.5 s of the kill (the failsafes), and within 5 s of the restart the vehicle
// tracks the spiral within 2 % again (scored over the 2 s after those 5).
void kill_and_restart(const std::string& process, int domain) {
  constexpr double kOutageS = 2.0;      // [s] sim time between the kill and the restart
  constexpr double kZeroWithinS = 0.5;  // issue 8: zero thrust within 0.5 s of the kill
  constexpr double kBackWithinS = 5.0;  // issue 8: tracking back within 5 s of the restart
  constexpr double kScoredS = 2.0;      // [s] of tracking scored after those 5 s
  LoopOptions options;
  options.domain = domain;
  options.duration_s = 120.0;  // an upper bound: stopped once kScoredS have been recorded
  LiveLoop loop("failsafe_kill_" + process, options);
  ASSERT_TRUE(loop.wait_for_sim_time(kSettledAt, 60.0)) << loop.log("plant");
  loop.kill(process);
  const double killed_at = loop.sim_time();
  ASSERT_TRUE(loop.wait_for_sim_time(killed_at + kOutageS, 30.0)) << loop.log("plant");
  loop.restart(process);
  const double restarted_at = loop.sim_time();
  const ExitStatus monitor = loop.finish_at(restarted_at + kBackWithinS + kScoredS + 0.5, 90.0);
  ASSERT_TRUE(monitor.exited && monitor.code == 0) << loop.log("monitor");

  const CsvTable state = loop.csv("state");
  const TrackingRecord tracking = spiral_tracking_record(state);
  // The first step with zero thrust on every thruster after the kill.
  double zero_at = -1.0;
  for (std::size_t r = first_row_from(state, killed_at); r < state.rows(); ++r) {
    if (peak_delivered_between(state, state.number(r, "sim_time"), state.number(r, "sim_time")) ==
        0.0) {
      zero_at = state.number(r, "sim_time");
      break;
    }
  }
  const double held = peak_delivered_between(state, killed_at + kZeroWithinS, restarted_at);
  const double after = tracking.max_pct(restarted_at + kBackWithinS, tracking.end());
  std::printf(
      "%s killed at t = %.3f s: zero thrust from t = %.3f s (%.3f s later), at most %.1f N "
      "until the restart at t = %.3f s; worst tracking error %.3f %% from 5 s after it to t = "
      "%.2f s\n",
      process.c_str(), killed_at, zero_at, zero_at - killed_at, held, restarted_at, after,
      tracking.end());
  EXPECT_GE(zero_at, killed_at);
  EXPECT_LE(zero_at - killed_at, kZeroWithinS);
  EXPECT_EQ(held, 0.0);
  EXPECT_LT(after, kTrackingBandPct);
  EXPECT_LT(restarted_at + kBackWithinS + kScoredS, tracking.end()) << "the run ended too soon";
}

TEST(FailsafeTest, KilledControllerStopsThrustAndItsRestartTracksAgain) {
  kill_and_restart("controller", 161);
}

TEST(FailsafeTest, KilledAllocatorStopsThrustAndItsRestartTracksAgain) {
  kill_and_restart("allocator", 162);
}

// SIGINT to each of the five processes of a running loop, three times over: each exits 0
// within 2 s. The 2 s bound is the feature (issue 8: every process exits within 2 s of
// SIGINT/SIGTERM, every time), so it is a wall-clock bound.
TEST(FailsafeTest, EveryProcessExitsWithinTwoSecondsOfSigint) {
  constexpr double kExitWithinS = 2.0;
  constexpr int kRounds = 3;
  const std::string dir = fresh_dir("failsafe_sigint");
  const std::string domain = "163";
  const char* names[] = {"controller", "allocator", "plant", "disturbance", "monitor"};
  for (int round = 0; round < kRounds; ++round) {
    ProcessGroup group;
    int index[5];
    for (int i = 0; i < 5; ++i) {
      std::vector<std::string> args = {"--config", kPaper + names[i] + ".yaml", "--domain", domain};
      index[i] = group.start(binary(std::string("rov_") + names[i]), args,
                             dir + "/" + names[i] + "." + std::to_string(round) + ".log");
    }
    {
      DdsParticipant watcher(rogue_settings(163, 1), "sigint_watcher");
      Latest<double> sim_time;
      TopicReader<msg::VehicleStatePubSubType> states(watcher, topics::kState, TopicQos::kLoop,
                                                      [&](const msg::VehicleState& s) {
                                                        if (s.running()) sim_time.set(s.sim_time());
                                                      });
      const auto deadline = Clock::now() + std::chrono::seconds(60);
      double t = 0.0;
      // Running, the whole loop answering (the controller's and the allocator's first answers
      // come within the first steps), for 1 s of sim time.
      while (!(sim_time.get(t) && t > 1.0) && Clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
      ASSERT_GT(t, 1.0) << read_file(dir + "/plant." + std::to_string(round) + ".log");
    }
    // The controller first (the process seen lingering), then the rest of the loop.
    for (int i = 0; i < 5; ++i) {
      const auto sent = Clock::now();
      group.signal(index[i], SIGINT);
      const ExitStatus status = group.wait(index[i], kExitWithinS);
      const double took = std::chrono::duration<double>(Clock::now() - sent).count();
      std::printf("round %d: rov_%s exited %d after %.3f s\n", round, names[i], status.code, took);
      EXPECT_TRUE(status.exited && status.code == 0)
          << "rov_" << names[i] << " round " << round << ": "
          << read_file(dir + "/" + names[i] + "." + std::to_string(round) + ".log");
    }
  }
}

}  // namespace
}  // namespace rovsim::testing
