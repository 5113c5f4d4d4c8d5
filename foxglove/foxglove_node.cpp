#include "foxglove/foxglove_node.h"

#include <array>
#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "command/command_msg.h"
#include "common/log.h"
#include "common/topic_endpoints.h"
#include "common/topic_names.h"
#include "foxglove/client_command.h"
#include "foxglove/foxglove_config.h"
#include "foxglove/rate_cap.h"
#include "foxglove/scene.h"
#include "foxglove/seabed_scene.h"
#include "foxglove/tether_scene.h"
#include "foxglove/well_known_schemas.h"
#include "foxglove/ws_server.h"
#include "idl/idl_schema.h"
#include "monitor/state_topic_listener.h"
#include "vehicle/vehicle_file.h"

namespace rovsim {

namespace {

double steady_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::uint64_t log_time_ns(double sim_time) {
  return sim_time > 0.0 ? static_cast<std::uint64_t>(sim_time * 1e9 + 0.5) : 0;
}

// A typed sample as CDR, by its own fastddsgen type (foxglove_node.h says why).
template <typename PubSubType>
class CdrSerializer {
 public:
  bool serialize(const typename PubSubType::type& sample) {
    auto* s = const_cast<typename PubSubType::type*>(&sample);
    const std::uint32_t size = type_.getSerializedSizeProvider(s)();
    if (payload_.max_size < size) payload_.reserve(size);
    payload_.length = 0;
    payload_.pos = 0;
    return type_.serialize(s, &payload_);
  }
  const std::uint8_t* data() const { return payload_.data; }
  std::size_t size() const { return payload_.length; }

