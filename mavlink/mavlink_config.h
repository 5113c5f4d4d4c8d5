// rov_mavlink's YAML (config/paper/mavlink.yaml documents every key with its default and
// source). Loaded and checked before anything starts: a bad value names the file and the key.
#pragma once

#include <string>

#include "common/config.h"
#include "mavlink/parameters.h"
#include "mavlink/streams.h"

namespace rovsim {

struct MavlinkConfig {
  std::string address = "127.0.0.1";  // listen address (loopback: this host only)
  int port = 14555;                   // UDP port vehicle 1 listens on; vehicle N: port + N − 1
  std::string gcs_address = "127.0.0.1";    // where telemetry goes before any peer has spoken
  int gcs_port = 14550;                     // QGroundControl's default UDP port
  int max_peers = 8;                        // peers answered at once (the oldest silent one goes)
  double peer_timeout_s = 10.0;             // [s, wall] a peer silent this long is no longer served
  double loop_hz = 100.0;                   // [Hz, wall] socket polls and stream ticks
  int receive_buffer_bytes = 1 << 20;       // SO_RCVBUF: a burst of datagrams waits here
  int max_datagrams_per_tick = 2000;        // read per tick at most: a flood cannot starve a tick
  int max_datagram_bytes = 2048;            // longer: dropped whole, counted (a frame is <= 280)
  bool state_from_estimate = false;         // state_source: truth | estimate (rovsim/nav_state)
  double origin_latitude_deg = -35.363261;  // NED origin: ArduPilot SITL's default home (CMAC)
  double origin_longitude_deg = 149.165230;
  double water_density_kg_m3 = 1025.0;    // ρ, sea water, for depth as pressure
  double gravity_m_s2 = 9.80665;          // g, standard gravity
  double surface_pressure_hpa = 1013.25;  // the atmosphere at the surface (ISA sea level)
  double water_temperature_c = 15.0;      // SCALED_PRESSURE2.temperature
  mavlink::StreamRates streams;           // [Hz] each stream's default rate
  double dead_zone = 0.05;                // pilot.dead_zone: of full stick, taken out of each axis
  double gain = 0.5;                      // pilot.gain: JS_GAIN_DEFAULT, ArduSub's default 0.5
  mavlink::Parameters parameters;         // pilot.*, failsafe.* as the parameters start
  std::string vehicle_file;               // resolved path: the thrusters' limits, for PWM
  // [s, wall] the HEARTBEAT reports what rovsim/controller_status says the controller flies; a
  // status older than this is none (disarmed): the controller answers at 200 Hz
  double controller_timeout_s = 1.0;

  // Reads every key above (not dds.*, cpus or clock, which node_main reads) and rejects
  // unknown keys. Throws ConfigError naming the file and key.
  static MavlinkConfig from_config(const ConfigNode& config);
};

}  // namespace rovsim
