# Same CDR layout as idl/AhrsSample.idl (rovsim::msg::AhrsSample): the same fields,
# types and order, checked by tests/interop/decode. vehicle_id is the IDL's @key; ROS 2
# topics are unkeyed, which does not change the payload.
#
# rovsim/sensors/ahrs — published by rov_sensors at ahrs.rate_hz of sim time (sensors.yaml):
# an attitude and heading reference system (sensors/sensor_models.h AhrsModel).

uint32 vehicle_id            # which vehicle
uint64 seq                   # publisher's sample counter, from 0
float64 sim_time             # [s] plant sim time at publish (measurement_time + latency)
int64 source_time_ns         # [ns] wall clock (CLOCK_REALTIME) at publish
float64 measurement_time     # [s] sim time of the true state this sample measures
bool valid                   # false: lost: values are 0
float64[3] euler             # [rad] φ θ ψ (zyx Euler angles, NED), ψ in (−π, π]
float64[3] angular_rate      # [rad/s] p q r in body axes, gyro bias included