 private:
  PubSubType type_;
  eprosima::fastrtps::rtps::SerializedPayload_t payload_;
};

// One vehicle: a participant of its own (its topic names and key), a reader per topic, the
// scene, and the command writers for clientPublish.
class VehicleBridge {
 public:
  VehicleBridge(const DdsSettings& dds, std::uint32_t vehicle, const FoxgloveConfig& config,
                const VehicleDescription& description, foxglove::WsServer& server,
                foxglove::SeabedView* seabed_view)
      : settings_(with_vehicle(dds, vehicle)),
        config_(config),
        server_(server),
        participant_(settings_, "rov_foxglove"),
        scene_(vehicle == 1 ? "rov1" : "rov" + std::to_string(vehicle), description.size,
               description.layout, config.scene),
        tether_scene_("rov" + std::to_string(vehicle) + "/tether"),
        tf_cap_(config.max_channel_hz, config.rate_cap_burst_s),
        error_cap_(config.max_channel_hz, config.rate_cap_burst_s),
        seabed_view_(seabed_view),
        beams_cap_(config.max_channel_hz, config.rate_cap_burst_s) {
    // The topic table (common/topics.h), one line per topic: a topic added there needs its line
    // here, with its IDL file's name.
    relay<msg::VehicleStatePubSubType>(topics::kState, "VehicleState", TopicQos::kView);
    relay<msg::WrenchCommandPubSubType>(topics::kWrenchCommand, "WrenchCommand", TopicQos::kView);
    relay<msg::ThrusterCommandPubSubType>(topics::kThrustCommand, "ThrusterCommand",
                                          TopicQos::kView);
    relay<msg::DisturbancePubSubType>(topics::kDisturbance, "Disturbance", TopicQos::kView);
    relay<msg::ControllerStatusPubSubType>(topics::kControllerStatus, "ControllerStatus",
                                           TopicQos::kView);
    relay<msg::DisturbanceCommandPubSubType>(topics::kDisturbanceCommand, "DisturbanceCommand",
                                             TopicQos::kLatched);
    relay<msg::DisturbanceActivePubSubType>(topics::kDisturbanceActive, "DisturbanceActive",
                                            TopicQos::kLatched);
    relay<msg::ControllerCommandPubSubType>(topics::kControllerCommand, "ControllerCommand",
                                            TopicQos::kLatched);
    relay<msg::RecorderProgressPubSubType>(topics::kRecorderProgress, "RecorderProgress",
                                           TopicQos::kLatched);
    relay<msg::DvlSamplePubSubType>(topics::kDvl, "DvlSample", TopicQos::kView);
    relay<msg::DepthSamplePubSubType>(topics::kDepth, "DepthSample", TopicQos::kView);
    relay<msg::AhrsSamplePubSubType>(topics::kAhrs, "AhrsSample", TopicQos::kView);
    relay<msg::UsblSamplePubSubType>(topics::kUsbl, "UsblSample", TopicQos::kView);
    relay<msg::NavStatePubSubType>(topics::kNavState, "NavState", TopicQos::kView);
    relay<msg::SensorCommandPubSubType>(topics::kSensorCommand, "SensorCommand",
                                        TopicQos::kLatched);
    relay<msg::SeabedContactPubSubType>(topics::kSeabedContact, "SeabedContact", TopicQos::kView);
    relay<msg::AltimeterSamplePubSubType>(topics::kAltimeter, "AltimeterSample", TopicQos::kView);
    relay<msg::TetherPubSubType>(topics::kTether, "Tether", TopicQos::kView);

    tf_channel_ =
        server_.add_channel({0, wire("rovsim/tf"), "json", "foxglove.FrameTransform",
                             foxglove::well_known_schema("foxglove.FrameTransform"), "jsonschema"});
    scene_channel_ =
        server_.add_channel({0, wire("rovsim/scene"), "json", "foxglove.SceneUpdate",
                             foxglove::well_known_schema("foxglove.SceneUpdate"), "jsonschema"});
    error_channel_ = server_.add_channel({0, wire("rovsim/tracking_error"), "json",
                                          foxglove::kTrackingErrorSchemaName,
                                          foxglove::tracking_error_schema(), "jsonschema"});
    if (config.dvl_beams) {
      beam_directions_ = dvl_beam_directions(*config.dvl_beams);
      beams_channel_ =
          server_.add_channel({0, wire("rovsim/dvl_beams"), "json", "foxglove.SceneUpdate",
                               foxglove::well_known_schema("foxglove.SceneUpdate"), "jsonschema"});
    }
  }
  VehicleBridge(const VehicleBridge&) = delete;
  VehicleBridge& operator=(const VehicleBridge&) = delete;

  // The SceneUpdate of the latest state, from the node's own thread at scene_hz: its text
  // (the paths, up to scene.path_points each) is built there, never in a DDS callback, which in
  // a container runs on the writer's thread.
  void publish_scene() {
    double tether_t = 0.0;
    const std::string tether = tether_scene_.take_update(tether_t);  // foxglove/tether_scene.h
    send_json(scene_channel_, tether_t, tether);
    std::optional<foxglove::VehicleScene> copy;
    {
      std::lock_guard<std::mutex> lock(scene_mutex_);
      if (!has_state_ || scene_.time() == scene_time_) return;  // nothing new
      scene_time_ = scene_.time();
      copy.emplace(scene_);  // the text is built outside the lock: the callbacks never wait
    }
    send_json(scene_channel_, copy->time(), copy->scene_update_json());
  }

