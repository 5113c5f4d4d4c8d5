# Same CDR layout as idl/Disturbance.idl (rovsim::msg::Disturbance): the same fields,
# types and order, checked by tests/interop/decode. vehicle_id is the IDL's @key; ROS 2
# topics are unkeyed, which does not change the payload.
#
# rovsim/disturbance — published by rov_disturbance at its rate (eq. 23–26).

# enum DisturbancePreset (idl/): a uint32 on the wire, one of
uint32 PRESET_NONE=0
uint32 PRESET_SMALL=1
uint32 PRESET_MEDIUM=2
uint32 PRESET_LARGE=3
uint32 PRESET_CUSTOM=4

uint32 vehicle_id
uint64 seq
float64 sim_time             # [s] sim time the sample was drawn for
int64 source_time_ns         # [ns] wall clock at publish
float64 valid_until          # [s] sim time of the generator's next sample
float64[3] current_ned       # [m/s] water velocity in NED (horizontal)
float64 current_speed        # [m/s] U_c, eq. 23
float64 current_direction_deg # [deg] γ from north towards east, eq. 23
float64[6] wrench_body       # [N, N·m] external force and moment in body axes
uint32 preset                # enum DisturbancePreset: force preset the model runs (eq. 24–26)
float64 amplitude            # [N] force amplitude A of that preset
