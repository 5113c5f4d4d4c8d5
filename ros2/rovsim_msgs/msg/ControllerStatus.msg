# Same CDR layout as idl/ControllerStatus.idl (rovsim::msg::ControllerStatus): the same fields,
# types and order, checked by tests/interop/decode. vehicle_id is the IDL's @key; ROS 2
# topics are unkeyed, which does not change the payload.
#
# rovsim/controller_status — published by rov_controller with every wrench command.

# enum ControlLaw (idl/): a uint32 on the wire, one of
uint32 LAW_ASM=0
uint32 LAW_SMC=1
uint32 LAW_OPEN_LOOP=2
uint32 LAW_PLUGIN=3
# enum ReferenceKind (idl/): a uint32 on the wire, one of
uint32 REFERENCE_SPIRAL=0
uint32 REFERENCE_HOLD=1
uint32 REFERENCE_WAYPOINT=2
uint32 REFERENCE_ALTITUDE=3
# enum PilotMode (idl/): a uint32 on the wire, one of
uint32 PILOT_MANUAL=0                    # sticks → body wrench, no stabilisation
uint32 PILOT_STABILIZE=1                 # roll, pitch level, heading held; sticks → force, yaw rate
uint32 PILOT_ALT_HOLD=2                  # stabilize + depth held; z stick a climb rate
uint32 PILOT_POSHOLD=3                   # position and heading held; sticks move the set point
uint32 PILOT_GUIDED=4                    # the waypoint steering (WAYPOINT commands)
uint32 PILOT_SURFACE=5                   # rise to the surface; heading held, x/y sticks → force
# enum PilotFailsafe (idl/): a uint32 on the wire, one of
uint32 PILOT_FAILSAFE_NONE=0             # not tripped
uint32 PILOT_FAILSAFE_WARN=1             # tripped, warned only (FS_GCS_ENABLE 1)
uint32 PILOT_FAILSAFE_DISARM=2           # disarmed (FS_GCS_ENABLE 2, FS_PILOT_INPUT 2, or its mode refused)
uint32 PILOT_FAILSAFE_DEPTH_HOLD=3       # switched to alt_hold (FS_GCS_ENABLE 3)
uint32 PILOT_FAILSAFE_SURFACE=4          # switched to surface (FS_GCS_ENABLE 4)
uint32 PILOT_FAILSAFE_NEUTRAL=5          # sticks neutral (FS_PILOT_INPUT 1)

uint32 vehicle_id
uint64 seq
float64 sim_time             # [s]
int64 source_time_ns         # [ns] wall clock at publish
# enum ControlLaw: ASM (eq. 7–18), the traditional SMC, or a fixed wrench; while
# law_transfer < 1, the law being switched to
uint32 law
# enum ReferenceKind: what η_d follows (while reference_transfer < 1, moving onto)
uint32 reference
float64[6] eta_d             # [m, rad] desired pose η_d (NED)
float64[6] eta_d_dot         # η̇_d
float64[6] eta_d_ddot        # η̈_d
float64[6] error             # e = η − η_d, angles wrapped to (−π, π]
float64[6] surface           # s = ė + Λ e
float64[6] d_hat             # [m/s², rad/s²] adaptive disturbance estimate (eq. 18)
float64[6] k1                # reaching gain K1 = g / h(s) (eq. 9–10)
bool adaptation_frozen       # d̂ held because the allocator saturated (anti-windup)
# Live steering (rovsim/controller_cmd). The values above already include the transfers.
uint64 last_command_id       # command_id of the last ControllerCommand, 0: none
float64 law_transfer         # [-] bumpless ASM/SMC transfer into `law`: 1 = done
float64 reference_transfer   # [-] smooth move onto `reference`: 1 = on it
float64[6] reference_target  # [m, rad] hold/waypoint pose (NED); spiral: its own η_d
bool failsafe                # no state for failsafe.timeout_s: not commanding
# The pilot's input as applied (CONTROLLER_CMD_PILOT; rov_mavlink's HEARTBEAT reports it)
bool pilot_active            # under the pilot's input; false: `reference` steers
uint32 pilot_mode            # enum PilotMode: the mode flown (pilot_active)
bool pilot_armed             # false: zero wrench (pilot_active)
uint32 pilot_gcs_failsafe    # enum PilotFailsafe: as the last pilot sample said (ControllerCommand)
uint32 pilot_input_failsafe  # enum PilotFailsafe
