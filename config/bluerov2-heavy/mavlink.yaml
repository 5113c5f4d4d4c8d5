# rov_mavlink (bluerov2-heavy) — the vehicle as an ArduSub-compatible MAVLink 2 system over UDP, for
# QGroundControl and a gamepad (docs/pilot.md). Off unless asked for: scripts/launch SCENARIO
# --mavlink, or rov_sim --nodes …,mavlink.
dds:
  domain_id: 0
  vehicle_id: 1          # = the MAVLink system id (1..250); component 1
  ros2_names: false      # true: ROS 2 topic/type names rt/rovsim/…, unkeyed; --ros2
  loopback_only: true
  data_sharing: false    # true: loop topics in shared memory on this host (docs/processes-and-topics.md "Data-sharing"); --data-sharing
cpus: ""                 # CPUs it runs on, as taskset -c takes them; "" = any; --cpus
address: 127.0.0.1       # listen address; 127.0.0.1 serves this host only (as rov_foxglove), 0.0.0.0 every interface
port: 14555              # UDP port vehicle 1 listens on, 0..65535 (0: any free port); vehicle N listens on port + N − 1
gcs_address: 127.0.0.1   # where telemetry goes before any peer has spoken: QGroundControl on this host
gcs_port: 14550          # QGroundControl's default UDP port (ArduSub SITL and BlueOS send there), 1..65535
max_peers: 8             # ground stations answered at once, 1..64 (when full, the one heard longest ago goes)
peer_timeout_s: 10       # [s, wall] 0.1..3600: a peer silent this long is sent nothing more (the configured one always is)
loop_hz: 100             # [Hz, wall] 1..1000: the socket is drained and the due streams sent this often
receive_buffer_bytes: 1048576  # SO_RCVBUF, 4096..1e8 (the kernel's rmem_max caps it): a burst waits here
max_datagrams_per_tick: 2000   # 1..1e6 datagrams read per tick at most, so a flood cannot stall the streams
max_datagram_bytes: 2048       # 280..65507: a longer datagram is dropped whole and counted (one frame is at most 280 bytes)
state_source: truth      # truth: rovsim/state; estimate: rovsim/nav_state, as the controller's state_source
origin:                  # the NED origin on the globe, for GLOBAL_POSITION_INT (a flat earth about it)
  latitude_deg: -35.363261    # -89..89: ArduPilot SITL's default home (CMAC, Canberra)
  longitude_deg: 149.165230   # -180..180
water:                   # depth as pressure (SCALED_PRESSURE2), as ArduSub reads its external sensor
  density_kg_m3: 1025    # ρ, 900..1100: sea water (ArduSub's default for salt water, 1025)
  gravity_m_s2: 9.80665  # g, 9.7..9.9: standard gravity
  surface_pressure_hpa: 1013.25  # 800..1100: the ISA sea-level atmosphere
  temperature_c: 15      # -2..40: reported as the water's temperature
# [Hz] 0..100, each stream's rate until a ground station changes it (SET_MESSAGE_INTERVAL,
# REQUEST_DATA_STREAM); 0 = off. HEARTBEAT at 1 Hz, as every MAVLink component; the others at the
# rates QGroundControl's ArduPilot plugin asks for by stream group (mavlink/streams.h).
streams:
  heartbeat_hz: 1
  sys_status_hz: 2            # extended status
  system_time_hz: 3           # extra3
  attitude_hz: 10             # extra1
  local_position_ned_hz: 3    # position
  global_position_int_hz: 3   # position
  vfr_hud_hz: 10              # extra2
  scaled_pressure2_hz: 2      # raw sensors
  servo_output_raw_hz: 2      # RC channels
pilot:                        # the sticks of MANUAL_CONTROL, before they go to the controller
  dead_zone: 0.05             # 0..0.5 of full stick, taken out of each axis (the rest rescaled to full)
  gain: 0.5                   # 0.1..1: JS_GAIN_DEFAULT, ArduSub's default joystick gain
  speed_up_cm_s: 50           # 20..500: PILOT_SPEED_UP, the climb at full z stick (ArduSub's default)
  speed_down_cm_s: 50         # 0..500: PILOT_SPEED_DN, the descent (0: as PILOT_SPEED_UP)
  speed_cm_s: 50              # 1..500: PILOT_SPEED, poshold's horizontal speed at full stick (rovsim's meaning)
  yaw_rate_deg_s: 30          # 1..171: PILOT_YAW_RATE (rovsim's), the yaw rate at full r stick
  gain_min: 0.25              # 0.1..0.8: JS_GAIN_MIN, the gain buttons' lowest (ArduSub's default)
  gain_max: 1                 # 0.2..1: JS_GAIN_MAX, their highest (ArduSub's default)
  gain_steps: 4               # 1..10: JS_GAIN_STEPS, settings from min to max (ArduSub's default; 1: always gain)
gcs_sysid: 255                # 1..255: SYSID_MYGCS, the ground station whose sticks and heartbeat count
# Failsafes as ArduSub's (parameters FS_*; docs/pilot.md), while armed and once heard from:
failsafe:
  gcs_enable: 0               # FS_GCS_ENABLE on a lost heartbeat: 0 off, 1 warn, 2 disarm, 3 depth hold, 4 surface (0: a simulator is often left without its GCS)
  gcs_timeout_s: 5            # 0.1..120: FS_GCS_TIMEOUT, ArduSub's default
  pilot_input: 1              # FS_PILOT_INPUT on lost MANUAL_CONTROL: 0 off, 1 sticks neutral and warn, 2 also disarm (ArduSub's default 1)
  pilot_timeout_s: 3          # 0.1..3: FS_PILOT_TIMEOUT, ArduSub's default
controller_timeout_s: 1       # [s, wall] 0.05..60: the HEARTBEAT says what rovsim/controller_status says is flown (200 Hz); older: nothing (disarmed)
vehicle_file: vehicle.yaml    # the thrusters' limits: each one's PWM in SERVO_OUTPUT_RAW (1500 ± 400 µs at its limit)
