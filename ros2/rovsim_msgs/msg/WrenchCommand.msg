# Same CDR layout as idl/WrenchCommand.idl (rovsim::msg::WrenchCommand): the same fields,
# types and order, checked by tests/interop/decode. vehicle_id is the IDL's @key; ROS 2
# topics are unkeyed, which does not change the payload.
#
# rovsim/wrench_cmd — published by rov_controller at its rate.

uint32 vehicle_id
uint64 seq
float64 sim_time             # [s] sim time of the state this command answers
int64 source_time_ns         # [ns] wall clock at publish
float64 valid_until          # [s] sim time of the controller's next command
float64[6] tau               # [N, N·m] requested body wrench X Y Z K M N
uint64 state_seq             # seq of the VehicleState it was computed from
