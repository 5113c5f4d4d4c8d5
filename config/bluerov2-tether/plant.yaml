# rov_plant — a tethered BlueROV2 Heavy in waves (issue 30): the BlueROV2 Heavy of vehicle.yaml (docs/vehicles.md); everything else as
# config/paper.
dds:
  domain_id: 0           # DDS domain; --domain overrides
  vehicle_id: 1          # its topics (vehicle N ≠ 1: rovsim/rovN/…); --vehicle overrides
  ros2_names: false      # true: ROS 2 topic/type names rt/rovsim/…, unkeyed; --ros2
  loopback_only: true    # UDP on 127.0.0.1; false: every interface
  data_sharing: false    # true: loop topics in shared memory on this host (docs/processes-and-topics.md "Data-sharing"); --data-sharing
  # Several hosts (docs/fleets-hosts-vendors.md "Several hosts"), all optional:
  # interfaces: [IPV4, …] (with loopback_only: false), initial_peers: ["IPV4[:PORT]", …],
  # multicast_discovery: true, discovery_server: "IPV4:PORT", discovery_server_id: 0
  # (its fastdds discovery -i)
  security:              # DDS Security (docs/security.md); off while dir is ""
    dir: ""              # folder written by scripts/secure-setup; --secure DIR overrides
    identity: plant      # its plant/ certificate, key and permissions
    rejoin_after_s: 5    # [s] a peer never authenticated and an input never matched this long: a new participant (docs/security.md); 0 = never
  accept_any_writer: false  # true: every writer of a loop topic steers; false: the first one
                            # heard, others dropped and logged
                            # (docs/failsafes-and-restarts.md "Failsafes")
cpus: ""                         # CPUs it runs on, as taskset -c takes them ("0", "0-1"); "" = any (docs/performance.md); --cpus
vehicle_file: vehicle.yaml       # the whole vehicle: body (Tables 1–2) and thrusters (DESIGN.md §5)
rates:
  physics_hz: 1000       # RK4 step [Hz]; a whole multiple of state_hz; at most 10000
  state_hz: 200          # rovsim/state publish rate [Hz]; at most 1000 (docs/configuration.md "Limits and bounds")
thruster_time_constant_s: 0.0   # must stay 0 here: vehicle.yaml's thruster_dynamics gives the T200s' lag (docs/thruster-dynamics.md)
initial:                 # the paper does not give the start: at rest at the origin, level
  eta: [0, 0, 5, 0, 0, 3.141592653589793]   # x y z [m] φ θ ψ [rad], NED: on station
  nu: [0, 0, 0, 0, 0, 0]    # u v w [m/s] p q r [rad/s], body
input_bounds:            # what the plant accepts on its inputs (docs/configuration.md "Limits and bounds")
  # Each thrust is clamped to its limit (max_forward_n, max_reverse_n) and counted; a command beyond
  # this factor × that limit is no saturated allocator's output but a broken or rogue writer:
  # dropped and counted, the last good command is held.
  thrust_reject_factor: 2
  # rovsim/disturbance samples beyond these are dropped and counted (norms of the vectors).
  current_m_s: 5         # [m/s] the strongest tidal races run at about 5 m/s; the paper's is 0.15
  force_n: 270           # [N] twice the vehicle's weight (133 N, vehicle.yaml); presets reach 10.5 N
  moment_n_m: 135        # [N·m] the same force on a 0.5 m arm (the hull is 0.46 m long)
start_wait_s: 30         # hold t = 0 at most this long for thrust and disturbance samples [s]
lockstep:                # clock: lockstep only (docs/processes-and-topics.md)
  resend_s: 0.5          # publish the waiting state again this often while stalled [s, wall]
  stall_report_s: 5.0    # log a stall this often [s, wall]
  recorders: 1           # hold t = 0 until this many recorders (rov_monitor) are ready; 0: none
  recorder_lead_s: 1.0   # never run more than this far ahead of the slowest recorder [s, sim]
# Thrust failsafe, real time only (docs/failsafes-and-restarts.md "Failsafes"; lockstep waits for
# its inputs instead): a thruster driver's watchdog. Once a thrust command has arrived, none for
# timeout_s of wall time (a dead allocator), or the one held past its valid_until by more than
# timeout_s of sim time, and the plant applies zero thrust (VehicleState.thrust_failsafe) until
# commands come again. 0.2 s = 40 state periods at 200 Hz; a killed controller or allocator leaves
# the vehicle undriven within 0.5 s. It is also how long thrust_cmd and disturbance stay locked to
# their writer after it went silent (dds.accept_any_writer).
failsafe:
  timeout_s: 0.2
# A plant killed and started again with its same command line continues its run
# (docs/failsafes-and-restarts.md "Restarts"): it keeps its state in a checkpoint file while it runs
# and removes it at a clean stop.
restart:
  checkpoint_file: ""        # "" = $TMPDIR (or /dev/shm, else /tmp)/rovsim/plant-domain<D>-vehicle<V>.checkpoint
  checkpoint_every_s: 0.02   # [s] wall time between writes: a resumed run repeats at most this much
  resume_within_s: 60        # [s] an older checkpoint is not resumed (a new run starts); --fresh: never
water_file: water.yaml   # ρ and g of the tether and the waves (docs/waves-and-tether.md)
# The tether (docs/waves-and-tether.md): a Fathom ROV Tether (R2) from a boat 20 m south of the
# station, made fast at the vehicle file's tether_attachment_m; integrated with the vehicle in
# every RK4 step.
tether:
  enabled: true
  length_m: 60                    # [m] unstretched (issue 30's scenario)
  segments: 50                    # [2, 500]
  diameter_m: 0.0076              # [m] Fathom R2 datasheet: 7.6 mm
  mass_per_m_kg: 0.043            # [kg/m] Fathom R2 datasheet
  weight_in_water_n_per_m: -0.034 # [N/m] (0.043 − 1025 π d²/4) g: neutral in fresh water, buoyant here
  axial_stiffness_n: 58000        # [N] EA: its Kevlar (0.52 mm² at 112 GPa; no datasheet figure)
  internal_damping_n_s: 10        # [N·s] C of T = EA ε + C ε̇: ζ ≈ 0.17 on the stiffest mode
  normal_drag_coefficient: 1.2    # C_dn on d·l: a long circular cylinder (DNV-RP-C205 §6.7)
  tangential_drag_coefficient: 0.008  # C_dt on π·d·l: skin friction (MoorDyn's default)
  normal_added_mass_coefficient: 1.0  # C_an on ρ π d²/4 · l: a circular cylinder
  breaking_strength_n: 1557       # [N] 350 lbf, Fathom R2 datasheet
  water_update_hz: 50             # [Hz] the water's motion asked at the nodes this often
  publish_hz: 10                  # [Hz of sim time] rovsim/tether (nodes, tensions) this often: 10 frames a second draw the cable smoothly, 1.2 kB each
  top:
    position: [-20, 0, 0]         # [m] NED: the boat's fairlead, fixed (or path: [{t, position}, …])
