#include "common/topic_names.h"

#include <gtest/gtest.h>

namespace rovsim {
namespace {

// Vehicle 1 keeps the names of the topic table (docs/processes-and-topics.md "Topics"); vehicle
// N gets its namespace; ROS 2 names put rt/ in front of either.
TEST(TopicNamesTest, VehicleNamespaceAndRos2Prefix) {
  EXPECT_EQ(wire_topic_name("rovsim/state", 1, false), "rovsim/state");
  EXPECT_EQ(wire_topic_name("rovsim/state", 2, false), "rovsim/rov2/state");
  EXPECT_EQ(wire_topic_name("rovsim/thrust_cmd", 17, false), "rovsim/rov17/thrust_cmd");
  EXPECT_EQ(wire_topic_name("rovsim/state", 0, false), "rovsim/rov0/state");
  EXPECT_EQ(wire_topic_name("rovsim/state", 1, true), "rt/rovsim/state");
  EXPECT_EQ(wire_topic_name("rovsim/state", 3, true), "rt/rovsim/rov3/state");
  // A name outside rovsim/ (a test's own topic) is left alone but for the prefix.
  EXPECT_EQ(wire_topic_name("rt/rovsim/state", 1, false), "rt/rovsim/state");
  EXPECT_EQ(wire_topic_name("other/state", 2, false), "other/state");
}

// ROS 2's rmw names a type package::msg::dds_::Name_.
TEST(TopicNamesTest, Ros2TypeNames) {
  EXPECT_EQ(ros2_type_name("rovsim::msg::VehicleState"), "rovsim_msgs::msg::dds_::VehicleState_");
  EXPECT_EQ(ros2_type_name("rovsim::msg::ThrusterCommand"),
            "rovsim_msgs::msg::dds_::ThrusterCommand_");
  EXPECT_EQ(ros2_type_name("other::Type"), "other::Type");
}

}  // namespace
}  // namespace rovsim
