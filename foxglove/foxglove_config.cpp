#include "foxglove/foxglove_config.h"

#include <cstdlib>
#include <filesystem>

#include "seabed/seabed_file.h"
#include "sensors/sensors_config.h"

namespace rovsim {

namespace {
constexpr double kMaxChannelHz = 10000.0;  // [Hz] above any topic's rate (common/rate_limits.h)
constexpr double kMaxSceneHz = 60.0;       // [Hz] a display's refresh
constexpr double kMaxQueueFrames = 1e6;
constexpr double kMaxSendBufferBytes = 1e9;
}  // namespace

FoxgloveConfig FoxgloveConfig::from_config(const ConfigNode& config) {
  FoxgloveConfig c;
  c.address = config.get("address", c.address);
  if (c.address.empty()) config.fail("address", "must not be empty");
  c.port = config.get("port", c.port);
  if (c.port < 1 || c.port > 65535) {
    config.fail("port", "must be in 1..65535, got " + std::to_string(c.port));
  }
  for (const std::string& text : config.get_strings("vehicles")) {
    char* end = nullptr;
    const long id = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || id < 1 || id > 0xffffffffL) {
      config.fail("vehicles", "'" + text + "' is not a vehicle id (an integer >= 1)");
    }
    c.vehicles.push_back(static_cast<std::uint32_t>(id));
  }
  c.discovery_period_s =
      config.get_in_range("discovery_period_s", c.discovery_period_s, 0.01, 60.0);
  c.max_channel_hz = config.get_in_range("max_channel_hz", c.max_channel_hz, 0.0, kMaxChannelHz);
  c.rate_cap_burst_s = config.get_in_range("rate_cap_burst_s", c.rate_cap_burst_s, 0.0, 10.0);
  c.scene_hz = config.get_rate_hz("scene_hz", c.scene_hz, kMaxSceneHz);
  c.client_queue_frames = static_cast<std::size_t>(config.get_in_range(
      "client_queue_frames", static_cast<double>(c.client_queue_frames), 1.0, kMaxQueueFrames));
  c.client_send_buffer_bytes = static_cast<std::size_t>(config.get_in_range(
      "client_send_buffer_bytes", static_cast<double>(c.client_send_buffer_bytes), 1024.0,
      kMaxSendBufferBytes));
  c.vehicle_file = config.resolve_path("vehicle_file", "vehicle.yaml");
  const ConfigNode scene = config.section("scene");
  c.scene.path_spacing_m = scene.get_positive("path_spacing_m", c.scene.path_spacing_m);
  c.scene.path_points = static_cast<std::size_t>(
      scene.get_in_range("path_points", static_cast<double>(c.scene.path_points), 2.0, 1e6));
  c.scene.arrow_full_thrust_m =
      scene.get_positive("arrow_full_thrust_m", c.scene.arrow_full_thrust_m);
  c.seabed_scene.max_vertices = static_cast<std::size_t>(scene.get_in_range(
      "seabed_max_vertices", static_cast<double>(c.seabed_scene.max_vertices), 4.0, 1e7));
  c.seabed_scene.flat_patch_half_m =
      scene.get_positive("seabed_flat_patch_half_m", c.seabed_scene.flat_patch_half_m);
  c.seabed_scene.no_hit_length_m =
      scene.get_positive("dvl_beam_no_hit_m", c.seabed_scene.no_hit_length_m);
  c.seabed_file = seabed_file_key(config);
  if (!c.seabed_file.empty()) c.seabed = SeabedDescription::load(c.seabed_file).seabed;
  const std::string sensors_file = config.get("sensors_file", std::string());
  if (!sensors_file.empty()) {
    std::filesystem::path p(sensors_file);
    if (p.is_relative()) p = std::filesystem::path(config.file()).parent_path() / p;
    c.sensors_file = p.lexically_normal().string();
    c.dvl_beams = SensorsConfig::from_config(ConfigNode::load_file(c.sensors_file)).dvl.beams;
  }
  config.reject_unknown_keys();
  return c;
}

}  // namespace rovsim
