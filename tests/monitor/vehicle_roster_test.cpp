#include "monitor/vehicle_roster.h"

#include <gtest/gtest.h>

namespace rovsim {
namespace {

// Vehicles are told apart by their state topic's name, in the monitor's own naming (ROS 2's
// rt/ only with ros2_names).
TEST(VehicleRosterTest, VehicleOfStateTopic) {
  EXPECT_EQ(vehicle_of_state_topic("rovsim/state", false), 1u);
  EXPECT_EQ(vehicle_of_state_topic("rovsim/rov2/state", false), 2u);
  EXPECT_EQ(vehicle_of_state_topic("rovsim/rov0/state", false), 0u);
  EXPECT_EQ(vehicle_of_state_topic("rt/rovsim/rov17/state", true), 17u);
  EXPECT_EQ(vehicle_of_state_topic("rt/rovsim/state", true), 1u);
  EXPECT_FALSE(vehicle_of_state_topic("rt/rovsim/state", false).has_value());
  EXPECT_FALSE(vehicle_of_state_topic("rovsim/state", true).has_value());
  for (const char* other : {"rovsim/thrust_cmd", "rovsim/rov2/thrust_cmd", "rovsim/rov/state",
                            "rovsim/rovx/state", "rovsim/rov2/state_raw", "other/state",
                            "rovsim/rov1/state", "rovsim/rov99999999999/state"}) {
    EXPECT_FALSE(vehicle_of_state_topic(other, false).has_value()) << other;
  }
}

TEST(VehicleRosterTest, LineShowsTimeModePoseAndRate) {
  VehicleLine line;
  line.vehicle = 2;
  EXPECT_EQ(render_vehicle_line(line), "vehicle 2  (discovered, no state yet)");
  line.states = 10;
  line.state_hz = 200.0;
  line.sim_time = 12.345;
  line.running = true;
  line.position = Vector3d(1.234, -0.456, 2.0);
  line.yaw = 0.1234;
  EXPECT_EQ(render_vehicle_line(line),
            "vehicle 2  t=12.345 s  run   pos=(1.23,-0.46,2.00) ψ=0.123  state 200 Hz");
}

}  // namespace
}  // namespace rovsim
