# Same CDR layout as idl/UsblSample.idl (rovsim::msg::UsblSample): the same fields,
# types and order, checked by tests/interop/decode. vehicle_id is the IDL's @key; ROS 2
# topics are unkeyed, which does not change the payload.
#
# rovsim/sensors/usbl — published by rov_sensors at usbl.rate_hz of sim time (sensors.yaml):
# an ultra-short-baseline acoustic position fix (sensors/sensor_models.h UsblModel).

uint32 vehicle_id            # which vehicle
uint64 seq                   # publisher's sample counter, from 0
float64 sim_time             # [s] plant sim time at publish (measurement_time + latency)
int64 source_time_ns         # [ns] wall clock (CLOCK_REALTIME) at publish
float64 measurement_time     # [s] sim time of the true state this sample measures
bool valid                   # false: lost reply: values are 0
float64[3] position_ned      # [m] x y z (NED) of the vehicle
float64 slant_range_m        # [m] true range from the transceiver
float64 sigma_m              # [m] per-axis σ the fix was drawn with
