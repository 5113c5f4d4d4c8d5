# Same CDR layout as idl/ControllerCommand.idl (rovsim::msg::ControllerCommand): the same fields,
# types and order, checked by tests/interop/decode. vehicle_id is the IDL's @key; ROS 2
# topics are unkeyed, which does not change the payload.
#
# rovsim/controller_cmd — published by rov_inject, read by rov_controller: live steering.
# TRANSIENT_LOCAL, KEEP_LAST 1 per vehicle. Each command is applied once (command_id), at the
# controller's next command, and echoed in rovsim/controller_status (last_command_id).

# enum ControllerCommandKind (idl/): a uint32 on the wire, one of
uint32 CONTROLLER_CMD_HOLD=0             # hold the vehicle's pose at the command, level
uint32 CONTROLLER_CMD_WAYPOINT=1         # go to `waypoint` and hold it there
uint32 CONTROLLER_CMD_SPIRAL=2           # resume the paper's spiral where it was left
uint32 CONTROLLER_CMD_LAW=3              # switch to `law` (bumpless transfer)
uint32 CONTROLLER_CMD_PILOT=4            # the pilot's input: `pilot_mode`, `armed`, `sticks`, `pilot_limits`
uint32 CONTROLLER_CMD_ALTITUDE=5         # hold `altitude_m` above the seabed (issue 29)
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
# enum ControlLaw (idl/): a uint32 on the wire, one of
uint32 LAW_ASM=0
uint32 LAW_SMC=1
uint32 LAW_OPEN_LOOP=2
uint32 LAW_PLUGIN=3

uint32 vehicle_id            # which vehicle the command is for
uint64 seq                   # publisher's sample counter, from 0
float64 sim_time             # [s] 0: the sender does not follow sim time
int64 source_time_ns         # [ns] wall clock at publish
uint64 command_id            # non-zero, unique per command; echoed when applied
# enum ControllerCommandKind: what to change; only its fields below are read
uint32 kind
float64[4] waypoint          # WAYPOINT: x y z [m] NED and heading ψ [rad]
uint32 law                   # enum ControlLaw: LAW: the law to switch to
uint32 pilot_mode            # enum PilotMode: PILOT: the mode
bool armed                   # PILOT: false = zero wrench (zero thrust)
float64[4] sticks            # PILOT: x forward, y right, z up, r yaw right, each in [-1, 1]
float64[4] pilot_limits      # PILOT: [m/s] climb, descent, horizontal; [rad/s] yaw rate; 0: controller.yaml's
# ALTITUDE: the height above the seabed to hold [m]; altitude_here: at the vehicle's x y psi
# now, else at waypoint's x y and psi (its z is unused)
float64 altitude_m
bool altitude_here
# PILOT: the pilot link's failsafes (rov_mavlink: ArduSub's FS_GCS_*, FS_PILOT_*) and the
# action each took; the controller echoes them in controller_status for the monitor
uint32 gcs_failsafe          # enum PilotFailsafe: the ground station's heartbeat lost
uint32 input_failsafe        # enum PilotFailsafe: the pilot's input (MANUAL_CONTROL) lost
