# rov_foxglove — the live view in Foxglove or Lichtblick over the Foxglove WebSocket protocol
# (docs/foxglove.md). scripts/launch SCENARIO --foxglove [PORT] starts it with the loop.
dds:
  domain_id: 0
  vehicle_id: 1          # unused: it serves the vehicles below, each on a participant of its own
  ros2_names: false      # true: ROS 2 topic/type names rt/rovsim/…, unkeyed; --ros2
  loopback_only: true
  data_sharing: false    # true: loop topics in shared memory on this host (docs/processes-and-topics.md "Data-sharing"); --data-sharing
cpus: ""                 # CPUs it runs on, as taskset -c takes them; "" = any; --cpus
address: 127.0.0.1       # listen address; 127.0.0.1 (as foxglove_bridge's default) serves this host only, 0.0.0.0 every interface
port: 8765               # TCP port, 1..65535: foxglove_bridge's default, the one Foxglove's "Open connection" proposes
vehicles: []             # vehicle ids to serve, e.g. [1, 2]; [] = every vehicle found live on the domain
discovery_period_s: 0.5  # [s, wall] how often new vehicles are looked for, 0.01..60
# [Hz] the most messages a channel sends a second (wall clock), 0..10000; 0 = no cap. 250 passes
# the loop's fastest topic whole in real time (state at 200 Hz, plant.yaml state_hz) and thins a
# lockstep run, which goes many times faster than a viewer can show.
max_channel_hz: 250
rate_cap_burst_s: 0.1    # [s] 0..10: bursts of max_channel_hz × this pass whole (25 messages: delivery jitter never thins a 200 Hz topic)
scene_hz: 10             # [Hz] SceneUpdate messages per vehicle (the paths grow; 10 Hz is smooth to the eye), at most 60
# Per client: the frames waiting to be sent, the oldest dropped when full, 1..1e6 (about 2 s of
# every channel of one vehicle in real time: state, wrench_cmd, thrust_cmd and tf at 200 Hz,
# the others slower);
client_queue_frames: 2048
# and the bytes handed to its socket before its queue holds, 1024..1e9 (1 MiB: a few hundred ms
# of every channel; a client that reads nothing stops here and loses its oldest frames).
client_send_buffer_bytes: 1048576
vehicle_file: vehicle.yaml  # the hull's box (size_m) and the thrusters' positions, directions and limits, for the scene
# The seabed (docs/seabed.md) and the DVL's beams in the scene (docs/foxglove.md "The seabed"):
seabed_file: ""          # the scenario's seabed.yaml, as plant.yaml's: its mesh on rovsim/seabed, sent once per client; "" = none
sensors_file: ""         # rov_sensors' file: its dvl.beams geometry draws the DVL's beams on rovsim/dvl_beams; "" = none
scene:
  path_spacing_m: 0.05      # [m] > 0: a travelled/reference path point is kept when this far from the last
  path_points: 1000         # the longest a path grows, 2..1e6 (the oldest points go first)
  arrow_full_thrust_m: 1.0  # [m] > 0: a thruster's arrow at its limit (forward or reverse); shorter in proportion
  seabed_max_vertices: 100000    # 4..1e7: a grid with more samples is thinned to every n-th (a 316 × 316 grid whole: one ~12 MB message)
  seabed_flat_patch_half_m: 50   # [m] > 0: a flat seabed is a square this half-width about the vehicle, moved when it strays half as far
  dvl_beam_no_hit_m: 1.0         # [m] > 0: a beam without a hit is drawn this long (grey)
