#include "mavlink/mavlink_config.h"

namespace rovsim {

namespace {
int get_port(const ConfigNode& config, const std::string& key, int default_value, int lo) {
  const int port = config.get(key, default_value);
  if (port < lo || port > 65535) {
    config.fail(key, "must be in " + std::to_string(lo) + "..65535, got " + std::to_string(port));
  }
  return port;
}
}  // namespace

MavlinkConfig MavlinkConfig::from_config(const ConfigNode& config) {
  MavlinkConfig c;
  c.address = config.get("address", c.address);
  if (c.address.empty()) config.fail("address", "must not be empty");
  c.port = get_port(config, "port", c.port, 0);
  c.gcs_address = config.get("gcs_address", c.gcs_address);
  if (c.gcs_address.empty()) config.fail("gcs_address", "must not be empty");
  c.gcs_port = get_port(config, "gcs_port", c.gcs_port, 1);
  c.max_peers = static_cast<int>(config.get_in_range("max_peers", c.max_peers, 1, 64));
  c.peer_timeout_s = config.get_in_range("peer_timeout_s", c.peer_timeout_s, 0.1, 3600.0);
  c.loop_hz = config.get_in_range("loop_hz", c.loop_hz, 1.0, 1000.0);
  c.receive_buffer_bytes = static_cast<int>(
      config.get_in_range("receive_buffer_bytes", c.receive_buffer_bytes, 4096.0, 1e8));
  c.max_datagrams_per_tick = static_cast<int>(
      config.get_in_range("max_datagrams_per_tick", c.max_datagrams_per_tick, 1.0, 1e6));
  c.max_datagram_bytes = static_cast<int>(
      config.get_in_range("max_datagram_bytes", c.max_datagram_bytes, 280.0, 65507.0));
  c.state_from_estimate =
      config.get_choice("state_source", "truth", {"truth", "estimate"}) == "estimate";
  const ConfigNode origin = config.section("origin");
  c.origin_latitude_deg = origin.get_in_range("latitude_deg", c.origin_latitude_deg, -89.0, 89.0);
  c.origin_longitude_deg =
      origin.get_in_range("longitude_deg", c.origin_longitude_deg, -180.0, 180.0);
  const ConfigNode water = config.section("water");
  c.water_density_kg_m3 = water.get_in_range("density_kg_m3", c.water_density_kg_m3, 900.0, 1100.0);
  c.gravity_m_s2 = water.get_in_range("gravity_m_s2", c.gravity_m_s2, 9.7, 9.9);
  c.surface_pressure_hpa =
      water.get_in_range("surface_pressure_hpa", c.surface_pressure_hpa, 800.0, 1100.0);
  c.water_temperature_c = water.get_in_range("temperature_c", c.water_temperature_c, -2.0, 40.0);
  const ConfigNode streams = config.section("streams");
  for (int i = 0; i < mavlink::kStreamCount; ++i) {
    const auto s = static_cast<mavlink::Stream>(i);
    c.streams.hz[i] = streams.get_in_range(mavlink::stream_key(s), c.streams.hz[i], 0.0, 100.0);
  }
  const ConfigNode pilot = config.section("pilot");
  c.dead_zone = pilot.get_in_range("dead_zone", c.dead_zone, 0.0, 0.5);
  c.gain = pilot.get_in_range("gain", c.gain, 0.1, 1.0);
  using mavlink::Param;
  const auto read = [&](const ConfigNode& node, const char* key, Param p) {
    const mavlink::ParamSpec& s = mavlink::param_spec(p);
    c.parameters.set(p, node.get_in_range(key, s.default_value, s.min, s.max));
  };
  c.parameters.set(Param::kJsGainDefault, c.gain);
  c.parameters.set(Param::kJsDeadzone, c.dead_zone);
  read(pilot, "speed_up_cm_s", Param::kPilotSpeedUp);
  read(pilot, "speed_down_cm_s", Param::kPilotSpeedDn);
  read(pilot, "speed_cm_s", Param::kPilotSpeed);
  read(pilot, "yaw_rate_deg_s", Param::kPilotYawRate);
  read(pilot, "gain_min", Param::kJsGainMin);
  read(pilot, "gain_max", Param::kJsGainMax);
  read(pilot, "gain_steps", Param::kJsGainSteps);
  read(config, "gcs_sysid", Param::kSysidMygcs);
  const ConfigNode failsafe = config.section("failsafe");
  read(failsafe, "gcs_enable", Param::kFsGcsEnable);
  read(failsafe, "gcs_timeout_s", Param::kFsGcsTimeout);
  read(failsafe, "pilot_input", Param::kFsPilotInput);
  read(failsafe, "pilot_timeout_s", Param::kFsPilotTimeout);
  c.controller_timeout_s =
      config.get_in_range("controller_timeout_s", c.controller_timeout_s, 0.05, 60.0);
  c.vehicle_file = config.resolve_path("vehicle_file", "vehicle.yaml");
  config.reject_unknown_keys();
  return c;
}

}  // namespace rovsim