  // clientPublish on `topic` (a wire name): nothing if the topic is no command topic of this
  // vehicle; else "" when written, or why it was refused.
  std::optional<std::string> client_publish(const std::string& topic, const std::uint8_t* data,
                                            std::size_t size) {
    InjectRequest::Target target;
    if (topic == wire(topics::kDisturbanceCommand)) {
      target = InjectRequest::Target::kDisturbance;
    } else if (topic == wire(topics::kControllerCommand)) {
      target = InjectRequest::Target::kController;
    } else {
      return std::nullopt;
    }
    const foxglove::ClientCommand command = foxglove::parse_client_command(target, data, size);
    if (!command.request) return command.error;
    const char* why = nullptr;
    if (target == InjectRequest::Target::kDisturbance) {
      msg::DisturbanceCommand sample;
      to_msg(command.request->disturbance, sample);
      sample.command_id(new_command_id());
      sample.sim_time(0.0);
      why = invalid_reason(sample);
      if (why == nullptr) disturbance_writer().write(sample);
    } else {
      msg::ControllerCommand sample;
      to_msg(command.request->steering, sample);
      sample.command_id(new_command_id());
      sample.sim_time(0.0);
      why = invalid_reason(sample);
      if (why == nullptr) controller_writer().write(sample);
    }
    if (why != nullptr) return std::string(why);
    log_line("clientPublish on %s: %s", topic.c_str(), command.request->summary.c_str());
    return std::string();
  }

 private:
  static DdsSettings with_vehicle(DdsSettings settings, std::uint32_t vehicle) {
    settings.vehicle_id = vehicle;
    return settings;
  }
  std::string wire(const std::string& topic) const {
    return wire_topic_name(topic, settings_.vehicle_id, settings_.ros2_names);
  }

  template <typename PubSubType>
  void relay(const char* topic, const char* idl_type, TopicQos qos) {
    const std::uint32_t channel = server_.add_channel(
        {0, wire(topic), "cdr", idl_schema_name(idl_type), idl_schema(idl_type), "omgidl"});
    auto cap =
        std::make_shared<foxglove::RateCap>(config_.max_channel_hz, config_.rate_cap_burst_s);
    auto cdr = std::make_shared<CdrSerializer<PubSubType>>();
    using Sample = typename PubSubType::type;
    readers_.push_back(std::make_shared<TopicReader<PubSubType>>(
        participant_, topic, qos, [this, channel, cap, cdr](const Sample& s) {
          on_sample(s);
          if (!cap->admit(steady_s()) || !cdr->serialize(s)) return;
          server_.publish(channel, log_time_ns(s.sim_time()), cdr->data(), cdr->size());
        }));
  }

  // The scene's inputs; every other topic only passes through.
  template <typename Sample>
  void on_sample(const Sample&) {}
  void on_sample(const msg::VehicleState& s) {
    Vector6d eta;
    for (int i = 0; i < 6; ++i) eta[i] = s.eta()[static_cast<std::size_t>(i)];
    std::string tf;
    {
      std::lock_guard<std::mutex> lock(scene_mutex_);
      scene_.on_state(s.sim_time(), eta, s.thrust());
      has_state_ = true;
      if (tf_cap_.admit(steady_s())) tf = scene_.frame_transform_json();
    }
    send_json(tf_channel_, s.sim_time(), tf);
    if (seabed_view_ != nullptr) seabed_view_->follow(s.sim_time(), eta.head<3>());
  }
  // The DVL's beams (small: four segments), built here.
  void on_sample(const msg::DvlSample& s) {
    if (beams_channel_ == 0 || !beams_cap_.admit(steady_s())) return;
    std::array<double, kDvlBeams> range{};
    std::array<bool, kDvlBeams> valid{};
    for (std::size_t k = 0; k < range.size(); ++k) {
      range[k] = s.beam_range_m()[k];
      valid[k] = s.beam_valid()[k];
    }
    send_json(beams_channel_, s.sim_time(),
              foxglove::dvl_beams_scene_update_json(s.sim_time(), scene_prefix(),
                                                    scene_.base_frame(), beam_directions_, range,
                                                    valid, config_.seabed_scene));
  }
  std::string scene_prefix() const {
    return settings_.vehicle_id == 1 ? "rov1" : "rov" + std::to_string(settings_.vehicle_id);
  }
  void on_sample(const msg::ControllerStatus& s) {
    Vector6d eta_d, error;
    for (int i = 0; i < 6; ++i) {
      eta_d[i] = s.eta_d()[static_cast<std::size_t>(i)];
      error[i] = s.error()[static_cast<std::size_t>(i)];
    }
    bool send = false;
    {
      std::lock_guard<std::mutex> lock(scene_mutex_);
      scene_.on_reference(s.sim_time(), eta_d);
      send = error_cap_.admit(steady_s());
    }
    if (send)
      send_json(error_channel_, s.sim_time(), foxglove::tracking_error_json(s.sim_time(), error));
  }
  void on_sample(const msg::Tether& s) {
    tether_scene_.on_tether(s.sim_time(), s.node_position_ned(), s.vehicle_tension_n(),
                            s.top_tension_n(), s.max_tension_n(), s.breaking_strength_n(),
                            s.over_breaking_strength());
  }
  void send_json(std::uint32_t channel, double t, const std::string& text) {
    if (text.empty()) return;
    server_.publish(channel, log_time_ns(t), reinterpret_cast<const std::uint8_t*>(text.data()),
                    text.size());
  }

