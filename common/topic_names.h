// The names a topic and its type have on the wire (docs/processes-and-topics.md "Topics",
// docs/fleets-hosts-vendors.md "Several vehicles", docs/ros2.md). The code names every topic as
// vehicle 1 has it, rovsim/<topic>; DdsParticipant turns that into the wire name of its own
// vehicle and naming:
//
//   vehicle 1: rovsim/state        vehicle N: rovsim/rov<N>/state
//   ros2_names: rt/ in front (ROS 2 topic /rovsim/state, /rovsim/rov2/state) and the types
//     registered as ROS 2 names them, unkeyed (ROS 2 types have no key):
//     rovsim::msg::VehicleState → rovsim_msgs::msg::dds_::VehicleState_ (ros2/rovsim_msgs)
//
// Each vehicle on its own topics: its processes never receive another vehicle's samples (no
// cross-talk, no cost for samples that would be dropped), and a ROS 2 tool sees each vehicle
// under its own namespace.
#pragma once

#include <cstdint>
#include <string>

namespace rovsim {

std::string wire_topic_name(const std::string& topic, std::uint32_t vehicle_id, bool ros2_names);
std::string ros2_type_name(const std::string& dds_type_name);

}  // namespace rovsim
