// rov_foxglove's YAML (config/paper/foxglove.yaml documents every key with its default and
// source). Loaded and checked before anything starts: a bad value names the file and the key.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/config.h"
#include "foxglove/scene.h"
#include "foxglove/seabed_scene.h"
#include "seabed/seabed.h"
#include "sensors/dvl_beams.h"

namespace rovsim {

struct FoxgloveConfig {
  std::string address = "127.0.0.1";       // listen address (loopback: this host only)
  int port = 8765;                         // foxglove_bridge's default port
  std::vector<std::uint32_t> vehicles;     // empty: every vehicle found live on the domain
  double discovery_period_s = 0.5;         // [s, wall] how often new vehicles are looked for
  double max_channel_hz = 250.0;           // [Hz] per channel and vehicle; 0 = no cap
  double rate_cap_burst_s = 0.1;           // [s] bursts of max_channel_hz · this pass whole
  double scene_hz = 10.0;                  // [Hz] SceneUpdate messages per vehicle
  std::size_t client_queue_frames = 2048;  // per client, the oldest dropped when full
  std::size_t client_send_buffer_bytes = 1 << 20;  // handed to the socket, per client
  std::string vehicle_file;  // resolved path: the hull's size and the thrusters
  foxglove::SceneSettings scene;
  // The seabed's mesh and the DVL's beams (foxglove/seabed_scene.h), scene.seabed_* keys.
  foxglove::SeabedSceneSettings seabed_scene;
  // seabed_file: the scenario's seabed.yaml, as rov_plant's and rov_sensors' ("": none, no
  // mesh); sensors_file: rov_sensors' file, whose dvl.beams geometry draws the DVL's beams
  // ("": none, no beams).
  std::string seabed_file;
  std::optional<Seabed> seabed;
  std::string sensors_file;
  std::optional<DvlBeamsConfig> dvl_beams;

  // Reads every key above (not dds.*, cpus or clock, which node_main reads) and rejects
  // unknown keys. Throws ConfigError naming the file and key.
  static FoxgloveConfig from_config(const ConfigNode& config);
};

}  // namespace rovsim
