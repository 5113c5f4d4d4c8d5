#include "mavlink/mavlink_vehicle.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include "mavlink/ardusub.h"

namespace rovsim::mavlink {

namespace {
// ArduSub's sensors present, enabled and healthy (its GCS_Mavlink.cpp
// MAVLINK_SENSOR_PRESENT_DEFAULT): gyro, accelerometer, absolute pressure, angular rate
// control, attitude stabilisation, yaw position, z/altitude control, x/y position control,
// motor outputs, AHRS (common.xml MAV_SYS_STATUS_SENSOR bits).
constexpr std::uint32_t kSensorsPresent =
    0x1 | 0x2 | 0x8 | 0x400 | 0x800 | 0x1000 | 0x2000 | 0x4000 | 0x8000 | 0x200000;

std::uint16_t saturate16(std::uint64_t v) {
  return static_cast<std::uint16_t>(std::min<std::uint64_t>(v, 0xFFFF));
}
std::uint32_t millis(double now) {
  return static_cast<std::uint32_t>(std::llround(now * 1e3));
}
}  // namespace

MavlinkVehicle::MavlinkVehicle(const VehicleLinkSettings& settings)
    : settings_(settings),
      streams_(settings.rates),
      pilot_(settings.pilot),
      params_(settings.parameters) {
  apply_parameters();
}

void MavlinkVehicle::apply_parameters() {
  settings_.gcs_sysid = static_cast<std::uint8_t>(params_.get(Param::kSysidMygcs));
  PilotLinkSettings& p = pilot_.settings();
  p.gcs_sysid = settings_.gcs_sysid;
  const double gain = params_.get(Param::kJsGainDefault);
  p.gain_min = params_.get(Param::kJsGainMin);
  p.gain_max = params_.get(Param::kJsGainMax);
  p.gain_steps = static_cast<int>(params_.get(Param::kJsGainSteps));
  p.buttons = params_.buttons();
  p.gain = gain;
  // A new JS_GAIN_DEFAULT, _MIN, _MAX or _STEPS starts the gain buttons over from
  // JS_GAIN_DEFAULT, as at boot; any other parameter leaves the gain where they put it.
  const std::array<double, 4> g = {gain, p.gain_min, p.gain_max, static_cast<double>(p.gain_steps)};
  if (g != gain_params_) pilot_.reset_gain();
  gain_params_ = g;
  p.dead_zone = params_.get(Param::kJsDeadzone);
  const double up = params_.get(Param::kPilotSpeedUp) / 100.0;
  const double down = params_.get(Param::kPilotSpeedDn) / 100.0;
  p.limits = {up, down > 0.0 ? down : up, params_.get(Param::kPilotSpeed) / 100.0,
              params_.get(Param::kPilotYawRate) * M_PI / 180.0};
}

void MavlinkVehicle::note(std::uint8_t severity, const std::string& text) {
  texts_.emplace_back(severity, text);
  events_.push_back(text);
}

// ArduSub's failsafes (its failsafe.cpp: failsafe_gcs_check, failsafe_pilot_input_check), while
// armed and once the ground station (its heartbeat, its sticks) has been heard.
void MavlinkVehicle::check_failsafes(double now) {
  const int gcs_action = static_cast<int>(params_.get(Param::kFsGcsEnable));
  const double gcs_age = now - last_gcs_heartbeat_;
  const bool gcs_lost = pilot_.armed() && gcs_action > 0 && last_gcs_heartbeat_ >= 0.0 &&
                        gcs_age > params_.get(Param::kFsGcsTimeout);
  if (gcs_lost && !gcs_failsafe_) {
    gcs_failsafe_ = true;
    ++counters_.gcs_failsafes;
    std::string text;
    PilotFailsafe taken = PilotFailsafe::kWarn;
    std::string action = "warning only";
    if (gcs_action == 2) {
      pilot_.arm(false, text);
      taken = PilotFailsafe::kDisarm;
      action = "disarmed";
    } else if (gcs_action == 3 || gcs_action == 4) {
      pilot_.neutral_sticks();
      const bool hold = gcs_action == 3;
      if (pilot_.set_mode(hold ? kSubAltHold : kSubSurface, text) == kResultAccepted) {
        taken = hold ? PilotFailsafe::kDepthHold : PilotFailsafe::kSurface;
        action = hold ? "depth hold" : "surface";
      } else {
        // ArduSub's failsafe_gcs_check: a hold or surface it cannot enter disarms
        // (GCS_FAILSAFE_HOLDFAILED, GCS_FAILSAFE_SURFACEFAILED).
        std::string disarmed;
        pilot_.arm(false, disarmed);
        taken = PilotFailsafe::kDisarm;
        action = text + "; disarmed";
      }
    }
    gcs_taken_ = taken;
    char line[200];
    std::snprintf(line, sizeof(line), "Lost GCS heartbeat for %.1f s: failsafe, %s", gcs_age,
                  action.c_str());
    note(kSeverityCritical, line);
  } else if (gcs_failsafe_ && gcs_age <= params_.get(Param::kFsGcsTimeout)) {
    gcs_failsafe_ = false;
    gcs_taken_ = PilotFailsafe::kNone;
    note(kSeverityNotice, "GCS heartbeat back: GCS failsafe cleared");
  }
  const int pilot_action = static_cast<int>(params_.get(Param::kFsPilotInput));
  const double manual = pilot_.last_manual_control();
  const bool pilot_lost = pilot_.armed() && pilot_action > 0 && manual >= 0.0 &&
                          now - manual > params_.get(Param::kFsPilotTimeout);
  if (pilot_lost && !pilot_failsafe_) {
    pilot_failsafe_ = true;
    ++counters_.pilot_failsafes;
    pilot_.neutral_sticks();
    std::string text;
    if (pilot_action == 2) pilot_.arm(false, text);
    input_taken_ = pilot_action == 2 ? PilotFailsafe::kDisarm : PilotFailsafe::kNeutral;
    char line[120];
    std::snprintf(line, sizeof(line), "Lost manual control for %.1f s: sticks neutral%s",
                  now - manual, pilot_action == 2 ? ", disarmed" : "");
    note(kSeverityCritical, line);
  } else if (pilot_failsafe_ && manual >= 0.0 &&
             now - manual <= params_.get(Param::kFsPilotTimeout)) {
    pilot_failsafe_ = false;
    input_taken_ = PilotFailsafe::kNone;
    note(kSeverityNotice, "Manual control back: pilot failsafe cleared");
  }
  pilot_.set_failsafes(gcs_taken_, input_taken_);
}

std::uint32_t MavlinkVehicle::reported_mode(double now) const {
  if (!controller_heard(now)) return pilot_.custom_mode();
  return report_.pilot_active ? sub_mode_of(report_.mode) : report_.reference_mode;
}

bool MavlinkVehicle::reported_armed(double now) const {
  if (!controller_heard(now) || report_.failsafe) return false;
  return !report_.pilot_active || report_.armed;
}

void MavlinkVehicle::send_parameter(Param p, const Send& to) {
  ParamValue v;
  v.param_id = param_spec(p).name;
  v.param_value = static_cast<float>(params_.get(p));
  v.param_type = param_spec(p).integer ? kParamInt32 : kParamReal32;
  v.param_count = kParamCount;
  v.param_index = static_cast<std::uint16_t>(p);
  send(v, to);
}

void MavlinkVehicle::handle_parameter(const Frame& frame, const Send& reply) {
  switch (frame.header.msgid) {
    case ParamRequestList::kId: {
      if (!for_us(frame.decode<ParamRequestList>().target_system)) return;
      for (int i = 0; i < kParamCount; ++i) send_parameter(static_cast<Param>(i), reply);
      return;
    }
    case ParamRequestRead::kId: {
      const ParamRequestRead r = frame.decode<ParamRequestRead>();
      if (!for_us(r.target_system)) return;
      std::optional<Param> p;
      if (r.param_index >= 0 && r.param_index < kParamCount) {
        p = static_cast<Param>(r.param_index);
      } else if (r.param_index < 0) {
        p = param_by_name(r.param_id);
      }
      if (p) send_parameter(*p, reply);
      return;
    }
    case ParamSet::kId: {
      const ParamSet s = frame.decode<ParamSet>();
      if (!for_us(s.target_system)) return;
      const std::optional<Param> p = param_by_name(s.param_id);
      if (!p) return;  // unknown: no PARAM_VALUE, as ArduPilot
      if (params_.set(*p, s.param_value)) {
        apply_parameters();
        char line[80];
        std::snprintf(line, sizeof(line), "parameter %s = %g", s.param_id.c_str(), params_.get(*p));
        events_.push_back(line);
      } else {
        const ParamSpec& spec = param_spec(*p);
        char line[100];
        std::snprintf(line, sizeof(line), "%s: %g is outside [%g, %g], unchanged", spec.name,
                      static_cast<double>(s.param_value), spec.min, spec.max);
        note(kSeverityWarning, line);
      }
      send_parameter(*p, reply);  // the value now, changed or not
      return;
    }
    default:
      return;
  }
}

void MavlinkVehicle::take_requests(std::vector<SteeringRequest>& out) {
  out.clear();
  out.swap(requests_);
  if (pilot_.changes() != pilot_sent_) {
    pilot_sent_ = pilot_.changes();
    SteeringRequest r;
    r.kind = SteeringKind::kPilot;
    r.pilot = pilot_.input();
    out.push_back(r);
  }
}

void MavlinkVehicle::status_text(std::uint8_t severity, const std::string& text, const Send& to) {
  // Longer than one message: chunks of 50 characters with one id and chunk_seq 0, 1, … (the
  // common.xml STATUSTEXT extensions; id 0 means a text in one piece).
  const std::size_t n = StatusText::kTextLength;
  const bool chunked = text.size() > n;
  if (chunked) text_id_ = static_cast<std::uint16_t>(text_id_ == 0xFFFF ? 1 : text_id_ + 1);
  // A text of a whole number of chunks ends with an empty one: a receiver ends a chunked text
  // at its NUL, and a full chunk has none.
  const std::size_t end = chunked && text.size() % n == 0 ? text.size() + 1 : text.size();
  for (std::size_t at = 0, seq = 0; at == 0 || at < end; at += n, ++seq) {
    StatusText m;
    m.severity = severity;
    m.text = at < text.size() ? text.substr(at, n) : std::string();
    m.id = chunked ? text_id_ : 0;
    m.chunk_seq = static_cast<std::uint8_t>(seq);
    send(m, to);
  }
}

std::size_t MavlinkVehicle::receive(const std::uint8_t* data, std::size_t size, double now,
                                    const Send& reply) {
  std::size_t frames = 0;
  parser_.parse(data, size, [&](const Frame& frame) {
    ++frames;
    handle(frame, now, reply);
  });
  counters_.parse = parser_.counters();
  return frames;
}

void MavlinkVehicle::tick(double now, const VehicleSnapshot& snapshot, const Send& broadcast) {
  snapshot_ = snapshot;
  check_failsafes(now);
  for (const auto& [severity, text] : texts_) status_text(severity, text, broadcast);
  texts_.clear();
  streams_.due(now, due_);
  for (Stream s : due_) send_stream(s, now, broadcast);
}

bool MavlinkVehicle::for_us(std::uint8_t target_system) {
  if (target_system == 0 || target_system == settings_.sysid) return true;
  ++counters_.other_system;
  return false;
}

template <typename M>
void MavlinkVehicle::send(const M& message, const Send& to) {
  FrameBytes bytes;
  const std::size_t size =
      encode_frame(message, FrameHeader{seq_++, settings_.sysid, settings_.compid, 0}, bytes);
  ++counters_.sent;
  to(bytes.data(), size);
}

void MavlinkVehicle::handle(const Frame& frame, double now, const Send& reply) {
  switch (frame.header.msgid) {
    case Heartbeat::kId:
      if (frame.header.sysid == settings_.gcs_sysid) {
        last_gcs_heartbeat_ = now;
        ++counters_.gcs_heartbeats;
      }
      break;
    case CommandLong::kId: {
      const CommandLong c = frame.decode<CommandLong>();
      if (for_us(c.target_system)) handle_command(c, now, reply);
      break;
    }
    case ParamRequestList::kId:
    case ParamRequestRead::kId:
    case ParamSet::kId:
      handle_parameter(frame, reply);
      break;
    case SetMode::kId: {
      // ArduPilot answers SET_MODE with a COMMAND_ACK whose command is the message id (11).
      const SetMode m = frame.decode<SetMode>();
      if (!for_us(m.target_system)) break;
      CommandAck ack;
      ack.command = SetMode::kId;
      std::string text;
      ack.result = (m.base_mode & kModeFlagCustomModeEnabled) != 0
                       ? pilot_.set_mode(m.custom_mode, text)
                       : static_cast<std::uint8_t>(kResultDenied);
      if (!text.empty()) texts_.emplace_back(kSeverityWarning, text);
      send(ack, reply);
      break;
    }
    case ManualControl::kId: {
      const ManualControl m = frame.decode<ManualControl>();
      if (!for_us(m.target)) break;
      // ArduSub takes a MANUAL_CONTROL as a heartbeat of its ground station too.
      if (pilot_.manual_control(m, frame.header.sysid, now, texts_)) last_gcs_heartbeat_ = now;
      break;
    }
    case SetPositionTarget::kLocalId:
    case SetPositionTarget::kGlobalId: {
      const SetPositionTarget t = frame.decode_position_target();
      if (!for_us(t.target_system)) break;
      if (const auto w = pilot_.position_target(t, snapshot_.eta)) {
        SteeringRequest r;
        r.kind = SteeringKind::kWaypoint;
        r.waypoint = *w;
        requests_.push_back(r);
      }
      break;
    }
    case RequestDataStream::kId: {
      const RequestDataStream r = frame.decode<RequestDataStream>();
      if (!for_us(r.target_system)) break;
      // ArduPilot's handle_request_data_stream: start_stop 0 or a rate of 0 stops the group.
      const double hz = r.start_stop == 0 ? 0.0 : r.req_message_rate;
      for (Stream s : streams_of_group(r.req_stream_id)) streams_.set_rate(s, hz, now);
      break;
    }
    default:
      break;  // known to the codec, not acted on here
  }
}

namespace {

// A COMMAND_LONG parameter that must be a whole number in [0, 2^31): the value, or nothing for
// NaN, a fraction, a negative or a huge one (a cast of those is undefined behaviour).
std::optional<std::uint32_t> whole_param(float p) {
  if (!(p >= 0.0f && p < 2147483648.0f) || std::floor(p) != p) return std::nullopt;
  return static_cast<std::uint32_t>(p);
}

}  // namespace

void MavlinkVehicle::handle_command(const CommandLong& c, double now, const Send& reply) {
  ++counters_.commands;
  CommandAck ack;
  ack.command = c.command;
  ack.result = kResultUnsupported;
  switch (c.command) {
    case kCmdSetMessageInterval: {
      // param1 message id, param2 interval [µs]: -1 stops it, 0 restores its default.
      const auto id = whole_param(c.param[0]);
      const auto stream = id ? stream_of_message(*id) : std::nullopt;
      const double interval_us = c.param[1];
      if (!stream || !std::isfinite(interval_us)) {
        ack.result = kResultDenied;
      } else if (interval_us == 0.0) {
        streams_.reset_rate(*stream, now);
        ack.result = kResultAccepted;
      } else if (interval_us < 0.0) {
        streams_.set_rate(*stream, 0.0, now);
        ack.result = kResultAccepted;
      } else {
        streams_.set_rate(*stream, std::min(1e6 / interval_us, 1000.0), now);
        ack.result = kResultAccepted;
      }
      break;
    }
    case kCmdComponentArmDisarm: {
      std::string text;
      // As ArduPilot: 1 arms, 0 disarms, anything else is not a request it knows.
      if (c.param[0] != 1.0f && c.param[0] != 0.0f) break;
      ack.result = pilot_.arm(c.param[0] == 1.0f, text);
      if (!text.empty()) texts_.emplace_back(kSeverityInfo, text);
      break;
    }
    case kCmdDoSetMode: {
      // param1 base mode (bit 0: custom mode enabled), param2 the custom mode (SUB_MODE).
      std::string text;
      const auto base_mode = whole_param(c.param[0]);
      const auto custom_mode = whole_param(c.param[1]);
      ack.result = base_mode && custom_mode && (*base_mode & kModeFlagCustomModeEnabled) != 0
                       ? pilot_.set_mode(*custom_mode, text)
                       : static_cast<std::uint8_t>(kResultDenied);
      if (!text.empty()) texts_.emplace_back(kSeverityWarning, text);
      break;
    }
    case kCmdRequestMessage: {
      // param1 message id: sent once, now, after the acknowledgement.
      const auto id = whole_param(c.param[0]);
      const auto stream = id ? stream_of_message(*id) : std::nullopt;
      ack.result = stream ? kResultAccepted : kResultDenied;
      ack.target_system = 0;
      send(ack, reply);
      if (stream) send_stream(*stream, now, reply);
      return;
    }
    default:
      break;
  }
  send(ack, reply);
}

void MavlinkVehicle::send_stream(Stream s, double now, const Send& to) {
  const TelemetrySettings& t = settings_.telemetry;
  switch (s) {
    case Stream::kHeartbeat: {
      Heartbeat h;
      const bool armed = reported_armed(now);
      h.type = kMavTypeSubmarine;
      h.autopilot = kMavAutopilotArdupilotmega;
      // base_mode as ArduSub's (a disarmed one sends 81, an armed one 209); custom_mode the mode
      // (ardupilotmega.xml SUB_MODE; MANUAL at boot, as ArduSub).
      h.base_mode = kModeFlagCustomModeEnabled | kModeFlagStabilizeEnabled |
                    kModeFlagManualInputEnabled | (armed ? kModeFlagSafetyArmed : 0);
      h.custom_mode = reported_mode(now);
      // CRITICAL: a failsafe of the link or the controller's, or armed with no controller heard
      const bool lost = pilot_.armed() && !controller_heard(now);
      h.system_status =
          gcs_failsafe_ || pilot_failsafe_ || (controller_heard(now) && report_.failsafe) || lost
              ? kStateCritical
          : armed ? kStateActive
                  : kStateStandby;
      send(h, to);
      return;
    }
    case Stream::kSysStatus: {
      SysStatus m;
      m.sensors_present = m.sensors_enabled = m.sensors_health = kSensorsPresent;
      const ParseCounters& p = counters_.parse;
      m.errors_comm = saturate16(p.dropped() + counters_.oversized_datagrams);
      m.errors_count = {saturate16(p.bad_crc),
                        saturate16(p.bad_length + counters_.oversized_datagrams),
                        saturate16(p.unknown_id), saturate16(p.garbage_bytes)};
      send(m, to);
      return;
    }
    case Stream::kSystemTime: {
      SystemTime m;
      m.time_unix_usec =
          static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::microseconds>(
                                         std::chrono::system_clock::now().time_since_epoch())
                                         .count());
      m.time_boot_ms = millis(now);
      send(m, to);
      return;
    }
    default:
      break;
  }
  if (!snapshot_.valid) return;  // no state yet: nothing true to tell
  switch (s) {
    case Stream::kAttitude:
      send(attitude(snapshot_, millis(now)), to);
      break;
    case Stream::kLocalPosition:
      send(local_position(snapshot_, millis(now)), to);
      break;
    case Stream::kGlobalPosition:
      send(global_position(snapshot_, t, millis(now)), to);
      break;
    case Stream::kVfrHud:
      send(vfr_hud(snapshot_, t), to);
      break;
    case Stream::kScaledPressure2:
      send(scaled_pressure2(snapshot_, t, millis(now)), to);
      break;
    case Stream::kServoOutputRaw:
      send(servo_output_raw(snapshot_, t, static_cast<std::uint32_t>(std::llround(now * 1e6))), to);
      break;
    default:
      break;
  }
}

}  // namespace rovsim::mavlink
