#include "monitor/topic_echo.h"

#include <cstdio>
#include <mutex>

#include "common/log.h"
#include "common/topic_endpoints.h"

namespace rovsim {

namespace {

template <typename Sample>
void header(const Sample& s, SampleText& text) {
  text.field("vehicle_id", s.vehicle_id())
      .field("seq", s.seq())
      .field("sim_time", s.sim_time())
      .field("source_time_ns", s.source_time_ns());
}

using PrintText = std::function<void(const std::string&)>;

template <typename PubSubType>
std::shared_ptr<void> subscribe(DdsParticipant& participant, const char* dds_name, TopicQos qos,
                                PrintText print) {
  auto to_text = [print](const typename PubSubType::type& sample) {
    SampleText text;
    describe(sample, text);
    print(text.finish());
  };
  return std::make_shared<TopicReader<PubSubType>>(participant, dds_name, qos, to_text);
}

// Loop topics are read VOLATILE: what is published from now on. Commands should be read
// kLatched, so that echo shows the last one sent before it started.
template <typename PubSubType>
EchoTopic echo_topic(const char* short_name, const char* dds_name, TopicQos qos) {
  return EchoTopic{short_name, dds_name, PubSubType().getName(),
                   [dds_name, qos](DdsParticipant& participant, PrintText print) {
                     return subscribe<PubSubType>(participant, dds_name, qos, std::move(print));
                   }};
}

}  // namespace

const std::vector<EchoTopic>& echo_topics() {
  static const std::vector<EchoTopic> table = {
      echo_topic<msg::VehicleStatePubSubType>("state", topics::kState, TopicQos::kLoop),
      echo_topic<msg::WrenchCommandPubSubType>("wrench_cmd", topics::kWrenchCommand,
                                               TopicQos::kLoop),
      echo_topic<msg::ThrusterCommandPubSubType>("thrust_cmd", topics::kThrustCommand,
                                                 TopicQos::kLoop),
      echo_topic<msg::DisturbancePubSubType>("disturbance", topics::kDisturbance, TopicQos::kLoop),
      echo_topic<msg::ControllerStatusPubSubType>("controller_status", topics::kControllerStatus,
                                                  TopicQos::kLoop),
      echo_topic<msg::DisturbanceCommandPubSubType>("disturbance_cmd", topics::kDisturbanceCommand,
                                                    TopicQos::kLatched),
      echo_topic<msg::DisturbanceActivePubSubType>("disturbance_active", topics::kDisturbanceActive,
                                                   TopicQos::kLatched),
      echo_topic<msg::ControllerCommandPubSubType>("controller_cmd", topics::kControllerCommand,
                                                   TopicQos::kLatched),
      echo_topic<msg::RecorderProgressPubSubType>("recorder_progress", topics::kRecorderProgress,
                                                  TopicQos::kLatched),
      echo_topic<msg::DvlSamplePubSubType>("dvl", topics::kDvl, TopicQos::kLoop),
      echo_topic<msg::DepthSamplePubSubType>("depth", topics::kDepth, TopicQos::kLoop),
      echo_topic<msg::AhrsSamplePubSubType>("ahrs", topics::kAhrs, TopicQos::kLoop),
      echo_topic<msg::UsblSamplePubSubType>("usbl", topics::kUsbl, TopicQos::kLoop),
      echo_topic<msg::NavStatePubSubType>("nav_state", topics::kNavState, TopicQos::kLoop),
      echo_topic<msg::SensorCommandPubSubType>("sensor_cmd", topics::kSensorCommand,
                                               TopicQos::kLatched),
      echo_topic<msg::SeabedContactPubSubType>("seabed_contact", topics::kSeabedContact,
                                               TopicQos::kLoop),
      echo_topic<msg::AltimeterSamplePubSubType>("altimeter", topics::kAltimeter, TopicQos::kLoop),
      echo_topic<msg::TetherPubSubType>("tether", topics::kTether, TopicQos::kLoop),
      // A new topic: one entry here and a describe() overload for its type.
  };
  return table;
}

const EchoTopic* find_echo_topic(const std::string& name) {
  for (const auto& t : echo_topics()) {
    if (name == t.short_name || name == t.dds_name) return &t;
  }
  return nullptr;
}

std::string accepted_echo_topics() {
  std::string short_names, dds_names;
  for (const auto& t : echo_topics()) {
    short_names += (short_names.empty() ? "" : ", ") + t.short_name;
    dds_names += (dds_names.empty() ? "" : ", ") + t.dds_name;
  }
  return short_names + " (or their DDS names " + dds_names + ")";
}

void describe(const msg::VehicleState& s, SampleText& text) {
  header(s, text);
  text.field("eta", s.eta())
      .field("nu", s.nu())
      .field("nu_dot", s.nu_dot())
      .field("thrust", s.thrust())
      .field("command_scale", s.command_scale())
      .field("running", s.running())
      .field("lockstep", s.lockstep())
      .field("thrust_state_seq", s.thrust_state_seq())
      .field("thrust_on_time", s.thrust_on_time());
}

void describe(const msg::WrenchCommand& s, SampleText& text) {
  header(s, text);
  text.field("valid_until", s.valid_until())
      .field("tau", s.tau())
      .field("state_seq", s.state_seq());
}

void describe(const msg::ThrusterCommand& s, SampleText& text) {
  header(s, text);
  text.field("valid_until", s.valid_until())
      .field("thrust", s.thrust())
      .field("requested_wrench", s.requested_wrench())
      .field("achieved_wrench", s.achieved_wrench())
      .field("scale", s.scale())
      .field("saturated", s.saturated())
      .field("wrench_seq", s.wrench_seq())
      .field("state_seq", s.state_seq());
}

void describe(const msg::Disturbance& s, SampleText& text) {
  header(s, text);
  text.field("valid_until", s.valid_until())
      .field("current_ned", s.current_ned())
      .field("current_speed", s.current_speed())
      .field("current_direction_deg", s.current_direction_deg())
      .field("wrench_body", s.wrench_body())
      .enumerator("preset", s.preset(),
                  {"PRESET_NONE", "PRESET_SMALL", "PRESET_MEDIUM", "PRESET_LARGE", "PRESET_CUSTOM"})
      .field("amplitude", s.amplitude())
      .field("wave_velocity_ned", s.wave_velocity_ned())
      .field("wave_acceleration_ned", s.wave_acceleration_ned())
      .field("wave_elevation", s.wave_elevation())
      .enumerator("wave_kind", s.wave_kind(), {"WAVES_NONE", "WAVES_REGULAR", "WAVES_JONSWAP"})
      .field("wave_height", s.wave_height())
      .field("wave_period", s.wave_period())
      .field("wave_direction_deg", s.wave_direction_deg())
      .field("wave_gamma", s.wave_gamma())
      .field("wave_spreading_n", s.wave_spreading_n())
      .field("wave_components", s.wave_components())
      .field("wave_seed", s.wave_seed())
      .field("wave_min_frequency_factor", s.wave_min_frequency_factor())
      .field("wave_max_frequency_factor", s.wave_max_frequency_factor())
      .field("wave_ramp_s", s.wave_ramp_s())
      .field("wave_start_time", s.wave_start_time())
      .field("water_depth", s.water_depth())
      .field("gravity", s.gravity())
      .field("thruster_efficiency", s.thruster_efficiency());
}

namespace {
const std::initializer_list<const char*> kPilotModes = {"PILOT_MANUAL",   "PILOT_STABILIZE",
                                                        "PILOT_ALT_HOLD", "PILOT_POSHOLD",
                                                        "PILOT_GUIDED",   "PILOT_SURFACE"};
const std::initializer_list<const char*> kPilotFailsafes = {
    "PILOT_FAILSAFE_NONE",       "PILOT_FAILSAFE_WARN",    "PILOT_FAILSAFE_DISARM",
    "PILOT_FAILSAFE_DEPTH_HOLD", "PILOT_FAILSAFE_SURFACE", "PILOT_FAILSAFE_NEUTRAL"};
}  // namespace

void describe(const msg::ControllerStatus& s, SampleText& text) {
  header(s, text);
  text.enumerator("law", s.law(), {"LAW_ASM", "LAW_SMC", "LAW_OPEN_LOOP", "LAW_PLUGIN"})
      .enumerator(
          "reference", s.reference(),
          {"REFERENCE_SPIRAL", "REFERENCE_HOLD", "REFERENCE_WAYPOINT", "REFERENCE_ALTITUDE"})
      .field("eta_d", s.eta_d())
      .field("eta_d_dot", s.eta_d_dot())
      .field("eta_d_ddot", s.eta_d_ddot())
      .field("error", s.error())
      .field("surface", s.surface())
      .field("d_hat", s.d_hat())
      .field("k1", s.k1())
      .field("adaptation_frozen", s.adaptation_frozen())
      .field("last_command_id", s.last_command_id())
      .field("law_transfer", s.law_transfer())
      .field("reference_transfer", s.reference_transfer())
      .field("reference_target", s.reference_target())
      .field("failsafe", s.failsafe())
      .field("pilot_active", s.pilot_active())
      .enumerator("pilot_mode", s.pilot_mode(), kPilotModes)
      .field("pilot_armed", s.pilot_armed())
      .enumerator("pilot_gcs_failsafe", s.pilot_gcs_failsafe(), kPilotFailsafes)
      .enumerator("pilot_input_failsafe", s.pilot_input_failsafe(), kPilotFailsafes);
}

namespace {
const std::initializer_list<const char*> kPresets = {"PRESET_NONE", "PRESET_SMALL", "PRESET_MEDIUM",
                                                     "PRESET_LARGE", "PRESET_CUSTOM"};
const std::initializer_list<const char*> kFrames = {"FORCE_FRAME_BODY", "FORCE_FRAME_NED"};
const std::initializer_list<const char*> kWaveKinds = {"WAVES_NONE", "WAVES_REGULAR",
                                                       "WAVES_JONSWAP"};
const std::initializer_list<const char*> kCommandResults = {"COMMAND_NONE", "COMMAND_APPLIED",
                                                            "COMMAND_REJECTED"};
}  // namespace

void describe(const msg::DisturbanceCommand& s, SampleText& text) {
  header(s, text);
  text.field("command_id", s.command_id())
      .enumerator("kind", s.kind(),
                  {"DISTURBANCE_CMD_PRESET", "DISTURBANCE_CMD_SCALE", "DISTURBANCE_CMD_FORCE",
                   "DISTURBANCE_CMD_CURRENT", "DISTURBANCE_CMD_CURRENT_MODEL",
                   "DISTURBANCE_CMD_THRUSTER", "DISTURBANCE_CMD_CLEAR", "DISTURBANCE_CMD_WAVES"})
      .enumerator("preset", s.preset(), kPresets)
      .field("scale", s.scale())
      .field("force", s.force())
      .enumerator("frame", s.frame(), kFrames)
      .field("duration_s", s.duration_s())
      .field("pulse", s.pulse())
      .field("current_speed", s.current_speed())
      .field("current_direction_deg", s.current_direction_deg())
      .field("thruster", s.thruster())
      .enumerator("thruster_action", s.thruster_action(),
                  {"THRUSTER_FAIL", "THRUSTER_RESTORE", "THRUSTER_SET_EFFICIENCY"})
      .field("efficiency", s.efficiency())
      .enumerator("wave_kind", s.wave_kind(), kWaveKinds)
      .field("wave_height", s.wave_height())
      .field("wave_period", s.wave_period())
      .field("wave_direction_deg", s.wave_direction_deg());
}

void describe(const msg::DisturbanceActive& s, SampleText& text) {
  header(s, text);
  text.enumerator("preset", s.preset(), kPresets)
      .field("amplitude", s.amplitude())
      .field("scale", s.scale())
      .field("force_active", s.force_active())
      .field("force", s.force())
      .enumerator("force_frame", s.force_frame(), kFrames)
      .field("force_pulse", s.force_pulse())
      .field("force_start", s.force_start())
      .field("force_until", s.force_until())
      .field("force_remaining_s", s.force_remaining_s())
      .enumerator("current_mode", s.current_mode(),
                  {"CURRENT_MODE_MODEL", "CURRENT_MODE_OFF", "CURRENT_MODE_OVERRIDE"})
      .field("current_speed", s.current_speed())
      .field("current_direction_deg", s.current_direction_deg())
      .field("thruster_efficiency", s.thruster_efficiency())
      .field("last_command_id", s.last_command_id())
      .enumerator("last_command_result", s.last_command_result(), kCommandResults)
      .field("last_command_time", s.last_command_time())
      .field("last_command_detail", s.last_command_detail().to_string())
      .field("recent_command_ids", s.recent_command_ids())
      .enumerators("recent_command_results", s.recent_command_results(), kCommandResults)
      .enumerator("wave_kind", s.wave_kind(), kWaveKinds)
      .field("wave_height", s.wave_height())
      .field("wave_period", s.wave_period())
      .field("wave_direction_deg", s.wave_direction_deg());
}

void describe(const msg::ControllerCommand& s, SampleText& text) {
  header(s, text);
  text.field("command_id", s.command_id())
      .enumerator("kind", s.kind(),
                  {"CONTROLLER_CMD_HOLD", "CONTROLLER_CMD_WAYPOINT", "CONTROLLER_CMD_SPIRAL",
                   "CONTROLLER_CMD_LAW", "CONTROLLER_CMD_PILOT", "CONTROLLER_CMD_ALTITUDE"})
      .field("waypoint", s.waypoint())
      .enumerator("law", s.law(), {"LAW_ASM", "LAW_SMC", "LAW_OPEN_LOOP", "LAW_PLUGIN"})
      .enumerator("pilot_mode", s.pilot_mode(), kPilotModes)
      .field("armed", s.armed())
      .field("sticks", s.sticks())
      .field("pilot_limits", s.pilot_limits())
      .field("altitude_m", s.altitude_m())
      .field("altitude_here", s.altitude_here())
      .enumerator("gcs_failsafe", s.gcs_failsafe(), kPilotFailsafes)
      .enumerator("input_failsafe", s.input_failsafe(), kPilotFailsafes);
}

template <typename Sample>
void sensor_header(const Sample& s, SampleText& text) {
  header(s, text);
  text.field("measurement_time", s.measurement_time()).field("valid", s.valid());
}

void describe(const msg::DvlSample& s, SampleText& text) {
  sensor_header(s, text);
  text.field("velocity_body", s.velocity_body())
      .field("altitude_m", s.altitude_m())
      .field("beam_range_m", s.beam_range_m())
      .field("beam_valid", s.beam_valid())
      .field("valid_beams", s.valid_beams());
}

void describe(const msg::AltimeterSample& s, SampleText& text) {
  sensor_header(s, text);
  text.field("range_m", s.range_m()).field("confidence_pct", s.confidence_pct());
}

void describe(const msg::SeabedContact& s, SampleText& text) {
  header(s, text);
  text.field("state_seq", s.state_seq())
      .field("on_bottom", s.on_bottom())
      .field("points_in_contact", s.points_in_contact())
      .field("normal_force_n", s.normal_force_n())
      .field("force_ned", s.force_ned())
      .field("wrench_body", s.wrench_body())
      .field("max_penetration_m", s.max_penetration_m())
      .field("lowest_clearance_m", s.lowest_clearance_m())
      .field("seabed_depth_m", s.seabed_depth_m())
      .field("altitude_m", s.altitude_m());
}

void describe(const msg::Tether& s, SampleText& text) {
  header(s, text);
  text.field("state_seq", s.state_seq())
      .field("segments", s.segments())
      .field("length_m", s.length_m())
      .field("top_tension_n", s.top_tension_n())
      .field("vehicle_tension_n", s.vehicle_tension_n())
      .field("max_tension_n", s.max_tension_n())
      .field("breaking_strength_n", s.breaking_strength_n())
      .field("over_breaking_strength", s.over_breaking_strength())
      .field("vehicle_force_ned", s.vehicle_force_ned())
      .field("node_position_ned", s.node_position_ned());
}

void describe(const msg::DepthSample& s, SampleText& text) {
  sensor_header(s, text);
  text.field("depth_m", s.depth_m());
}

void describe(const msg::AhrsSample& s, SampleText& text) {
  sensor_header(s, text);
  text.field("euler", s.euler()).field("angular_rate", s.angular_rate());
}

void describe(const msg::UsblSample& s, SampleText& text) {
  sensor_header(s, text);
  text.field("position_ned", s.position_ned())
      .field("slant_range_m", s.slant_range_m())
      .field("sigma_m", s.sigma_m());
}

void describe(const msg::NavState& s, SampleText& text) {
  header(s, text);
  text.field("state_seq", s.state_seq())
      .field("eta", s.eta())
      .field("nu", s.nu())
      .field("gyro_bias", s.gyro_bias())
      .field("covariance", s.covariance())
      .field("sigma", s.sigma())
      .field("last_fused_time", s.last_fused_time())
      .field("fused", s.fused())
      .field("late", s.late())
      .field("too_late", s.too_late())
      .field("invalid", s.invalid())
      .field("command_scale", s.command_scale())
      .field("running", s.running())
      .field("initialized", s.initialized())
      .field("altitude_m", s.altitude_m())
      .field("altitude_valid", s.altitude_valid());
}

void describe(const msg::SensorCommand& s, SampleText& text) {
  header(s, text);
  text.field("command_id", s.command_id())
      .enumerator("kind", s.kind(),
                  {"SENSOR_CMD_DVL_DROPOUT", "SENSOR_CMD_DEPTH_BIAS", "SENSOR_CMD_HEADING_JUMP",
                   "SENSOR_CMD_CLEAR"})
      .field("duration_s", s.duration_s())
      .field("depth_bias_m", s.depth_bias_m())
      .field("heading_jump_deg", s.heading_jump_deg())
      .field("apply_at_s", s.apply_at_s());
}

void describe(const msg::RecorderProgress& s, SampleText& text) {
  text.field("vehicle_id", s.vehicle_id())
      .field("recorder_id", s.recorder_id())
      .field("seq", s.seq())
      .field("sim_time", s.sim_time())
      .field("source_time_ns", s.source_time_ns())
      .field("ready", s.ready())
      .field("finished", s.finished());
}

void add_echo_options(CLI::App& app, EchoOptions& options) {
  app.add_option("TOPIC", options.topic, "topic to print: " + accepted_echo_topics())
      ->required()
      ->check(CLI::Validator(
          [](std::string& name) {
            return find_echo_topic(name) != nullptr
                       ? std::string()
                       : "unknown topic '" + name + "'; accepted: " + accepted_echo_topics();
          },
          "", "topic"));
  app.add_option("--count", options.count, "exit after printing this many samples")
      ->check(CLI::PositiveNumber);
}

int run_echo(NodeContext& node, const EchoOptions& options) {
  const EchoTopic* topic = find_echo_topic(options.topic);
  if (topic == nullptr) throw ConfigError("unknown topic '" + options.topic + "'");
  DdsParticipant participant(node.dds, node.name + " echo");
  std::mutex print_mutex;
  int printed = 0;
  auto print = [&](const std::string& text) {
    std::lock_guard<std::mutex> lock(print_mutex);
    if (options.count > 0 && printed >= options.count) return;
    std::fputs(text.c_str(), stdout);
    std::fflush(stdout);
    if (++printed == options.count) node.shutdown.request();
  };
  const std::shared_ptr<void> reader = topic->subscribe(participant, print);
  log_line("domain %d, vehicle %u: echoing %s (%s)%s", node.dds.domain_id, node.dds.vehicle_id,
           topic->dds_name.c_str(), topic->type_name.c_str(),
           options.count > 0 ? "" : " until Ctrl-C");
  while (!node.shutdown.wait_for(std::chrono::seconds(1))) {
  }
  return 0;
}

}  // namespace rovsim
