// Tests of common/topics.h: invalid_reason() on every array and per-thruster sequence,
// thruster_count_mismatch(), and beyond_bounds(), the vehicle's bounds on the loop's input topics.
#include "common/topics.h"

#include <cmath>

#include <gtest/gtest.h>

#include "vehicle/thruster_layout.h"

namespace rovsim {
namespace {

// Proves the allocator's wrench bound: 20000 × max_wrench() passes, a 1e9 N surge (issue 8) and a
// component just beyond the bound on any axis are refused; invalid_reason() alone lets both by.
TEST(TopicsTest, WrenchBeyondWhatTheLayoutCanProduceIsRefused) {
  const Vector6d limit = 20000.0 * ThrusterLayout::paper_default().max_wrench();
  msg::WrenchCommand s;
  for (int i = 0; i < kDof; ++i) s.tau()[i] = -limit[i];
  EXPECT_EQ(beyond_bounds(s, limit), nullptr);
  s.tau()[0] = 1e9;
  EXPECT_EQ(invalid_reason(s), nullptr) << "finite: only the bound can catch it";
  EXPECT_NE(beyond_bounds(s, limit), nullptr);
  for (int i = 0; i < kDof; ++i) {
    msg::WrenchCommand one;
    one.tau()[i] = limit[i] * (1.0 + 1e-9);
    EXPECT_NE(beyond_bounds(one, limit), nullptr) << "axis " << i;
  }
}

// Proves the plant's thrust bound is per thruster and per direction: with limits forward 10 kN
// (thruster 4: 2 kN) and reverse 10 kN (thruster 2: 3 kN), 6 kN and −3 kN pass the reader (the
// plant clamps what is beyond the real limit), 2001 N forward on thruster 4 or −3001 N on
// thruster 2 is refused, and a command for another thruster count is refused as such.
TEST(TopicsTest, ThrustIsBoundedPerThrusterAndDirection) {
  ThrustVector forward = ThrustVector::Constant(8, 10000.0);
  ThrustVector reverse = ThrustVector::Constant(8, 10000.0);
  forward[3] = 2000.0;
  reverse[1] = 3000.0;
  msg::ThrusterCommand s;
  s.thrust().assign(8, 0.0);
  s.saturated().assign(8, false);
  s.thrust()[0] = 6000.0;
  s.thrust()[1] = -3000.0;
  s.thrust()[3] = 2000.0;
  EXPECT_EQ(beyond_bounds(s, forward, reverse), nullptr);
  s.thrust()[3] = 2001.0;
  EXPECT_NE(beyond_bounds(s, forward, reverse), nullptr);
  s.thrust()[3] = -9000.0;  // reverse keeps its 10 kN
  EXPECT_EQ(beyond_bounds(s, forward, reverse), nullptr);
  s.thrust()[1] = -3001.0;
  EXPECT_NE(beyond_bounds(s, forward, reverse), nullptr);
  s.thrust()[1] = 0.0;
  s.thrust()[7] = 50000.0;
  EXPECT_EQ(invalid_reason(s), nullptr);
  EXPECT_NE(beyond_bounds(s, forward, reverse), nullptr);
  s.thrust()[7] = 0.0;
  EXPECT_STREQ(beyond_bounds(s, ThrustVector::Constant(6, 1e4), ThrustVector::Constant(6, 1e4)),
               "thrust is not one per thruster");
}

// A valid sample of each type with per-thruster sequences, for `thrusters` thrusters.
msg::VehicleState valid_state(int thrusters) {
  msg::VehicleState s;
  s.thrust().assign(thrusters, 100.0);
  return s;
}
msg::ThrusterCommand valid_thrust(int thrusters) {
  msg::ThrusterCommand s;
  s.thrust().assign(thrusters, 100.0);
  s.saturated().assign(thrusters, false);
  return s;
}
msg::DisturbanceActive valid_active(int thrusters) {
  msg::DisturbanceActive s;
  s.thruster_efficiency().assign(thrusters, 1.0);
  return s;
}

constexpr double kBadValues[] = {NAN, INFINITY, -INFINITY};

// Proves a state with NaN or ±Inf in any element of any array or sequence is rejected, and one
// whose thrust is not 4..16 long, or not the reader's count, is rejected too.
TEST(TopicsTest, StateRejectsNonFiniteValuesAndWrongThrusterCounts) {
  ASSERT_EQ(invalid_reason(valid_state(8)), nullptr);
  for (const double bad : kBadValues) {
    for (int i = 0; i < kDof; ++i) {
      msg::VehicleState s = valid_state(8);
      s.eta()[i] = bad;
      EXPECT_NE(invalid_reason(s), nullptr) << "eta " << i;
      s = valid_state(8);
      s.nu()[i] = bad;
      EXPECT_NE(invalid_reason(s), nullptr) << "nu " << i;
      s = valid_state(8);
      s.nu_dot()[i] = bad;
      EXPECT_NE(invalid_reason(s), nullptr) << "nu_dot " << i;
    }
    for (int i = 0; i < 10; ++i) {
      msg::VehicleState s = valid_state(10);
      s.thrust()[i] = bad;
      EXPECT_STREQ(invalid_reason(s), "thrust is NaN/Inf") << i;
    }
    msg::VehicleState s = valid_state(8);
    s.sim_time(bad);
    EXPECT_NE(invalid_reason(s), nullptr);
  }
  EXPECT_STREQ(invalid_reason(valid_state(3)), "thrust has not 4..16 thrusters");
  EXPECT_STREQ(invalid_reason(valid_state(17)), "thrust has not 4..16 thrusters");
  EXPECT_STREQ(invalid_reason(valid_state(0)), "thrust has not 4..16 thrusters");
  EXPECT_EQ(invalid_reason(valid_state(6)), nullptr);
  EXPECT_EQ(thruster_count_mismatch(valid_state(6), 6), nullptr);
  EXPECT_STREQ(thruster_count_mismatch(valid_state(6), 8), "thrust is not one per thruster");
}

// Proves a thrust command with NaN or ±Inf in its thrust, either wrench or its scale is
// rejected, and so are a thrust sequence of the wrong length and saturation flags that do not
// match it.
TEST(TopicsTest, ThrustCommandRejectsNonFiniteValuesAndWrongLengths) {
  ASSERT_EQ(invalid_reason(valid_thrust(8)), nullptr);
  for (const double bad : kBadValues) {
    for (int i = 0; i < 12; ++i) {
      msg::ThrusterCommand s = valid_thrust(12);
      s.thrust()[i] = bad;
      EXPECT_STREQ(invalid_reason(s), "thrust is NaN/Inf") << i;
    }
    for (int i = 0; i < kDof; ++i) {
      msg::ThrusterCommand s = valid_thrust(8);
      s.requested_wrench()[i] = bad;
      EXPECT_STREQ(invalid_reason(s), "wrench is NaN/Inf") << i;
      s = valid_thrust(8);
      s.achieved_wrench()[i] = bad;
      EXPECT_STREQ(invalid_reason(s), "wrench is NaN/Inf") << i;
    }
    msg::ThrusterCommand s = valid_thrust(8);
    s.scale(bad);
    EXPECT_STREQ(invalid_reason(s), "scale is NaN/Inf");
  }
  EXPECT_STREQ(invalid_reason(valid_thrust(2)), "thrust has not 4..16 thrusters");
  EXPECT_STREQ(invalid_reason(valid_thrust(20)), "thrust has not 4..16 thrusters");
  msg::ThrusterCommand flags = valid_thrust(8);
  flags.saturated().resize(7);
  EXPECT_STREQ(invalid_reason(flags), "saturated and thrust differ in length");
  EXPECT_STREQ(thruster_count_mismatch(valid_thrust(6), 8), "thrust is not one per thruster");
  EXPECT_EQ(thruster_count_mismatch(valid_thrust(8), 8), nullptr);
}

// Proves the other loop types reject NaN and ±Inf in every element of their arrays.
TEST(TopicsTest, WrenchAndDisturbanceRejectNonFiniteValues) {
  for (const double bad : kBadValues) {
    for (int i = 0; i < kDof; ++i) {
      msg::WrenchCommand w;
      w.tau()[i] = bad;
      EXPECT_STREQ(invalid_reason(w), "wrench is NaN/Inf") << i;
      msg::Disturbance d;
      d.wrench_body()[i] = bad;
      EXPECT_STREQ(invalid_reason(d), "current or wrench is NaN/Inf") << i;
    }
    for (int i = 0; i < 3; ++i) {
      msg::Disturbance d;
      d.current_ned()[i] = bad;
      EXPECT_STREQ(invalid_reason(d), "current or wrench is NaN/Inf") << i;
    }
  }
}

// Proves thruster health is rejected when an efficiency is NaN, ±Inf or outside [0, 1], when the
// sequence is not 4..16 long, and (for a reader that knows its vehicle) not that vehicle's count.
TEST(TopicsTest, ThrusterHealthRejectsBadEfficienciesAndWrongCounts) {
  ASSERT_EQ(invalid_reason(valid_active(8)), nullptr);
  for (const double bad : {double{NAN}, double{INFINITY}, -double{INFINITY}, -0.1, 1.5}) {
    for (int i = 0; i < 8; ++i) {
      msg::DisturbanceActive s = valid_active(8);
      s.thruster_efficiency()[i] = bad;
      EXPECT_STREQ(invalid_reason(s), "thruster efficiency is not in [0, 1]") << i;
    }
  }
  EXPECT_STREQ(invalid_reason(valid_active(3)), "thruster efficiency has not 4..16 thrusters");
  EXPECT_STREQ(thruster_count_mismatch(valid_active(6), 8),
               "thruster efficiency is not one per thruster");
  EXPECT_EQ(thruster_count_mismatch(valid_active(8), 8), nullptr);
}

// Proves the disturbance bounds act on the vectors' norms: a current of (3, 4, 0) m/s is 5 m/s.
TEST(TopicsTest, DisturbanceIsBoundedByNorm) {
  const DisturbanceBounds bounds{5.0, 1000.0, 200.0};
  msg::Disturbance s;
  s.current_ned() = {3.0, 4.0, 0.0};
  s.wrench_body() = {600.0, 0.0, 800.0, 0.0, 120.0, 160.0};
  EXPECT_EQ(beyond_bounds(s, bounds), nullptr);
  s.current_ned()[2] = 0.1;
  EXPECT_STREQ(beyond_bounds(s, bounds), "current beyond input_bounds.current_m_s");
  s.current_ned()[2] = 0.0;
  s.wrench_body()[1] = 10.0;
  EXPECT_STREQ(beyond_bounds(s, bounds), "force beyond input_bounds.force_n");
  s.wrench_body()[1] = 0.0;
  s.wrench_body()[3] = 10.0;
  EXPECT_STREQ(beyond_bounds(s, bounds), "moment beyond input_bounds.moment_n_m");
}

// Proves each sensing topic refuses NaN, a measurement time after the publish time, and values
// beyond its bounds, while a plausible sample passes (issue 21).
TEST(TopicsTest, SensorSamplesRejectNanLateStampsAndOutOfRange) {
  msg::DvlSample dvl;
  dvl.sim_time(1.1);
  dvl.measurement_time(1.0);
  dvl.velocity_body({0.5, 0.0, 0.25});
  EXPECT_EQ(invalid_reason(dvl), nullptr);
  dvl.measurement_time(1.2);
  EXPECT_STREQ(invalid_reason(dvl), "measurement_time is after sim_time");
  dvl.measurement_time(1.0);
  dvl.velocity_body()[1] = std::nan("");
  EXPECT_NE(invalid_reason(dvl), nullptr);
  dvl.velocity_body()[1] = 51.0;
  EXPECT_NE(invalid_reason(dvl), nullptr);

  msg::DepthSample depth;
  depth.sim_time(2.0);
  depth.measurement_time(2.0);
  depth.depth_m(12.5);
  EXPECT_EQ(invalid_reason(depth), nullptr);
  depth.depth_m(INFINITY);
  EXPECT_NE(invalid_reason(depth), nullptr);

  msg::AhrsSample ahrs;
  ahrs.sim_time(0.0);
  ahrs.euler({0.0, 0.0, M_PI});
  EXPECT_EQ(invalid_reason(ahrs), nullptr);
  ahrs.euler()[2] = 4.0;  // beyond ±π: not a wrapped heading
  EXPECT_NE(invalid_reason(ahrs), nullptr);

  msg::UsblSample usbl;
  usbl.sim_time(3.0);
  usbl.measurement_time(2.0);
  usbl.slant_range_m(10.0);
  usbl.sigma_m(0.14);
  EXPECT_EQ(invalid_reason(usbl), nullptr);
  usbl.sigma_m(-1.0);
  EXPECT_NE(invalid_reason(usbl), nullptr);
}

// Proves nav_state refuses NaN in the estimate or its covariance and a negative variance.
TEST(TopicsTest, NavStateRejectsNanAndNegativeVariance) {
  msg::NavState s;
  s.sim_time(1.0);
  s.command_scale(1.0);
  EXPECT_EQ(invalid_reason(s), nullptr);
  s.covariance()[5] = std::nan("");
  EXPECT_NE(invalid_reason(s), nullptr);
  s.covariance()[5] = 0.0;
  s.covariance()[13 * 4] = -1e-3;  // P[4][4]
  EXPECT_STREQ(invalid_reason(s), "variance is negative");
  s.covariance()[13 * 4] = 0.0;
  s.eta()[5] = 7.0;
  EXPECT_NE(invalid_reason(s), nullptr);
}

// Proves the seabed's samples (issue 29) are refused when corrupt: a NaN or negative contact
// force, a beam range or altitude that is NaN, an altimeter range or confidence out of range, an
// altitude hold of 0 m or beyond 1000 m.
TEST(TopicsTest, SeabedSamplesRejectNanAndOutOfRange) {
  msg::SeabedContact c;
  c.sim_time(1.0);
  EXPECT_EQ(invalid_reason(c), nullptr);
  c.force_ned()[2] = std::nan("");
  EXPECT_STREQ(invalid_reason(c), "contact is NaN/Inf");
  c.force_ned()[2] = 0.0;
  c.normal_force_n(-1.0);
  EXPECT_STREQ(invalid_reason(c), "normal force or penetration is negative");

  msg::DvlSample d;
  d.sim_time(1.0);
  d.measurement_time(0.9);
  EXPECT_EQ(invalid_reason(d), nullptr);
  d.beam_range_m()[3] = std::nan("");
  EXPECT_STREQ(invalid_reason(d), "DVL beam range is NaN/Inf");
  d.beam_range_m()[3] = 10.0;
  d.valid_beams(5);
  EXPECT_STREQ(invalid_reason(d), "DVL valid_beams beyond 4");

  msg::AltimeterSample a;
  a.sim_time(1.0);
  a.measurement_time(0.95);
  a.range_m(3.0);
  a.confidence_pct(100.0);
  EXPECT_EQ(invalid_reason(a), nullptr);
  a.confidence_pct(101.0);
  EXPECT_STREQ(invalid_reason(a), "altimeter confidence outside [0, 100] %");
  a.confidence_pct(50.0);
  a.range_m(-1.0);
  EXPECT_STREQ(invalid_reason(a), "altimeter range outside [0, 1e6] m");

  msg::NavState n;
  n.sim_time(1.0);
  n.command_scale(1.0);
  n.altitude_m(std::nan(""));
  EXPECT_STREQ(invalid_reason(n), "altitude is NaN/Inf");

  msg::ControllerCommand hold;
  hold.command_id(1);
  hold.kind(msg::CONTROLLER_CMD_ALTITUDE);
  hold.altitude_m(2.0);
  EXPECT_EQ(invalid_reason(hold), nullptr);
  for (double bad : {0.0, -1.0, 1001.0, std::nan("")}) {
    hold.altitude_m(bad);
    EXPECT_NE(invalid_reason(hold), nullptr) << bad;
  }
}

// Proves a sensor fault command is checked per kind: a dropout needs a duration > 0, a bias and
// a jump must be finite and within their bounds, and command_id 0 is refused.
TEST(TopicsTest, SensorCommandIsCheckedPerKind) {
  msg::SensorCommand c;
  c.command_id(1);
  c.kind(msg::SENSOR_CMD_DVL_DROPOUT);
  EXPECT_NE(invalid_reason(c), nullptr) << "a dropout of 0 s";
  c.duration_s(5.0);
  EXPECT_EQ(invalid_reason(c), nullptr);
  c.kind(msg::SENSOR_CMD_DEPTH_BIAS);
  c.depth_bias_m(std::nan(""));
  EXPECT_NE(invalid_reason(c), nullptr);
  c.depth_bias_m(0.5);
  EXPECT_EQ(invalid_reason(c), nullptr);
  c.kind(msg::SENSOR_CMD_HEADING_JUMP);
  c.heading_jump_deg(400.0);
  EXPECT_NE(invalid_reason(c), nullptr);
  c.heading_jump_deg(10.0);
  EXPECT_EQ(invalid_reason(c), nullptr);
  c.command_id(0);
  EXPECT_STREQ(invalid_reason(c), "command_id is 0");
}

// Proves a tether sample (issue 30) is refused when corrupt: a NaN or Inf node position, a node
// list that is not 3 (segments + 1) values, fewer than 2 or more than 500 segments, a negative or
// NaN tension, a NaN force on the vehicle, a length of 0.
TEST(TopicsTest, TetherSampleRejectsNanNodeAndBadShape) {
  msg::Tether t;
  t.sim_time(2.0);
  t.segments(3);
  t.length_m(60.0);
  t.breaking_strength_n(1557.0);
  t.node_position_ned().assign(12, 1.0);
  EXPECT_EQ(invalid_reason(t), nullptr);
  t.node_position_ned()[7] = std::nan("");
  EXPECT_STREQ(invalid_reason(t), "a node position is NaN/Inf");
  t.node_position_ned()[7] = INFINITY;
  EXPECT_STREQ(invalid_reason(t), "a node position is NaN/Inf");
  t.node_position_ned()[7] = 2e6;
  EXPECT_STREQ(invalid_reason(t), "a node position is beyond 1e6 m");
  t.node_position_ned()[7] = 1.0;
  t.node_position_ned().resize(9);
  EXPECT_STREQ(invalid_reason(t),
               "node_position_ned is not 3 (segments + 1) values, segments in [2, 500]");
  t.segments(2);
  EXPECT_EQ(invalid_reason(t), nullptr);
  t.segments(1);
  t.node_position_ned().resize(6);
  EXPECT_NE(invalid_reason(t), nullptr);
  t.segments(501);
  t.node_position_ned().assign(3 * 502, 0.0);
  EXPECT_NE(invalid_reason(t), nullptr);
  t.segments(500);
  t.node_position_ned().resize(3 * 501);
  EXPECT_EQ(invalid_reason(t), nullptr);
  t.vehicle_tension_n(-1.0);
  EXPECT_STREQ(invalid_reason(t), "a tension is outside [0, 1e9] N");
  t.vehicle_tension_n(std::nan(""));
  EXPECT_STREQ(invalid_reason(t), "a tension is NaN/Inf");
  t.vehicle_tension_n(1.0);
  t.vehicle_force_ned()[1] = std::nan("");
  EXPECT_STREQ(invalid_reason(t), "the force on the vehicle is NaN/Inf or beyond 1e9 N");
  t.vehicle_force_ned()[1] = 0.0;
  t.length_m(0.0);
  EXPECT_STREQ(invalid_reason(t), "length is not in (0, 1e4] m");
  t.length_m(60.0);
  t.sim_time(-1.0);
  EXPECT_NE(invalid_reason(t), nullptr);
}

}  // namespace
}  // namespace rovsim
