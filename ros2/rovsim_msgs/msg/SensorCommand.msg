# Same CDR layout as idl/SensorCommand.idl (rovsim::msg::SensorCommand): the same fields,
# types and order, checked by tests/interop/decode. vehicle_id is the IDL's @key; ROS 2
# topics are unkeyed, which does not change the payload.
#
# rovsim/sensor_cmd — published by rov_inject, read by rov_sensors: sensor faults (issue 21).
# TRANSIENT_LOCAL, KEEP_LAST 1 per vehicle. Each command is applied once (command_id), at the
# first plant state at or after apply_at_s (0: the next one), and logged.

# enum SensorCommandKind (idl/): a uint32 on the wire, one of
uint32 SENSOR_CMD_DVL_DROPOUT=0          # the DVL loses every sample for duration_s of sim time
uint32 SENSOR_CMD_DEPTH_BIAS=1           # the depth sensor's output steps by depth_bias_m, and stays
uint32 SENSOR_CMD_HEADING_JUMP=2         # the AHRS heading jumps by heading_jump_deg, and stays
uint32 SENSOR_CMD_CLEAR=3                # every fault off

uint32 vehicle_id            # which vehicle the command is for
uint64 seq                   # publisher's sample counter, from 0
float64 sim_time             # [s] 0: the sender does not follow sim time
int64 source_time_ns         # [ns] wall clock at publish
uint64 command_id            # non-zero, unique per command
uint32 kind                  # what to do; only its field below is read
float64 duration_s           # DVL_DROPOUT: [s] sim time, > 0
float64 depth_bias_m         # DEPTH_BIAS: [m] step added to the depth, positive down
float64 heading_jump_deg     # HEADING_JUMP: [deg] added to ψ
float64 apply_at_s           # [s] sim time from which it applies; 0: at once
