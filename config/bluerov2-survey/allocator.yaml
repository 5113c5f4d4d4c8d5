# rov_allocator — least-thrust allocation (DESIGN.md §5).
dds:
  domain_id: 0
  vehicle_id: 1          # its topics (vehicle N ≠ 1: rovsim/rovN/…); --vehicle overrides
  ros2_names: false      # true: ROS 2 topic/type names rt/rovsim/…, unkeyed; --ros2
  loopback_only: true
  data_sharing: false    # true: loop topics in shared memory on this host (docs/processes-and-topics.md "Data-sharing"); --data-sharing
  # Several hosts (docs/fleets-hosts-vendors.md "Several hosts"), all optional:
  # interfaces: [IPV4, …] (with loopback_only: false), initial_peers: ["IPV4[:PORT]", …],
  # multicast_discovery: true, discovery_server: "IPV4:PORT", discovery_server_id: 0
  # (its fastdds discovery -i)
  security:              # DDS Security (docs/security.md); off while dir is ""
    dir: ""              # folder written by scripts/secure-setup; --secure DIR overrides
    identity: allocator  # its allocator/ certificate, key and permissions
    rejoin_after_s: 5    # [s] a peer never authenticated and an input never matched this long: a new participant (docs/security.md); 0 = never
  accept_any_writer: false  # true: every writer of a loop topic steers; false: the first one
                            # heard, others dropped and logged
                            # (docs/failsafes-and-restarts.md "Failsafes")
cpus: ""                         # CPUs it runs on, as taskset -c takes them ("0", "0-1"); "" = any (docs/performance.md); --cpus
rate_hz: 200                     # wrench commands expected [Hz] (the controller's): its timer; each command is allocated as it arrives; <= 1000
# A wrench command with a component beyond this × the most the thrusters can produce on that
# axis (ThrusterLayout::max_wrench, docs/configuration.md "Limits and bounds") is dropped and
# counted; below it the allocator scales what it cannot reach. Measured requests (lockstep,
# config/paper): the tuned gains ask at most 8.5× (surge, at t = 0), Table 3's gains read literally
# 6600× (heave); 20000 is 3× that, and still drops a 1e9 N (or N·m) wrench on any axis (>= 35000×).
wrench_reject_factor: 20000
vehicle_file: ../bluerov2-heavy/vehicle.yaml       # the thruster layout (its thrusters: section) and its limits
# The allocator as the driver that inverts the T200's datasheet (docs/thruster-dynamics.md
# "Filling a curve from a datasheet"): each thrust is sent as the command the vehicle file's
# linear-driver curves turn into it. Without it the four vertical thrusters, which sit near zero
# (the vehicle is 1 N heavy), answer small roll and pitch moments with nothing (the neutral band)
# or a fifth of them, and a sway thrust's roll moment (the horizontal thrusters are 8.5 cm below
# the CG) goes uncancelled: the 420 s survey on the truth rolled to 13.9° with the ASM's roll d̂
# pinned at its bound; with it 0.43° (docs/seabed.md "The full survey").
invert_thruster_curves: true
# Stale-input failsafe, real time only (docs/failsafes-and-restarts.md "Failsafes"): once a wrench
# command has arrived, none for timeout_s of wall time (a dead or hung controller) and the allocator
# commands zero thrust at rate_hz, ThrusterCommand.failsafe = true, until wrench commands come again
# (logged once each way). 0.2 s = 40 periods of the 200 Hz controller: far above its measured
# jitter, and well inside the 0.5 s in which the vehicle must stop being driven by a dead
# controller's last wrench (the UUV Simulator thruster manager's timeout, ArduSub's lost-pilot-input
# action). It is also how long wrench_cmd stays locked to its writer after it went silent
# (dds.accept_any_writer).
failsafe:
  timeout_s: 0.2
