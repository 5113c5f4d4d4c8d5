#include "command/command_msg.h"
#include "command/inject_command.h"

#include <cmath>
#include <set>

#include <gtest/gtest.h>

namespace rovsim {
namespace {

// Parses one command line of the language and returns its request (the test fails on an error).
InjectRequest request(const std::vector<std::string>& words) {
  const InjectParse parsed = parse_inject_command(words);
  EXPECT_TRUE(parsed.request.has_value()) << parsed.error;
  return parsed.request.value_or(InjectRequest{});
}

// Each sensor fault lands in its own field of SensorCommand, with its kind and --at time.
TEST(CommandMsgTest, SensorFaults) {
  msg::SensorCommand dropout;
  to_msg(request({"sensor", "dvl_dropout", "4", "--at", "12"}).sensor, dropout);
  EXPECT_EQ(dropout.kind(), msg::SENSOR_CMD_DVL_DROPOUT);
  EXPECT_EQ(dropout.duration_s(), 4.0);
  EXPECT_EQ(dropout.apply_at_s(), 12.0);

  msg::SensorCommand bias;
  to_msg(request({"sensor", "depth_bias", "-0.5"}).sensor, bias);
  EXPECT_EQ(bias.kind(), msg::SENSOR_CMD_DEPTH_BIAS);
  EXPECT_EQ(bias.depth_bias_m(), -0.5);
  EXPECT_EQ(bias.apply_at_s(), 0.0);  // 0: at rov_sensors' next state

  msg::SensorCommand jump;
  to_msg(request({"sensor", "heading_jump", "30"}).sensor, jump);
  EXPECT_EQ(jump.kind(), msg::SENSOR_CMD_HEADING_JUMP);
  EXPECT_EQ(jump.heading_jump_deg(), 30.0);  // degrees on the wire, as typed

  msg::SensorCommand clear;
  to_msg(request({"sensor", "clear"}).sensor, clear);
  EXPECT_EQ(clear.kind(), msg::SENSOR_CMD_CLEAR);
}

// A waypoint keeps its NED position and its heading in radians (90 deg = π/2); law picks the law.
TEST(CommandMsgTest, Steering) {
  msg::ControllerCommand waypoint;
  to_msg(request({"waypoint", "2", "0", "1", "90"}).steering, waypoint);
  EXPECT_EQ(waypoint.kind(), msg::CONTROLLER_CMD_WAYPOINT);
  EXPECT_EQ(waypoint.waypoint()[0], 2.0);
  EXPECT_EQ(waypoint.waypoint()[2], 1.0);
  EXPECT_NEAR(waypoint.waypoint()[3], M_PI / 2.0, 1e-12);

  msg::ControllerCommand law;
  to_msg(request({"law", "smc"}).steering, law);
  EXPECT_EQ(law.kind(), msg::CONTROLLER_CMD_LAW);
  EXPECT_EQ(law.law(), msg::LAW_SMC);

  msg::ControllerCommand hold;
  to_msg(request({"hold"}).steering, hold);
  EXPECT_EQ(hold.kind(), msg::CONTROLLER_CMD_HOLD);

  msg::ControllerCommand altitude;
  to_msg(request({"altitude", "2.5", "3", "4", "90"}).steering, altitude);
  EXPECT_EQ(altitude.kind(), msg::CONTROLLER_CMD_ALTITUDE);
  EXPECT_EQ(altitude.altitude_m(), 2.5);
  EXPECT_FALSE(altitude.altitude_here());
  const SteeringRequest back = from_msg(altitude);
  EXPECT_EQ(back.kind, SteeringKind::kAltitude);
  EXPECT_EQ(back.altitude_m, 2.5);
  EXPECT_EQ(back.waypoint[1], 4.0);
}

// The pilot's form there and back: mode, armed, sticks, limits, the link's failsafes; and it
// passes invalid_reason, which refuses a stick beyond 1, a mode beyond surface and a failsafe
// beyond sticks neutral.
TEST(CommandMsgTest, PilotRoundTrip) {
  SteeringRequest r =
      request({"pilot", "poshold", "--armed", "--sticks", "0.5", "-1", "0", "0.25"}).steering;
  r.pilot.limits = {0.5, 0.4, 0.3, 0.2};
  r.pilot.gcs_failsafe = PilotFailsafe::kSurface;
  r.pilot.input_failsafe = PilotFailsafe::kNeutral;
  msg::ControllerCommand m;
  to_msg(r, m);
  m.command_id(7);
  EXPECT_EQ(m.kind(), msg::CONTROLLER_CMD_PILOT);
  EXPECT_EQ(m.pilot_mode(), msg::PILOT_POSHOLD);
  EXPECT_EQ(invalid_reason(m), nullptr);
  const SteeringRequest back = from_msg(m);
  EXPECT_EQ(back.kind, SteeringKind::kPilot);
  EXPECT_EQ(back.pilot.mode, PilotMode::kPosHold);
  EXPECT_TRUE(back.pilot.armed);
  EXPECT_EQ(back.pilot.sticks, r.pilot.sticks);
  EXPECT_EQ(back.pilot.limits, r.pilot.limits);
  EXPECT_EQ(m.gcs_failsafe(), msg::PILOT_FAILSAFE_SURFACE);
  EXPECT_EQ(back.pilot.gcs_failsafe, PilotFailsafe::kSurface);
  EXPECT_EQ(back.pilot.input_failsafe, PilotFailsafe::kNeutral);
  m.input_failsafe(static_cast<msg::PilotFailsafe>(6));
  EXPECT_NE(invalid_reason(m), nullptr);
  m.input_failsafe(msg::PILOT_FAILSAFE_NONE);
  m.sticks()[1] = -1.5;
  EXPECT_NE(invalid_reason(m), nullptr);
  m.sticks()[1] = 0.0;
  m.pilot_mode(static_cast<msg::PilotMode>(9));
  EXPECT_NE(invalid_reason(m), nullptr);
}

// Command ids are never 0 (the echoes' "none") and do not repeat within a run.
TEST(CommandMsgTest, CommandIdsAreNonZeroAndDistinct) {
  std::set<std::uint64_t> ids;
  for (int i = 0; i < 1000; ++i) {
    const std::uint64_t id = new_command_id();
    EXPECT_NE(id, 0u);
    ids.insert(id);
  }
  EXPECT_EQ(ids.size(), 1000u);
}

// A waves command crosses rovsim/disturbance_cmd and back unchanged, and a sea crosses
// rovsim/disturbance and back as the same SeaState (the plant rebuilds the generator's waves).
TEST(CommandMsgTest, WavesBothWays) {
  msg::DisturbanceCommand m;
  to_msg(request({"waves", "0.5", "5", "90", "--regular"}).disturbance, m);
  EXPECT_EQ(m.kind(), msg::DISTURBANCE_CMD_WAVES);
  EXPECT_EQ(m.wave_kind(), msg::WAVES_REGULAR);
  const InjectionCommand back = from_msg(m);
  EXPECT_EQ(back.kind, InjectionKind::kWaves);
  EXPECT_EQ(back.wave_kind, WaveKind::kRegular);
  EXPECT_EQ(back.wave_height_m, 0.5);
  EXPECT_EQ(back.wave_period_s, 5.0);
  EXPECT_EQ(back.wave_direction_deg, 90.0);

  SeaState sea;
  sea.kind = WaveKind::kJonswap;
  sea.height_m = 0.7;
  sea.period_s = 6.5;
  sea.direction_deg = -30.0;
  sea.gamma = 2.0;
  sea.spreading_n = 4.0;
  sea.components = 80;
  sea.seed = 18446744073709551615ull;
  sea.min_frequency_factor = 0.6;
  sea.max_frequency_factor = 2.5;
  sea.ramp_s = 10.0;
  sea.start_time_s = 3.0;
  sea.depth_m = 40.0;
  sea.gravity_m_s2 = 9.81;
  msg::Disturbance d;
  sea_to_msg(sea, d);
  EXPECT_EQ(sea_from_msg(d), sea);
  d.wave_kind(msg::WAVES_NONE);
  EXPECT_TRUE(sea_from_msg(d).calm());
}

}  // namespace
}  // namespace rovsim
