// serialized_samples DIR — one sample of every rovsim topic type, serialized by the generated
// Fast DDS PubSubType::serialize (encapsulation header and CDR, exactly what goes on the wire),
// written as DIR/<Type>.cdr, with DIR/<Type>.json listing every field's value in IDL order.
// tests/interop/decode reads both: it decodes the .cdr with ROS 2 and OMG IDL decoders and
// compares each field with the .json. No network: serialization only.
//
// Every field gets a value of its own (a counter runs through the fields), chosen to expose a
// shifted, swapped, truncated or byte-swapped field: unsigned integers above 2^31 / 2^63,
// negative signed ones, doubles with a fraction and a sign that alternate, enums at a non-zero
// enumerator, boolean arrays that are not symmetric.
#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <fastdds/rtps/common/SerializedPayload.h>
#include <nlohmann/json.hpp>

#include "AhrsSamplePubSubTypes.h"
#include "AltimeterSamplePubSubTypes.h"
#include "ControllerCommandPubSubTypes.h"
#include "ControllerStatusPubSubTypes.h"
#include "DepthSamplePubSubTypes.h"
#include "DisturbanceActivePubSubTypes.h"
#include "DisturbanceCommandPubSubTypes.h"
#include "DisturbancePubSubTypes.h"
#include "DvlSamplePubSubTypes.h"
#include "NavStatePubSubTypes.h"
#include "RecorderProgressPubSubTypes.h"
#include "SeabedContactPubSubTypes.h"
#include "SensorCommandPubSubTypes.h"
#include "TetherPubSubTypes.h"
#include "ThrusterCommandPubSubTypes.h"
#include "UsblSamplePubSubTypes.h"
#include "VehicleStatePubSubTypes.h"
#include "WrenchCommandPubSubTypes.h"

namespace rovsim {
namespace {

// Per-thruster sequences are written for a ten-thruster vehicle: not the paper's eight, so a
// decoder that assumed a fixed count would fail.
constexpr std::size_t kThrusters = 10;

using nlohmann::json;

// Hands out each field's value and records it, in the order the fields are set (IDL order).
// 64-bit integers are recorded as decimal text: JSON readers hold numbers as doubles.
class ExpectedFields {
 public:
  std::uint32_t u32(const std::string& name) { return record(name, "uint32", next_u32()); }
  std::uint16_t u16(const std::string& name) {
    return record(name, "uint16", static_cast<std::uint16_t>(0x8000u | ++counter_));
  }
  std::uint64_t u64(const std::string& name) {
    const std::uint64_t v = next_u64();
    fields_.push_back({{"name", name}, {"type", "uint64"}, {"value", std::to_string(v)}});
    return v;
  }
  std::int64_t i64(const std::string& name) {
    const std::int64_t v = -static_cast<std::int64_t>(next_u64() >> 1);
    fields_.push_back({{"name", name}, {"type", "int64"}, {"value", std::to_string(v)}});
    return v;
  }
  double f64(const std::string& name) { return record(name, "float64", next_f64()); }
  bool boolean(const std::string& name) { return record(name, "bool", next_bool()); }
  template <typename Enum>
  Enum enumeration(const std::string& name, Enum value) {
    fields_.push_back(
        {{"name", name}, {"type", "uint32"}, {"value", static_cast<std::uint32_t>(value)}});
    return value;
  }
  std::string text(const std::string& name, const std::string& value) {
    return record(name, "string", value);
  }

