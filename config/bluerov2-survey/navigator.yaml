# rov_navigator — the navigation filter of issue 21 (navigation/navigator_node.h; docs/sensing.md):
# a 17-state EKF fusing rov_sensors' DVL, depth, AHRS and USBL, with the vehicle's model driven by
# the commanded thrust, into rovsim/nav_state. The
# measurement σ, rates and latencies come from sensors_file (the filter knows its sensors);
# the process noise and the start below are the filter's own tuning.
dds:
  domain_id: 0
  vehicle_id: 1          # its topics (vehicle N ≠ 1: rovsim/rovN/…); --vehicle overrides
  ros2_names: false      # true: ROS 2 topic/type names rt/rovsim/…, unkeyed; --ros2
  loopback_only: true
  data_sharing: false    # true: loop topics in shared memory on this host (docs/processes-and-topics.md "Data-sharing"); --data-sharing
  accept_any_writer: false
cpus: ""                 # CPUs it runs on, as taskset -c takes them; "" = any; --cpus
rate_hz: 200             # [Hz] states answered, on sim time; = the plant's rates.state_hz (it must divide it)
sensors_file: sensors.yaml   # rov_sensors' file: its σ, quantisation, rates and latencies
# How ν is predicted between measurements: vehicle_model = Fossen's model of vehicle_file
# (M, C, D, g) driven by the allocator's achieved wrench (rovsim/thrust_cmd), the current
# unknown; constant_velocity = no model (the default: a navigator without a thrust command).
prediction: constant_velocity   # this scenario: the controller flies on the truth; the filter runs beside it
process_noise:           # white-noise spectral densities of what the prediction does not explain, per axis
  # Linear: config/paper-sensed's, derived from its record (docs/sensing.md "Process noise");
  # this scenario's own, measured as the angular below, is 0.125 / 0.069 / 0.042. What the vehicle
  # model, the commanded thrust and the estimated current leave unexplained is the disturbance
  # force of eq. 24-26 (M⁻¹ τ_d: 0.14 / 0.13 / 0.10 m/s² RMS in u v w, no moment). It is a slow
  # sinusoid, not white: its integral over T grows as q(T) = √(Var(Δν over T) / T) =
  # 0.065 / 0.058 / 0.049 at T = 0.225 s (a DVL ping + its latency) and 0.137 / 0.121 / 0.103
  # at T = 1 s (a USBL fix). A white-noise model matches it at one horizon: T = 0.3 s, the
  # value whose 60 s time-averaged NEES lies inside its 95 % bound (T = 0.225 s: 15.0, over;
  # T = 0.5 s: 9.9, under; SensingTest.FilterIsConsistentOnALongLockstepRun).
  accel_m_s2_per_sqrt_hz: [0.075, 0.067, 0.057]
  # Angular: from this scenario's own record (docs/seabed.md "On the estimate"), not
  # config/paper-sensed's 0.0006 / 0.0006 / 0.002. What the BlueROV2 Heavy's model leaves
  # unexplained in p q r with the current unknown (the true ν̇ of state.csv against the model at
  # the true state and delivered thrust, t = 15–120 s of the survey on the truth) is
  # q(0.3 s) = 0.017 / 0.149 / 0.013 rad/s²/√Hz (0.015 / 0.127 / 0.013 with the allocator's
  # invert_thruster_curves), the same T = 0.3 s as above: its pitch inertia
  # is 0.365 kg·m² and the Munk moment (Z_ẇ − X_u̇) u_r w_r of a current it has not learned is
  # large on it. With the paper's 250× smaller pitch noise the 0.05 °/s gyro held ŵ at −0.03 m/s
  # while the vehicle sank at 0.47 m/s in a DVL dropout (ẑ 0.19 m, 12σ, from the depth sensor).
  angular_accel_rad_s2_per_sqrt_hz: [0.017, 0.149, 0.013]
  # The current (north, east) as a random walk: eq. 23's current in disturbance.yaml (0.15 m/s
  # at 0.2π rad/s, noise 0.05 m/s) changes by q(1 s) = 0.097 / 0.016 m/s/√s on the record.
  current_m_s_per_sqrt_s: 0.1
max_step_s: 0.01         # [s] longest propagation step (default)
max_delay_s: 3.0         # [s] a sample later than this behind the newest fused one is dropped (USBL: 1 s late)
history_capacity: 1024   # fused samples kept for re-fusing late ones (≈ 8 s at ~120 /s)
# The start (navigation/navigator.h): measurements = at the first running state from
# initial_guess with initial_sigma, then whatever the sensors say (the first AHRS sample sets the
# attitude, the first depth sample the depth, the first USBL fix, 1 s later, x and y);
# truth = from the plant's true state with initial_sigma (a surveyed launch).
start: truth            # this scenario: a surveyed launch (the altitude estimate is what is new here)
initial_guess:
  position_m: [0, 0, 0]    # [m] NED: the launch point the pilot gives (the paper's start)
  euler_deg: [0, 0, 0]     # [deg] level; the heading is not known (σ 180° below)
initial_sigma:           # 1σ of the guess at the first running state
  position_m: [10, 10, 2]          # launch point within 10 m, depth within 2 m: assumption
  attitude_deg: [10, 10, 180]      # level within 10°, heading unknown
  velocity_m_s: 0.5                # a ROV's cruise speed: assumption
  rate_rad_s: 0.05                 # ≈ 3 °/s: assumption
  gyro_bias_deg_s: 0.0027778       # 10 °/h, the AHRS's in-run bias stability
  current_m_s: 0.3                 # north, east: a site current up to ~0.3 m/s: assumption
# The altitude on nav_state (docs/seabed.md "The navigator's altitude"): dvl = the DVL's valid
# beams' mean vertical range; altimeter = the altimeter's range (sensors.yaml altimeter, on here),
# made vertical by the estimated attitude (its nearest echo in a 30° cone: the range itself
# while tilted less than 15°). The DVL: its four beams see the ridge's flanks as they are.
altitude_source: dvl
