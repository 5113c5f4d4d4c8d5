// The allocator's lockstep hold (allocator/allocator_node.h, domain 82): a wrench for a state
// at t waits until the allocator has heard the disturbance sample valid until t, the one the
// plant stepped to that state with, so that a thruster fault in it is allocated around in every
// run. From outside: rov_allocator alone, and a participant of the test as the disturbance
// generator and the controller.
#include <atomic>
#include <chrono>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "common/topic_endpoints.h"
#include "tests/integration/process_group.h"

namespace rovsim::testing {
namespace {

const std::string kAllocatorYaml = std::string(ROVSIM_SOURCE_DIR) + "/config/paper/allocator.yaml";
constexpr int kDomain = 82;
constexpr int kThrusters = 8;  // the paper's layout

msg::Disturbance disturbance(double t, double valid_until, double thruster_1) {
  msg::Disturbance s;
  s.vehicle_id(1);
  s.sim_time(t);
  s.valid_until(valid_until);
  std::vector<double> efficiency(kThrusters, 1.0);
  efficiency[0] = thruster_1;
  s.thruster_efficiency(efficiency);
  return s;
}

msg::WrenchCommand wrench(std::uint64_t seq, double t) {
  msg::WrenchCommand s;
  s.vehicle_id(1);
  s.seq(seq);
  s.state_seq(seq);
  s.sim_time(t);
  s.valid_until(t + 0.005);
  s.tau({2000.0, 0.0, 0.0, 0.0, 0.0, 0.0});  // [N] surge, thruster 1 among those that give it
  return s;
}

// Proves the hold: with the sample valid until 0.02 s heard, the wrench of 0.02 s is answered at
// once with every thruster; the wrench of 0.025 s is not answered (held) until the sample of
// 0.02 s arrives, half a second later, and then it is, allocated without thruster 1, which that
// sample failed; the allocator counts one wrench held.
TEST(AllocatorHoldTest, AWrenchWaitsForTheDisturbanceSampleItsStateWasSteppedWith) {
  const std::string dir = fresh_dir("allocator_hold");
  ProcessGroup group;
  const int allocator = group.start(
      binary("rov_allocator"),
      {"--config", kAllocatorYaml, "--domain", std::to_string(kDomain), "--clock", "lockstep"},
      dir + "/allocator.log");
  DdsSettings dds;
  dds.domain_id = kDomain;
  DdsParticipant peer(dds, "allocator_hold_peer");
  std::mutex mutex;
  std::vector<msg::ThrusterCommand> thrusts;
  TopicReader<msg::ThrusterCommandPubSubType> thrust_reader(
      peer, topics::kThrustCommand, TopicQos::kLoop, [&](const msg::ThrusterCommand& s) {
        std::lock_guard<std::mutex> lock(mutex);
        thrusts.push_back(s);
      });
  TopicWriter<msg::DisturbancePubSubType> disturbance_writer(peer, topics::kDisturbance,
                                                             TopicQos::kLoop);
  TopicWriter<msg::WrenchCommandPubSubType> wrench_writer(peer, topics::kWrenchCommand,
                                                          TopicQos::kLoop);
  ASSERT_TRUE(eventually(
      [&] {
        return disturbance_writer.matched() > 0 && wrench_writer.matched() > 0 &&
               thrust_reader.matched() > 0;
      },
      20.0))
      << read_file(dir + "/allocator.log");
  const auto answers = [&] {
    std::lock_guard<std::mutex> lock(mutex);
    return thrusts.size();
  };

  msg::Disturbance healthy = disturbance(0.0, 0.02, 1.0);
  disturbance_writer.write(healthy);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // heard before the wrench
  msg::WrenchCommand first = wrench(1, 0.02);
  wrench_writer.write(first);
  ASSERT_TRUE(eventually([&] { return answers() == 1; }, 10.0)) << "the covered wrench";

  msg::WrenchCommand second = wrench(2, 0.025);
  wrench_writer.write(second);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  EXPECT_EQ(answers(), 1u) << "the wrench of 0.025 s was answered before its sample";
  msg::Disturbance failed = disturbance(0.02, 0.04, 0.0);
  disturbance_writer.write(failed);
  ASSERT_TRUE(eventually([&] { return answers() == 2; }, 10.0)) << "the held wrench";

  std::lock_guard<std::mutex> lock(mutex);
  EXPECT_NE(thrusts[0].thrust()[0], 0.0) << "thruster 1 took part while healthy";
  EXPECT_EQ(thrusts[1].sim_time(), 0.025);
  EXPECT_EQ(thrusts[1].thrust()[0], 0.0) << "thruster 1 allocated after the sample failed it";
  group.stop(allocator);
  const std::string log = read_file(dir + "/allocator.log");
  EXPECT_NE(log.find("1 wrenches held for their disturbance sample"), std::string::npos) << log;
  EXPECT_NE(log.find("thruster efficiency now 0 1 1 1 1 1 1 1"), std::string::npos) << log;
}

}  // namespace
}  // namespace rovsim::testing
