// The echo table and the text of real topic types, without any process or DDS traffic.
#include "monitor/topic_echo.h"

#include <gtest/gtest.h>

namespace rovsim {
namespace {

// A topic is found by its short name and by its DDS name, with the type DDS registers.
TEST(TopicEchoTest, FindsShortAndDdsNames) {
  const EchoTopic* by_short = find_echo_topic("state");
  ASSERT_NE(by_short, nullptr);
  EXPECT_EQ(by_short, find_echo_topic("rovsim/state"));
  EXPECT_EQ(by_short->type_name, "rovsim::msg::VehicleState");
  EXPECT_EQ(find_echo_topic("bogus"), nullptr);
  EXPECT_EQ(find_echo_topic("rovsim/bogus"), nullptr);
  for (const char* name :
       {"state", "wrench_cmd", "thrust_cmd", "disturbance", "controller_status", "disturbance_cmd",
        "disturbance_active", "controller_cmd", "recorder_progress"}) {
    ASSERT_NE(find_echo_topic(name), nullptr) << name;
    EXPECT_EQ(find_echo_topic(name)->dds_name, std::string("rovsim/") + name);
    EXPECT_NE(accepted_echo_topics().find(name), std::string::npos) << name;
  }
}

// A state prints every field in IDL order, arrays on one line.
TEST(TopicEchoTest, StateText) {
  msg::VehicleState s;
  s.vehicle_id(1);
  s.seq(42);
  s.sim_time(0.25);
  s.source_time_ns(1000);
  s.eta()[0] = 1.5;
  s.thrust().assign(8, 0.0);
  s.thrust()[7] = -200.0;
  s.command_scale(1.0);
  s.running(true);
  SampleText text;
  describe(s, text);
  EXPECT_EQ(text.finish(),
            "vehicle_id: 1\n"
            "seq: 42\n"
            "sim_time: 0.25\n"
            "source_time_ns: 1000\n"
            "eta: [1.5, 0, 0, 0, 0, 0]\n"
            "nu: [0, 0, 0, 0, 0, 0]\n"
            "nu_dot: [0, 0, 0, 0, 0, 0]\n"
            "thrust: [0, 0, 0, 0, 0, 0, 0, -200]\n"
            "command_scale: 1\n"
            "running: true\n"
            "lockstep: false\n"
            "thrust_state_seq: 0\n"
            "thrust_on_time: false\n"
            "---\n");
}

// rov_monitor echo tether (issue 30): found by both names, every field in IDL order, the nodes'
// positions on one line.
TEST(TopicEchoTest, TetherText) {
  const EchoTopic* t = find_echo_topic("tether");
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t, find_echo_topic("rovsim/tether"));
  EXPECT_EQ(t->type_name, "rovsim::msg::Tether");
  msg::Tether s;
  s.vehicle_id(1);
  s.seq(3);
  s.sim_time(0.3);
  s.state_seq(60);
  s.segments(2);
  s.length_m(60.0);
  s.top_tension_n(2.5);
  s.vehicle_tension_n(1.25);
  s.max_tension_n(2.5);
  s.breaking_strength_n(1557.0);
  s.node_position_ned() = {-20.0, 0.0, 0.0, -10.0, 0.0, 2.5, 0.0, 0.0, 5.0};
  SampleText text;
  describe(s, text);
  EXPECT_EQ(text.finish(),
            "vehicle_id: 1\n"
            "seq: 3\n"
            "sim_time: 0.3\n"
            "source_time_ns: 0\n"
            "state_seq: 60\n"
            "segments: 2\n"
            "length_m: 60\n"
            "top_tension_n: 2.5\n"
            "vehicle_tension_n: 1.25\n"
            "max_tension_n: 2.5\n"
            "breaking_strength_n: 1557\n"
            "over_breaking_strength: false\n"
            "vehicle_force_ned: [0, 0, 0]\n"
            "node_position_ned: [-20, 0, 0, -10, 0, 2.5, 0, 0, 5]\n"
            "---\n");
}

// Enums print by their IDL names.
TEST(TopicEchoTest, EnumsByName) {
  msg::ControllerStatus status;
  status.law(msg::LAW_SMC);
  status.reference(msg::REFERENCE_HOLD);
  SampleText status_text;
  describe(status, status_text);
  EXPECT_NE(status_text.finish().find("law: LAW_SMC\nreference: REFERENCE_HOLD\n"),
            std::string::npos);
  msg::Disturbance disturbance;
  disturbance.preset(msg::PRESET_LARGE);
  SampleText disturbance_text;
  describe(disturbance, disturbance_text);
  EXPECT_NE(disturbance_text.finish().find("preset: PRESET_LARGE\n"), std::string::npos);
}

// The active disturbance prints its command detail quoted and its results by name.
TEST(TopicEchoTest, DisturbanceActiveText) {
  msg::DisturbanceActive s;
  s.last_command_id(7);
  s.last_command_result(msg::COMMAND_APPLIED);
  s.last_command_detail("thruster 1 failed");
  s.recent_command_ids()[0] = 7;
  s.recent_command_results()[0] = msg::COMMAND_APPLIED;
  s.thruster_efficiency().assign(8, 1.0);
  s.thruster_efficiency()[0] = 0.0;
  SampleText text;
  describe(s, text);
  const std::string out = text.finish();
  EXPECT_NE(out.find("\nlast_command_result: COMMAND_APPLIED\n"), std::string::npos) << out;
  EXPECT_NE(out.find("\nlast_command_detail: \"thruster 1 failed\"\n"), std::string::npos) << out;
  EXPECT_NE(out.find("\nrecent_command_results: [COMMAND_APPLIED, COMMAND_NONE, COMMAND_NONE"),
            std::string::npos)
      << out;
}

}  // namespace
}  // namespace rovsim
