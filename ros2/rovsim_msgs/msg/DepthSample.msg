# Same CDR layout as idl/DepthSample.idl (rovsim::msg::DepthSample): the same fields,
# types and order, checked by tests/interop/decode. vehicle_id is the IDL's @key; ROS 2
# topics are unkeyed, which does not change the payload.
#
# rovsim/sensors/depth — published by rov_sensors at depth.rate_hz of sim time (sensors.yaml):
# a pressure depth sensor (sensors/sensor_models.h DepthModel), quantised.

uint32 vehicle_id            # which vehicle
uint64 seq                   # publisher's sample counter, from 0
float64 sim_time             # [s] plant sim time at publish (measurement_time + latency)
int64 source_time_ns         # [ns] wall clock (CLOCK_REALTIME) at publish
float64 measurement_time     # [s] sim time of the true state this sample measures
bool valid                   # false: lost: depth_m is 0
float64 depth_m              # [m] z (NED), positive down
