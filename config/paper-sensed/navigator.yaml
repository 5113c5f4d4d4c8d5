# rov_navigator — the navigation filter of issue 21 (navigation/navigator_node.h; docs/sensing.md):
# a 15-state EKF fusing rov_sensors' DVL, depth, AHRS and USBL into rovsim/nav_state. The
# measurement σ, rates and latencies come from sensors_file (the filter knows its sensors);
# the process noise and the start below are the filter's own tuning.
dds:
  domain_id: 0
  vehicle_id: 1          # its topics (vehicle N ≠ 1: rovsim/rovN/…); --vehicle overrides
  ros2_names: false      # true: ROS 2 topic/type names rt/rovsim/…, unkeyed; --ros2
  loopback_only: true
  data_sharing: false    # true: loop topics in shared memory on this host (README "Data-sharing"); --data-sharing
  accept_any_writer: false
cpus: ""                 # CPUs it runs on, as taskset -c takes them; "" = any; --cpus
rate_hz: 200             # [Hz] states answered, on sim time; = the plant's rates.state_hz (it must divide it)
sensors_file: sensors.yaml   # rov_sensors' file: its σ, quantisation, rates and latencies
process_noise:           # white-noise spectral densities of the constant-velocity model, per axis
  # Tuned on this scenario (docs/sensing.md): the paper's vehicle reaches 2 m/s within 1.5 s of
  # the start (about 1 m/s²) and the controller saturates its thrusters. The library's defaults
  # (0.01 and 2e-5/1e-3, a slow ROV) left the filter overconfident (57° heading RMS); 0.1 and 0.3
  # still overconfident between USBL fixes (NEES mean 259 and 31); 1.0: NEES mean 5.5, none
  # above the 95 % bound, and the smallest position error (1.7 m RMS).
  accel_m_s2_per_sqrt_hz: [1.0, 1.0, 1.0]              # body acceleration
  angular_accel_rad_s2_per_sqrt_hz: [0.05, 0.05, 0.05]  # body angular acceleration
max_step_s: 0.01         # [s] longest propagation step (default)
max_delay_s: 3.0         # [s] a sample later than this behind the newest fused one is dropped (USBL: 1 s late)
history_capacity: 1024   # fused samples kept for re-fusing late ones (≈ 8 s at ~120 /s)
initial_sigma:           # 1σ at the first running state, started from the plant's true state
  position_m: [0.1, 0.1, 0.05]     # a surveyed launch point: assumption
  attitude_deg: [0.2, 0.2, 2.0]    # the AHRS's class: assumption
  velocity_m_s: 0.02               # at rest or nearly: assumption
  rate_rad_s: 0.01                 # assumption
  gyro_bias_deg_s: 0.0027778       # 10 °/h, the AHRS's in-run bias stability