  template <std::size_t N>
  std::array<double, N> f64s(const std::string& name) {
    return array<N>(name, "float64", [this] { return next_f64(); });
  }
  template <std::size_t N>
  std::array<bool, N> booleans(const std::string& name) {
    return array<N>(name, "bool", [this] { return next_bool(); });
  }
  // A per-thruster sequence of `count` values (a vehicle of that many thrusters).
  std::vector<double> f64_sequence(const std::string& name, std::size_t count) {
    return sequence<double>(name, "float64", count, [this] { return next_f64(); });
  }
  std::vector<bool> bool_sequence(const std::string& name, std::size_t count) {
    return sequence<bool>(name, "bool", count, [this] { return next_bool(); });
  }
  template <std::size_t N>
  std::array<std::uint64_t, N> u64s(const std::string& name) {
    std::array<std::uint64_t, N> values{};
    json cells = json::array();
    for (auto& v : values) {
      v = next_u64();
      cells.push_back(std::to_string(v));
    }
    fields_.push_back({{"name", name}, {"type", "uint64"}, {"value", cells}});
    return values;
  }
  // An array of enums: one of the enumerators from `values`, cycling.
  template <typename Enum, std::size_t N>
  std::array<Enum, N> enumerations(const std::string& name, const std::array<Enum, 3>& values) {
    std::array<Enum, N> out{};
    json cells = json::array();
    for (std::size_t i = 0; i < N; ++i) {
      out[i] = values[(i + counter_) % values.size()];
      cells.push_back(static_cast<std::uint32_t>(out[i]));
    }
    ++counter_;
    fields_.push_back({{"name", name}, {"type", "uint32"}, {"value", cells}});
    return out;
  }

  const json& fields() const { return fields_; }

 private:
  template <typename T>
  T record(const std::string& name, const char* type, T value) {
    fields_.push_back({{"name", name}, {"type", type}, {"value", value}});
    return value;
  }
  template <std::size_t N, typename Next>
  auto array(const std::string& name, const char* type, Next next) {
    std::array<decltype(next()), N> values{};
    json cells = json::array();
    for (auto& v : values) {
      v = next();
      cells.push_back(v);
    }
    fields_.push_back({{"name", name}, {"type", type}, {"value", cells}});
    return values;
  }
  template <typename T, typename Next>
  std::vector<T> sequence(const std::string& name, const char* type, std::size_t count, Next next) {
    std::vector<T> values;
    json cells = json::array();
    for (std::size_t i = 0; i < count; ++i) {
      values.push_back(next());
      cells.push_back(static_cast<T>(values.back()));
    }
    fields_.push_back({{"name", name}, {"type", type}, {"value", cells}});
    return values;
  }
  std::uint32_t next_u32() { return 0x80000000u | (++counter_ << 8) | 0x5Au; }
  std::uint64_t next_u64() {
    const std::uint64_t n = ++counter_;
    return 0xA500000000000000ull | (n << 40) | (n << 8) | 0xC3u;
  }
  double next_f64() {
    const double n = ++counter_;
    return (static_cast<int>(n) % 2 == 0 ? 1.0 : -1.0) * (1000.0 * n + 1.0 / 7.0);
  }
  bool next_bool() { return (++counter_ % 3) != 1; }

