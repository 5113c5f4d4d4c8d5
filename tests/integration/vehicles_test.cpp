// Several vehicles on one domain and ROS 2 names (issue 9, docs/fleets-hosts-vendors.md
// "Several vehicles", docs/ros2.md): each vehicle on its own topics (common/topic_names.h), no
// cross-talk; with dds.ros2_names the loop is on ROS 2's topic and type names, unkeyed.
// Domains 229-231.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "common/topic_endpoints.h"
#include "tests/integration/process_group.h"

namespace rovsim::testing {
namespace {

const std::string kScenario = std::string(ROVSIM_SOURCE_DIR) + "/config/paper/";
const char* kTopics[] = {"state", "wrench_cmd", "thrust_cmd", "disturbance", "controller_status"};
constexpr double kDuration = 5.0;           // [s] sim time of each lockstep run
constexpr double kInjectedForceN = 3000.0;  // rov_inject's step into vehicle 2 (surge)

// Command line of one process of vehicle `vehicle` in lockstep on `domain`.
std::vector<std::string> vehicle_args(const std::string& name, const std::string& domain,
                                      int vehicle, const std::vector<std::string>& extra) {
  std::vector<std::string> a = {"--config",  kScenario + name + ".yaml", "--domain", domain,
                                "--vehicle", std::to_string(vehicle),    "--clock",  "lockstep"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

// A vehicle's monitor, recording into dir; returns its index in the group. Until it is ready
// the vehicle's lockstep plant holds t = 0.
int start_monitor(ProcessGroup& group, const std::string& domain, int vehicle,
                  const std::string& dir, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> monitor = vehicle_args("monitor", domain, vehicle, extra);
  for (const std::string& a : {std::string("--duration"), std::to_string(kDuration),
                               std::string("--timeout"), std::string("60"), std::string("--csv"),
                               dir + "/csv", std::string("--summary"), dir + "/summary.json"}) {
    monitor.push_back(a);
  }
  return group.start(binary("rov_monitor"), monitor, dir + "/monitor.log");
}

// The plant, generator, controller and allocator of one vehicle.
void start_loop(ProcessGroup& group, const std::string& domain, int vehicle, const std::string& dir,
                const std::vector<std::string>& extra = {}) {
  for (const char* name : {"plant", "disturbance", "controller", "allocator"}) {
    group.start(binary(std::string("rov_") + name), vehicle_args(name, domain, vehicle, extra),
                dir + "/" + name + ".log");
  }
}

// The five processes of one vehicle; returns the monitor's index.
int start_vehicle(ProcessGroup& group, const std::string& domain, int vehicle,
                  const std::string& dir, const std::vector<std::string>& extra = {}) {
  const int monitor = start_monitor(group, domain, vehicle, dir, extra);
  start_loop(group, domain, vehicle, dir, extra);
  return monitor;
}

// The largest surge force X [N] in a disturbance.csv (column 10).
double max_surge_force(const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  double most = 0.0;
  while (std::getline(in, line)) {
    std::stringstream cells(line);
    std::string cell;
    for (int column = 0; column < 10 && std::getline(cells, cell, ','); ++column) {
    }
    if (!cell.empty()) most = std::max(most, std::stod(cell));
  }
  return most;
}

// Vehicle 1 beside vehicle 2 records exactly what vehicle 1 records alone (lockstep is
// deterministic), while a 3000 N force is injected into vehicle 2, which feels it.
TEST(TwoVehiclesTest, ForceInjectedIntoOneLeavesTheOtherUnchanged) {
  const std::string alone = fresh_dir("vehicle1_alone");
  {
    ProcessGroup group;
    const int monitor = start_vehicle(group, "229", 1, alone);
    const ExitStatus status = group.wait(monitor, 90.0);
    group.stop_all();
    ASSERT_TRUE(status.exited && status.code == 0) << read_file(alone + "/monitor.log");
  }
  const std::string first = fresh_dir("vehicle1_beside_2"), second = fresh_dir("vehicle2");
  {
    ProcessGroup group;
    // Vehicle 2 holds t = 0 without its monitor: the force is confirmed before its run starts.
    start_loop(group, "230", 2, second);
    std::string output;
    const ExitStatus inject = run_to_exit(
        binary("rov_inject"),
        {"--domain", "230", "--vehicle", "2", "force", std::to_string(kInjectedForceN), "0", "0"},
        output, 60.0);
    EXPECT_TRUE(inject.exited && inject.code == 0) << output;
    const int monitor2 = start_monitor(group, "230", 2, second);
    const int monitor1 = start_vehicle(group, "230", 1, first);
    // One monitor of every vehicle at once: it finds both by discovery.
    const int roster =
        group.start(binary("rov_monitor"), {"vehicles", "--domain", "230", "--for", "4"},
                    second + "/vehicles.log");
    const ExitStatus status1 = group.wait(monitor1, 90.0);
    const ExitStatus status2 = group.wait(monitor2, 90.0);
    const ExitStatus roster_status = group.wait(roster, 30.0);
    group.stop_all();
    const std::string vehicles = read_file(second + "/vehicles.log");
    EXPECT_TRUE(roster_status.exited && roster_status.code == 0) << vehicles;
    EXPECT_NE(vehicles.find("vehicle 1  t="), std::string::npos) << vehicles;
    EXPECT_NE(vehicles.find("vehicle 2  t="), std::string::npos) << vehicles;
    ASSERT_TRUE(status1.exited && status1.code == 0) << read_file(first + "/monitor.log");
    ASSERT_TRUE(status2.exited && status2.code == 0) << read_file(second + "/monitor.log");
  }
  for (const char* topic : kTopics) {
    const std::string a = read_file(alone + "/csv/" + topic + ".csv");
    ASSERT_GT(std::count(a.begin(), a.end(), '\n'), 100) << topic;
    EXPECT_EQ(without_wall_clock(a),
              without_wall_clock(read_file(first + "/csv/" + topic + ".csv")))
        << "vehicle 1's " << topic << " changed with vehicle 2 beside it";
  }
  // Each vehicle on its own topics: vehicle 1's plant received not one sample of vehicle 2's
  // (on shared topics it would have dropped thousands of them, by their vehicle_id).
  EXPECT_NE(read_file(first + "/plant.log").find("of other vehicles: thrust_cmd 0, disturbance 0"),
            std::string::npos)
      << read_file(first + "/plant.log");
  // The paper's medium force is at most 800 N plus noise: only the injection passes 2000 N.
  EXPECT_GT(max_surge_force(read_file(second + "/csv/disturbance.csv")), 2000.0);
  EXPECT_LT(max_surge_force(read_file(first + "/csv/disturbance.csv")), 2000.0);
  const auto summary2 = nlohmann::json::parse(read_file(second + "/summary.json"));
  EXPECT_EQ(summary2["samples"]["state"].get<int>(), 1000);  // vehicle 2 ran its own 5 s
}

// With --ros2 the loop is on rt/rovsim/... with ROS 2's type names, unkeyed: a reader made by
// hand as a ROS 2 node's would be (topic rt/rovsim/state, type
// rovsim_msgs::msg::dds_::VehicleState_, no key) receives the state; a reader on the plain name
// hears nothing; the loop runs as usual.
TEST(Ros2NamesTest, Ros2ReaderReceivesTheStateUnderRosNames) {
  using namespace eprosima::fastdds::dds;
  const std::string dir = fresh_dir("ros2_names");
  DdsSettings plain;
  plain.domain_id = 231;
  DdsParticipant observer(plain, "ros2_test");
  TypeSupport ros_type(new msg::VehicleStatePubSubType());
  ros_type->setName("rovsim_msgs::msg::dds_::VehicleState_");
  ros_type->m_isGetKeyDefined = false;
  ASSERT_EQ(ros_type.register_type(observer.participant()), ReturnCode_t::RETCODE_OK);
  ASSERT_NE(observer.participant()->create_topic("rt/rovsim/state", ros_type.get_type_name(),
                                                 TOPIC_QOS_DEFAULT),
            nullptr);
  std::atomic<int> ros_states{0};
  std::atomic<double> last_x{0.0};
  // The topic exists on the participant already: TopicReader takes it with its ROS 2 type.
  TopicReader<msg::VehicleStatePubSubType> ros_reader(observer, "rt/rovsim/state", TopicQos::kLoop,
                                                      [&](const msg::VehicleState& s) {
                                                        ++ros_states;
                                                        last_x = s.eta()[0];
                                                      });
  std::atomic<int> plain_states{0};
  TopicReader<msg::VehicleStatePubSubType> plain_reader(
      observer, topics::kState, TopicQos::kLoop, [&](const msg::VehicleState&) { ++plain_states; });

  ProcessGroup group;
  const int monitor = start_vehicle(group, "231", 1, dir, {"--ros2"});
  const ExitStatus status = group.wait(monitor, 90.0);
  group.stop_all();
  ASSERT_TRUE(status.exited && status.code == 0) << read_file(dir + "/monitor.log");
  EXPECT_GT(ros_states.load(), 500);
  EXPECT_NE(last_x.load(), 0.0);
  EXPECT_EQ(plain_states.load(), 0);
  const auto summary = nlohmann::json::parse(read_file(dir + "/summary.json"));
  EXPECT_EQ(summary["samples"]["state"].get<int>(), 1000);
}

}  // namespace
}  // namespace rovsim::testing
