# Same CDR layout as idl/Tether.idl (rovsim::msg::Tether): the same fields,
# types and order, checked by tests/interop/decode. vehicle_id is the IDL's @key; ROS 2
# topics are unkeyed, which does not change the payload.
#
# rovsim/tether — published by rov_plant when plant.yaml's tether is enabled, every
# 1 / tether.publish_hz of sim time (docs/waves-and-tether.md): the lumped-mass cable
# (tether/tether_model.h) at the state of the same sim time. Not published without a tether.

uint32 vehicle_id            # which vehicle
uint64 seq                   # publisher's sample counter, from 0
float64 sim_time             # [s] the state's sim time
int64 source_time_ns         # [ns] wall clock (CLOCK_REALTIME) at publish
uint64 state_seq             # seq of the rovsim/state sample of the same state
uint32 segments              # N: N + 1 nodes, node 0 at the top, node N at the vehicle
float64 length_m             # [m] unstretched length L
float64 top_tension_n        # [N] at the top point (the boat's fairlead)
float64 vehicle_tension_n    # [N] at the vehicle's attachment point
float64 max_tension_n        # [N] the largest segment tension
float64 breaking_strength_n  # [N] plant.yaml tether.breaking_strength_n
bool over_breaking_strength  # max_tension_n > breaking_strength_n
float64[3] vehicle_force_ned # [N] the cable's force on the vehicle, NED
float64[<=1503] node_position_ned  # [m] NED x, y, z of node 0, then node 1, ... node N: 3 (N + 1) values (N <= 500)