  std::uint32_t counter_ = 0;
  json fields_ = json::array();
};

template <typename PubSubType>
bool write_sample(const std::string& dir, const std::string& name,
                  typename PubSubType::type& sample, const ExpectedFields& expected) {
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  if (!type.serialize(&sample, &payload)) {
    std::cerr << "serialized_samples: cannot serialize " << name << "\n";
    return false;
  }
  std::ofstream cdr(dir + "/" + name + ".cdr", std::ios::binary);
  cdr.write(reinterpret_cast<const char*>(payload.data), payload.length);
  std::ofstream out(dir + "/" + name + ".json");
  out << json{{"type", type.getName()},
              {"name", name},
              {"bytes", payload.length},
              {"fields", expected.fields()}}
             .dump(1)
      << "\n";
  std::cout << name << ": " << payload.length << " bytes, " << expected.fields().size()
            << " fields\n";
  return cdr.good() && out.good();
}

bool vehicle_state(const std::string& dir) {
  ExpectedFields e;
  msg::VehicleState s;
  s.vehicle_id(e.u32("vehicle_id"));
  s.seq(e.u64("seq"));
  s.sim_time(e.f64("sim_time"));
  s.source_time_ns(e.i64("source_time_ns"));
  s.eta(e.f64s<6>("eta"));
  s.nu(e.f64s<6>("nu"));
  s.nu_dot(e.f64s<6>("nu_dot"));
  s.thrust(e.f64_sequence("thrust", kThrusters));
  s.thrust_clamped_steps(e.u64("thrust_clamped_steps"));
  s.command_scale(e.f64("command_scale"));
  s.running(e.boolean("running"));
  s.lockstep(e.boolean("lockstep"));
  s.thrust_state_seq(e.i64("thrust_state_seq"));
  s.thrust_on_time(e.boolean("thrust_on_time"));
  s.thrust_failsafe(e.boolean("thrust_failsafe"));
  return write_sample<msg::VehicleStatePubSubType>(dir, "VehicleState", s, e);
}

bool wrench_command(const std::string& dir) {
  ExpectedFields e;
  msg::WrenchCommand s;
  s.vehicle_id(e.u32("vehicle_id"));
  s.seq(e.u64("seq"));
  s.sim_time(e.f64("sim_time"));
  s.source_time_ns(e.i64("source_time_ns"));
  s.valid_until(e.f64("valid_until"));
  s.tau(e.f64s<6>("tau"));
  s.state_seq(e.u64("state_seq"));
  return write_sample<msg::WrenchCommandPubSubType>(dir, "WrenchCommand", s, e);
}

bool thruster_command(const std::string& dir) {
  ExpectedFields e;
  msg::ThrusterCommand s;
  s.vehicle_id(e.u32("vehicle_id"));
  s.seq(e.u64("seq"));
  s.sim_time(e.f64("sim_time"));
  s.source_time_ns(e.i64("source_time_ns"));
  s.valid_until(e.f64("valid_until"));
  s.thrust(e.f64_sequence("thrust", kThrusters));
  s.requested_wrench(e.f64s<6>("requested_wrench"));
  s.achieved_wrench(e.f64s<6>("achieved_wrench"));
  s.scale(e.f64("scale"));
  s.saturated(e.bool_sequence("saturated", kThrusters));
  s.wrench_seq(e.u64("wrench_seq"));
  s.state_seq(e.u64("state_seq"));
  s.failsafe(e.boolean("failsafe"));
  return write_sample<msg::ThrusterCommandPubSubType>(dir, "ThrusterCommand", s, e);
}

bool disturbance(const std::string& dir) {
  ExpectedFields e;
  msg::Disturbance s;
  s.vehicle_id(e.u32("vehicle_id"));
  s.seq(e.u64("seq"));
  s.sim_time(e.f64("sim_time"));
  s.source_time_ns(e.i64("source_time_ns"));
  s.valid_until(e.f64("valid_until"));
  s.current_ned(e.f64s<3>("current_ned"));
  s.current_speed(e.f64("current_speed"));
  s.current_direction_deg(e.f64("current_direction_deg"));
  s.wrench_body(e.f64s<6>("wrench_body"));
  s.preset(e.enumeration("preset", msg::PRESET_CUSTOM));
  s.amplitude(e.f64("amplitude"));
  s.wave_velocity_ned(e.f64s<3>("wave_velocity_ned"));
  s.wave_acceleration_ned(e.f64s<3>("wave_acceleration_ned"));
  s.wave_elevation(e.f64("wave_elevation"));
  s.wave_kind(e.enumeration("wave_kind", msg::WAVES_JONSWAP));
  s.wave_height(e.f64("wave_height"));
  s.wave_period(e.f64("wave_period"));
  s.wave_direction_deg(e.f64("wave_direction_deg"));
  s.wave_gamma(e.f64("wave_gamma"));
  s.wave_spreading_n(e.f64("wave_spreading_n"));
  s.wave_components(e.u32("wave_components"));
  s.wave_seed(e.u64("wave_seed"));
  s.wave_min_frequency_factor(e.f64("wave_min_frequency_factor"));
  s.wave_max_frequency_factor(e.f64("wave_max_frequency_factor"));
  s.wave_ramp_s(e.f64("wave_ramp_s"));
  s.wave_start_time(e.f64("wave_start_time"));
  s.water_depth(e.f64("water_depth"));
  s.gravity(e.f64("gravity"));
  s.thruster_efficiency(e.f64_sequence("thruster_efficiency", kThrusters));
  return write_sample<msg::DisturbancePubSubType>(dir, "Disturbance", s, e);
}

bool controller_status(const std::string& dir) {
  ExpectedFields e;
  msg::ControllerStatus s;
  s.vehicle_id(e.u32("vehicle_id"));
  s.seq(e.u64("seq"));
  s.sim_time(e.f64("sim_time"));
  s.source_time_ns(e.i64("source_time_ns"));
  s.law(e.enumeration("law", msg::LAW_OPEN_LOOP));
  s.reference(e.enumeration("reference", msg::REFERENCE_HOLD));
  s.eta_d(e.f64s<6>("eta_d"));
  s.eta_d_dot(e.f64s<6>("eta_d_dot"));
  s.eta_d_ddot(e.f64s<6>("eta_d_ddot"));
  s.error(e.f64s<6>("error"));
  s.surface(e.f64s<6>("surface"));
  s.d_hat(e.f64s<6>("d_hat"));
  s.k1(e.f64s<6>("k1"));
  s.adaptation_frozen(e.boolean("adaptation_frozen"));
  s.last_command_id(e.u64("last_command_id"));
  s.law_transfer(e.f64("law_transfer"));
  s.reference_transfer(e.f64("reference_transfer"));
  s.reference_target(e.f64s<6>("reference_target"));
  s.failsafe(e.boolean("failsafe"));
  s.pilot_active(e.boolean("pilot_active"));
  s.pilot_mode(e.enumeration("pilot_mode", msg::PILOT_SURFACE));
  s.pilot_armed(e.boolean("pilot_armed"));
  s.pilot_gcs_failsafe(e.enumeration("pilot_gcs_failsafe", msg::PILOT_FAILSAFE_SURFACE));
  s.pilot_input_failsafe(e.enumeration("pilot_input_failsafe", msg::PILOT_FAILSAFE_NEUTRAL));
  return write_sample<msg::ControllerStatusPubSubType>(dir, "ControllerStatus", s, e);
}

bool recorder_progress(const std::string& dir) {
  ExpectedFields e;
  msg::RecorderProgress s;
  s.vehicle_id(e.u32("vehicle_id"));
  s.recorder_id(e.u64("recorder_id"));
  s.seq(e.u64("seq"));
  s.sim_time(e.f64("sim_time"));
  s.source_time_ns(e.i64("source_time_ns"));
  s.ready(e.boolean("ready"));
  s.finished(e.boolean("finished"));
  return write_sample<msg::RecorderProgressPubSubType>(dir, "RecorderProgress", s, e);
}

bool disturbance_command(const std::string& dir) {
  ExpectedFields e;
  msg::DisturbanceCommand s;
  s.vehicle_id(e.u32("vehicle_id"));
  s.seq(e.u64("seq"));
  s.sim_time(e.f64("sim_time"));
  s.source_time_ns(e.i64("source_time_ns"));
  s.command_id(e.u64("command_id"));
  s.kind(e.enumeration("kind", msg::DISTURBANCE_CMD_THRUSTER));
  s.preset(e.enumeration("preset", msg::PRESET_LARGE));
  s.scale(e.f64("scale"));
  s.force(e.f64s<6>("force"));
  s.frame(e.enumeration("frame", msg::FORCE_FRAME_NED));
  s.duration_s(e.f64("duration_s"));
  s.pulse(e.boolean("pulse"));
  s.current_speed(e.f64("current_speed"));
  s.current_direction_deg(e.f64("current_direction_deg"));
  s.thruster(e.u16("thruster"));
  s.thruster_action(e.enumeration("thruster_action", msg::THRUSTER_SET_EFFICIENCY));
  s.efficiency(e.f64("efficiency"));
  s.wave_kind(e.enumeration("wave_kind", msg::WAVES_REGULAR));
  s.wave_height(e.f64("wave_height"));
  s.wave_period(e.f64("wave_period"));
  s.wave_direction_deg(e.f64("wave_direction_deg"));
  return write_sample<msg::DisturbanceCommandPubSubType>(dir, "DisturbanceCommand", s, e);
}

bool disturbance_active(const std::string& dir) {
  ExpectedFields e;
  msg::DisturbanceActive s;
  s.vehicle_id(e.u32("vehicle_id"));
  s.seq(e.u64("seq"));
  s.sim_time(e.f64("sim_time"));
  s.source_time_ns(e.i64("source_time_ns"));
  s.preset(e.enumeration("preset", msg::PRESET_SMALL));
  s.amplitude(e.f64("amplitude"));
  s.scale(e.f64("scale"));
  s.force_active(e.boolean("force_active"));
  s.force(e.f64s<6>("force"));
  s.force_frame(e.enumeration("force_frame", msg::FORCE_FRAME_NED));
  s.force_pulse(e.boolean("force_pulse"));
  s.force_start(e.f64("force_start"));
  s.force_until(e.f64("force_until"));
  s.force_remaining_s(e.f64("force_remaining_s"));
  s.current_mode(e.enumeration("current_mode", msg::CURRENT_MODE_OVERRIDE));
  s.current_speed(e.f64("current_speed"));
  s.current_direction_deg(e.f64("current_direction_deg"));
  s.thruster_efficiency(e.f64_sequence("thruster_efficiency", kThrusters));
  s.last_command_id(e.u64("last_command_id"));
  s.last_command_result(e.enumeration("last_command_result", msg::COMMAND_REJECTED));
  s.last_command_time(e.f64("last_command_time"));
  // Odd length, so that the fields after it start unaligned and need padding.
  s.last_command_detail(e.text("last_command_detail", "thruster 3 refused: efficiency 1.5 > 1"));
  s.recent_command_ids(e.u64s<8>("recent_command_ids"));
  s.recent_command_results(e.enumerations<msg::CommandResult, 8>(
      "recent_command_results", {msg::COMMAND_APPLIED, msg::COMMAND_REJECTED, msg::COMMAND_NONE}));
  s.wave_kind(e.enumeration("wave_kind", msg::WAVES_JONSWAP));
  s.wave_height(e.f64("wave_height"));
  s.wave_period(e.f64("wave_period"));
  s.wave_direction_deg(e.f64("wave_direction_deg"));
  return write_sample<msg::DisturbanceActivePubSubType>(dir, "DisturbanceActive", s, e);
}

bool controller_command(const std::string& dir) {
  ExpectedFields e;
  msg::ControllerCommand s;
  s.vehicle_id(e.u32("vehicle_id"));
  s.seq(e.u64("seq"));
  s.sim_time(e.f64("sim_time"));
  s.source_time_ns(e.i64("source_time_ns"));
  s.command_id(e.u64("command_id"));
  s.kind(e.enumeration("kind", msg::CONTROLLER_CMD_WAYPOINT));
  s.waypoint(e.f64s<4>("waypoint"));
  s.law(e.enumeration("law", msg::LAW_SMC));
  s.pilot_mode(e.enumeration("pilot_mode", msg::PILOT_POSHOLD));
  s.armed(e.boolean("armed"));
  s.sticks(e.f64s<4>("sticks"));
  s.pilot_limits(e.f64s<4>("pilot_limits"));
  s.altitude_m(e.f64("altitude_m"));
  s.altitude_here(e.boolean("altitude_here"));
  s.gcs_failsafe(e.enumeration("gcs_failsafe", msg::PILOT_FAILSAFE_DEPTH_HOLD));
  s.input_failsafe(e.enumeration("input_failsafe", msg::PILOT_FAILSAFE_DISARM));
  return write_sample<msg::ControllerCommandPubSubType>(dir, "ControllerCommand", s, e);
}

// The sensing topics (issue 21).
template <typename Sample>
void sensor_header(ExpectedFields& e, Sample& s) {
  s.vehicle_id(e.u32("vehicle_id"));
  s.seq(e.u64("seq"));
  s.sim_time(e.f64("sim_time"));
  s.source_time_ns(e.i64("source_time_ns"));
  s.measurement_time(e.f64("measurement_time"));
  s.valid(e.boolean("valid"));
}

bool dvl_sample(const std::string& dir) {
  ExpectedFields e;
  msg::DvlSample s;
  sensor_header(e, s);
  s.velocity_body(e.f64s<3>("velocity_body"));
  s.altitude_m(e.f64("altitude_m"));
  s.beam_range_m(e.f64s<4>("beam_range_m"));
  s.beam_valid(e.booleans<4>("beam_valid"));
  s.valid_beams(e.u32("valid_beams"));
  return write_sample<msg::DvlSamplePubSubType>(dir, "DvlSample", s, e);
}

bool depth_sample(const std::string& dir) {
  ExpectedFields e;
  msg::DepthSample s;
  sensor_header(e, s);
  s.depth_m(e.f64("depth_m"));
  return write_sample<msg::DepthSamplePubSubType>(dir, "DepthSample", s, e);
}

bool ahrs_sample(const std::string& dir) {
  ExpectedFields e;
  msg::AhrsSample s;
  sensor_header(e, s);
  s.euler(e.f64s<3>("euler"));
  s.angular_rate(e.f64s<3>("angular_rate"));
  return write_sample<msg::AhrsSamplePubSubType>(dir, "AhrsSample", s, e);
}

bool usbl_sample(const std::string& dir) {
  ExpectedFields e;
  msg::UsblSample s;
  sensor_header(e, s);
  s.position_ned(e.f64s<3>("position_ned"));
  s.slant_range_m(e.f64("slant_range_m"));
  s.sigma_m(e.f64("sigma_m"));
  return write_sample<msg::UsblSamplePubSubType>(dir, "UsblSample", s, e);
}

bool nav_state(const std::string& dir) {
  ExpectedFields e;
  msg::NavState s;
  s.vehicle_id(e.u32("vehicle_id"));
  s.seq(e.u64("seq"));
  s.sim_time(e.f64("sim_time"));
  s.source_time_ns(e.i64("source_time_ns"));
  s.state_seq(e.u64("state_seq"));
  s.eta(e.f64s<6>("eta"));
  s.nu(e.f64s<6>("nu"));
  s.gyro_bias(e.f64s<3>("gyro_bias"));
  s.covariance(e.f64s<144>("covariance"));
  s.sigma(e.f64s<12>("sigma"));
  s.last_fused_time(e.f64("last_fused_time"));
  s.fused(e.u64("fused"));
  s.late(e.u64("late"));
  s.too_late(e.u64("too_late"));
  s.invalid(e.u64("invalid"));
  s.command_scale(e.f64("command_scale"));
  s.running(e.boolean("running"));
  s.initialized(e.boolean("initialized"));
  s.altitude_m(e.f64("altitude_m"));
  s.altitude_valid(e.boolean("altitude_valid"));
  return write_sample<msg::NavStatePubSubType>(dir, "NavState", s, e);
}

bool sensor_command(const std::string& dir) {
  ExpectedFields e;
  msg::SensorCommand s;
  s.vehicle_id(e.u32("vehicle_id"));
  s.seq(e.u64("seq"));
  s.sim_time(e.f64("sim_time"));
  s.source_time_ns(e.i64("source_time_ns"));
  s.command_id(e.u64("command_id"));
  s.kind(e.enumeration("kind", msg::SENSOR_CMD_HEADING_JUMP));
  s.duration_s(e.f64("duration_s"));
  s.depth_bias_m(e.f64("depth_bias_m"));
  s.heading_jump_deg(e.f64("heading_jump_deg"));
  s.apply_at_s(e.f64("apply_at_s"));
  return write_sample<msg::SensorCommandPubSubType>(dir, "SensorCommand", s, e);
}

bool seabed_contact(const std::string& dir) {
  ExpectedFields e;
  msg::SeabedContact s;
  s.vehicle_id(e.u32("vehicle_id"));
  s.seq(e.u64("seq"));
  s.sim_time(e.f64("sim_time"));
  s.source_time_ns(e.i64("source_time_ns"));
  s.state_seq(e.u64("state_seq"));
  s.on_bottom(e.boolean("on_bottom"));
  s.points_in_contact(e.u32("points_in_contact"));
  s.normal_force_n(e.f64("normal_force_n"));
  s.force_ned(e.f64s<3>("force_ned"));
  s.wrench_body(e.f64s<6>("wrench_body"));
  s.max_penetration_m(e.f64("max_penetration_m"));
  s.lowest_clearance_m(e.f64("lowest_clearance_m"));
  s.seabed_depth_m(e.f64("seabed_depth_m"));
  s.altitude_m(e.f64("altitude_m"));
  return write_sample<msg::SeabedContactPubSubType>(dir, "SeabedContact", s, e);
}

bool altimeter_sample(const std::string& dir) {
  ExpectedFields e;
  msg::AltimeterSample s;
  sensor_header(e, s);
  s.range_m(e.f64("range_m"));
  s.confidence_pct(e.f64("confidence_pct"));
  return write_sample<msg::AltimeterSamplePubSubType>(dir, "AltimeterSample", s, e);
}

// A tether of 7 segments (8 nodes, 24 values): not the scenario's 50, so a decoder that assumed
// a fixed count would fail.
bool tether(const std::string& dir) {
  ExpectedFields e;
  msg::Tether s;
  s.vehicle_id(e.u32("vehicle_id"));
  s.seq(e.u64("seq"));
  s.sim_time(e.f64("sim_time"));
  s.source_time_ns(e.i64("source_time_ns"));
  s.state_seq(e.u64("state_seq"));
  s.segments(e.u32("segments"));
  s.length_m(e.f64("length_m"));
  s.top_tension_n(e.f64("top_tension_n"));
  s.vehicle_tension_n(e.f64("vehicle_tension_n"));
  s.max_tension_n(e.f64("max_tension_n"));
  s.breaking_strength_n(e.f64("breaking_strength_n"));
  s.over_breaking_strength(e.boolean("over_breaking_strength"));
  s.vehicle_force_ned(e.f64s<3>("vehicle_force_ned"));
  s.node_position_ned(e.f64_sequence("node_position_ned", 24));
  return write_sample<msg::TetherPubSubType>(dir, "Tether", s, e);
}

}  // namespace
}  // namespace rovsim

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: serialized_samples DIR\n";
    return 2;
  }
  const std::string dir = argv[1];
  std::filesystem::create_directories(dir);
  using namespace rovsim;
  const bool ok = vehicle_state(dir) && wrench_command(dir) && thruster_command(dir) &&
                  disturbance(dir) && controller_status(dir) && recorder_progress(dir) &&
                  disturbance_command(dir) && disturbance_active(dir) && controller_command(dir) &&
                  dvl_sample(dir) && depth_sample(dir) && ahrs_sample(dir) && usbl_sample(dir) &&
                  nav_state(dir) && sensor_command(dir) && seabed_contact(dir) &&
                  altimeter_sample(dir) && tether(dir);
  return ok ? 0 : 1;
}