  // Created at the first command: a writer that never writes should not make a reader match it.
  TopicWriter<msg::DisturbanceCommandPubSubType>& disturbance_writer() {
    if (!disturbance_writer_) {
      disturbance_writer_ = std::make_unique<TopicWriter<msg::DisturbanceCommandPubSubType>>(
          participant_, topics::kDisturbanceCommand, TopicQos::kLatched);
    }
    return *disturbance_writer_;
  }
  TopicWriter<msg::ControllerCommandPubSubType>& controller_writer() {
    if (!controller_writer_) {
      controller_writer_ = std::make_unique<TopicWriter<msg::ControllerCommandPubSubType>>(
          participant_, topics::kControllerCommand, TopicQos::kLatched);
    }
    return *controller_writer_;
  }

  DdsSettings settings_;
  const FoxgloveConfig& config_;
  foxglove::WsServer& server_;
  DdsParticipant participant_;
  std::mutex scene_mutex_;
  foxglove::VehicleScene scene_;
  foxglove::TetherScene tether_scene_;
  bool has_state_ = false;
  double scene_time_ = -1.0;  // [s] of the last SceneUpdate sent
  foxglove::RateCap tf_cap_;
  foxglove::RateCap error_cap_;
  std::uint32_t tf_channel_ = 0;
  std::uint32_t scene_channel_ = 0;
  std::uint32_t error_channel_ = 0;
  foxglove::SeabedView* seabed_view_;  // null without a seabed
  foxglove::RateCap beams_cap_;
  std::uint32_t beams_channel_ = 0;  // 0: no beams (no sensors_file)
  std::array<Vector3d, kDvlBeams> beam_directions_{};
  std::vector<std::shared_ptr<void>> readers_;
  std::unique_ptr<TopicWriter<msg::DisturbanceCommandPubSubType>> disturbance_writer_;
  std::unique_ptr<TopicWriter<msg::ControllerCommandPubSubType>> controller_writer_;
};

std::optional<int> port_option;  // --port

int run_foxglove(NodeContext& node) {
  FoxgloveConfig config = FoxgloveConfig::from_config(node.config);
  if (port_option) {
    if (*port_option < 1 || *port_option > 65535) {
      throw ConfigError("--port " + std::to_string(*port_option) + ": must be in 1..65535");
    }
    config.port = *port_option;
  }
  const VehicleDescription description = VehicleDescription::load(config.vehicle_file);

  std::mutex bridges_mutex;
  std::map<std::uint32_t, std::unique_ptr<VehicleBridge>> bridges;
  foxglove::ServerOptions options;
  options.name = node.name;
  options.address = config.address;
  options.port = config.port;
  options.queue_frames = config.client_queue_frames;
  options.send_buffer_bytes = config.client_send_buffer_bytes;
  foxglove::WsServer server(
      options,
      [&](const foxglove::ClientChannel& channel, const std::uint8_t* data,
          std::size_t size) -> std::string {
        if (channel.encoding != "json") {
          return "clientPublish takes encoding json ({\"command\": \"preset medium\"}), not " +
                 channel.encoding;
        }
        std::lock_guard<std::mutex> lock(bridges_mutex);
        for (auto& [vehicle, bridge] : bridges) {
          if (auto result = bridge->client_publish(channel.topic, data, size)) return *result;
        }
        return "no command topic " + channel.topic +
               " (clientPublish takes a vehicle's rovsim/disturbance_cmd and "
               "rovsim/controller_cmd)";
      });
  server.start();
  log_line("serving %s on ws://%s:%d; vehicles: %s", foxglove::kSubprotocol, config.address.c_str(),
           server.port(),
           config.vehicles.empty() ? "every one found on the domain" : "as configured");
  // The seabed's mesh, latched once for every client (foxglove/seabed_scene.h).
  std::unique_ptr<foxglove::SeabedView> seabed_view;
  if (config.seabed) {
    const std::uint32_t channel =
        server.add_channel({0, wire_topic_name("rovsim/seabed", 1, node.dds.ros2_names), "json",
                            "foxglove.SceneUpdate",
                            foxglove::well_known_schema("foxglove.SceneUpdate"), "jsonschema"});
    seabed_view = std::make_unique<foxglove::SeabedView>(*config.seabed, config.seabed_scene,
                                                         server, channel);
    log_line("seabed: %s on rovsim/seabed (%s)", config.seabed_file.c_str(),
             config.seabed->is_flat() ? "flat: a patch about the vehicle" : "its grid's mesh");
  }

  std::unique_ptr<StateTopicListener> listener;
  std::unique_ptr<DdsParticipant> discovery;
  if (config.vehicles.empty()) {
    listener = std::make_unique<StateTopicListener>(node.dds.ros2_names);
    discovery =
        std::make_unique<DdsParticipant>(node.dds, node.name + " discovery", listener.get());
  }
  // Ticks at scene_hz (each vehicle's SceneUpdate); looks for new vehicles every
  // discovery_period_s.
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(1.0 / config.scene_hz));
  double next_discovery_s = 0.0;
  do {
    if (steady_s() >= next_discovery_s) {
      next_discovery_s = steady_s() + config.discovery_period_s;
      const std::set<std::uint32_t> wanted =
          listener ? listener->vehicles()
                   : std::set<std::uint32_t>(config.vehicles.begin(), config.vehicles.end());
      for (std::uint32_t vehicle : wanted) {
        if (bridges.count(vehicle) != 0) continue;
        // Entities are made here, never in a discovery callback (a DDS thread).
        auto bridge = std::make_unique<VehicleBridge>(node.dds, vehicle, config, description,
                                                      server, seabed_view.get());
        std::lock_guard<std::mutex> lock(bridges_mutex);
        bridges[vehicle] = std::move(bridge);
        log_line("vehicle %u: its topics are channels now", vehicle);
      }
    }
    for (auto& [vehicle, bridge] : bridges) bridge->publish_scene();
  } while (!node.shutdown.wait_for(period));

  // The server first (no more clientPublish calls into the bridges), then the bridges' readers
  // (no more publish calls into the server).
  server.stop();
  const foxglove::ServerStats stats = server.stats();
  {
    std::lock_guard<std::mutex> lock(bridges_mutex);
    bridges.clear();
  }
  log_line(
      "stopped: %llu frames queued for clients, %llu dropped from slow clients' queues, "
      "%llu clientPublish messages refused",
      static_cast<unsigned long long>(stats.frames_queued),
      static_cast<unsigned long long>(stats.frames_dropped),
      static_cast<unsigned long long>(stats.publish_refused));
  return 0;
}

}  // namespace

NodeSpec foxglove_node() {
  return {"rov_foxglove", "serves every rovsim topic to Foxglove / Lichtblick over WebSocket",
          [](CLI::App& app) {
            app.add_option("--port", port_option, "TCP port to listen on, overrides the port key");
          },
          run_foxglove};
}

}  // namespace rovsim
