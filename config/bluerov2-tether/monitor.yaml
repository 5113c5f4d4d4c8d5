# rov_monitor — live view, recording and the metrics of DESIGN.md §6.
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
    identity: monitor    # its monitor/ certificate, key and permissions
    rejoin_after_s: 5    # [s] a peer never authenticated and an input never matched this long: a new participant (docs/security.md); 0 = never
cpus: ""                         # CPUs it runs on, as taskset -c takes them ("0", "0-1"); "" = any (docs/performance.md); --cpus
display_hz: 5                    # console refresh [Hz], at most 30 (plain-line mode prints once a second)
settle_after_s: 10               # metrics window starts here [s], DESIGN.md §6
progress_every_s: 0.1            # report the record's progress to a lockstep plant this often [s, sim]
# With dds.data_sharing: a recorded topic's reader that is woken waits this long, then takes what
# came meanwhile at once (one wake-up per batch, not per sample; docs/processes-and-topics.md
# "Data-sharing") [s, wall]; 0 = every sample as it comes; at most 0.1 (real time), 0.02 (lockstep).
# Over UDP samples are always taken as they come.
data_sharing_batch:
  realtime_s: 0.02               # 4 states a batch at 200 Hz; the dashboard refreshes at display_hz
  lockstep_s: 0.005              # tens of steps: far inside the plant's lockstep.recorder_lead_s
vehicle_file: vehicle.yaml       # the vehicle: thrust columns f1..fN and the bars' limits
reference_file: controller.yaml  # its reference: section scores a controller that publishes no
                                 # rovsim/controller_status (docs/own-controller.md "Scoring")
duration_s: 30                   # stop after this much sim time [s], T = 30 s (§III.B); 0 = Ctrl-C
# What the record says of its own completeness (summary.json "record", the log, the dashboard).
continuity:
  outage_after_s: 0.25       # [s] a gap between two samples of a topic longer than this is an outage
                             # (wall time in real time, sim time in lockstep)
  late_start_after_s: 0.1    # [s] a record whose first state is later than this starts late
  reset_after_s: 0.5         # [s] sim time going back by more is a reset (a new run); less, a rewind
record_tether: true              # also record rovsim/tether (tether.csv) and show its tension (docs/waves-and-tether.md)
