// rov_mavlink as a component; its contract (topics, keys, rate) is in mavlink_node.h.
#include "mavlink/mavlink_node.h"

#include <chrono>
#include <mutex>
#include <optional>

#include "command/command_msg.h"
#include "common/log.h"
#include "common/periodic_loop.h"
#include "common/topic_endpoints.h"
#include "mavlink/ardusub.h"
#include "mavlink/mavlink_config.h"
#include "mavlink/mavlink_vehicle.h"
#include "mavlink/udp_link.h"
#include "vehicle/vehicle_file.h"

namespace rovsim {
namespace {

// The latest state, written by the reader's thread, read by the loop.
class LatestSnapshot {
 public:
  template <typename Sample>
  void set(const Sample& s) {
    std::lock_guard<std::mutex> lock(mutex_);
    snapshot_.valid = true;
    snapshot_.sim_time = s.sim_time();
    for (int i = 0; i < kDof; ++i) {
      snapshot_.eta[i] = s.eta()[i];
      snapshot_.nu[i] = s.nu()[i];
    }
  }
  void set_thrust(int thruster_count, const double* thrust) {
    std::lock_guard<std::mutex> lock(mutex_);
    snapshot_.thruster_count = thruster_count;
    for (int i = 0; i < thruster_count && i < 16; ++i) snapshot_.thrust[i] = thrust[i];
  }
  mavlink::VehicleSnapshot get() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return snapshot_;
  }
  // rovsim/controller_status: what the controller flies, heard at `at` [s of the loop's clock].
  void set_report(const mavlink::ControllerReport& r, double at) {
    std::lock_guard<std::mutex> lock(mutex_);
    report_ = r;
    report_at_ = at;
  }
  // The report heard since the last call, if any.
  bool take_report(mavlink::ControllerReport& r, double& at) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (report_at_ < 0.0) return false;
    r = report_;
    at = report_at_;
    report_at_ = -1.0;
    return true;
  }

 private:
  mutable std::mutex mutex_;
  mavlink::VehicleSnapshot snapshot_;
  mavlink::ControllerReport report_;
  double report_at_ = -1.0;
};

// What the controller flies when not under the pilot, as the nearest ArduSub mode: its own path
// (the spiral) AUTO, a hold POSHOLD, a waypoint GUIDED, an altitude hold SURFTRAK.
std::uint32_t sub_mode_of(msg::ReferenceKind kind) {
  switch (kind) {
    case msg::REFERENCE_SPIRAL:
      return mavlink::kSubAuto;
    case msg::REFERENCE_HOLD:
      return mavlink::kSubPosHold;
    case msg::REFERENCE_WAYPOINT:
      return mavlink::kSubGuided;
    case msg::REFERENCE_ALTITUDE:
      return mavlink::kSubSurftrak;
  }
  return mavlink::kSubAuto;
}

mavlink::ControllerReport report_of(const msg::ControllerStatus& s) {
  mavlink::ControllerReport r;
  r.pilot_active = s.pilot_active();
  r.mode = static_cast<PilotMode>(static_cast<int>(s.pilot_mode()));
  r.armed = s.pilot_armed();
  r.reference_mode = sub_mode_of(s.reference());
  r.failsafe = s.failsafe();
  return r;
}

double steady_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::optional<int> port_option;      // --port
std::optional<int> gcs_port_option;  // --gcs-port

int run(NodeContext& node) {
  MavlinkConfig config = MavlinkConfig::from_config(node.config);
  if (port_option) {
    if (*port_option < 0 || *port_option > 65535) {
      throw ConfigError("--port " + std::to_string(*port_option) + ": must be in 0..65535");
    }
    config.port = *port_option;
  }
  if (gcs_port_option) {
    if (*gcs_port_option < 1 || *gcs_port_option > 65535) {
      throw ConfigError("--gcs-port " + std::to_string(*gcs_port_option) + ": must be in 1..65535");
    }
    config.gcs_port = *gcs_port_option;
  }
  const VehicleDescription vehicle = VehicleDescription::load(config.vehicle_file);
  const std::uint32_t vehicle_id = node.dds.vehicle_id;
  if (vehicle_id < 1 || vehicle_id > 250) {
    node.config.fail("dds.vehicle_id",
                     "a MAVLink system id is 1..250 (255 is the ground station's), got " +
                         std::to_string(vehicle_id));
  }
  if (config.port != 0 && config.port + static_cast<int>(vehicle_id) - 1 > 65535) {
    node.config.fail("port", "port + vehicle id - 1 is beyond 65535");
  }

  mavlink::VehicleLinkSettings link;
  link.sysid = static_cast<std::uint8_t>(vehicle_id);
  link.rates = config.streams;
  link.telemetry.origin_latitude_deg = config.origin_latitude_deg;
  link.telemetry.origin_longitude_deg = config.origin_longitude_deg;
  link.telemetry.water_density_kg_m3 = config.water_density_kg_m3;
  link.telemetry.gravity_m_s2 = config.gravity_m_s2;
  link.telemetry.surface_pressure_hpa = config.surface_pressure_hpa;
  link.telemetry.water_temperature_c = config.water_temperature_c;
  const int thrusters = vehicle.layout.count();
  for (int i = 0; i < thrusters && i < 16; ++i) {
    link.telemetry.max_forward_n[i] = vehicle.layout.thrusters[i].max_forward_n;
    link.telemetry.max_reverse_n[i] = vehicle.layout.thrusters[i].max_reverse_n;
  }
  link.parameters = config.parameters;
  link.controller_timeout_s = config.controller_timeout_s;
  link.pilot.dead_zone = config.dead_zone;
  link.pilot.gain = config.gain;
  link.pilot.controlled = vehicle.layout.controlled;
  link.pilot.origin = link.telemetry;
  mavlink::MavlinkVehicle mav(link);

  mavlink::UdpSettings udp;
  udp.address = config.address;
  udp.port = config.port == 0 ? 0 : config.port + static_cast<int>(vehicle_id) - 1;
  udp.gcs_address = config.gcs_address;
  udp.gcs_port = config.gcs_port;
  udp.max_peers = config.max_peers;
  udp.peer_timeout_s = config.peer_timeout_s;
  udp.receive_buffer_bytes = config.receive_buffer_bytes;
  std::optional<mavlink::UdpLink> socket;
  try {
    socket.emplace(udp);
  } catch (const std::runtime_error& e) {
    node.config.fail("port", e.what());
  }

  DdsParticipant participant(node.dds, node.name);
  LatestSnapshot latest;
  std::optional<TopicReader<msg::VehicleStatePubSubType>> state_reader;
  std::optional<TopicReader<msg::NavStatePubSubType>> estimate_reader;
  if (config.state_from_estimate) {
    estimate_reader.emplace(participant, topics::kNavState, TopicQos::kView,
                            [&](const msg::NavState& s) { latest.set(s); });
  } else {
    state_reader.emplace(
        participant, topics::kState, TopicQos::kView,
        [&](const msg::VehicleState& s) { latest.set(s); },
        [thrusters](const msg::VehicleState& s) { return thruster_count_mismatch(s, thrusters); });
  }
  // SERVO_OUTPUT_RAW: the thrust commanded (the allocator's), as an autopilot reports the PWM it
  // sends its ESCs, not what the propellers deliver.
  TopicReader<msg::ThrusterCommandPubSubType> thrust_reader(
      participant, topics::kThrustCommand, TopicQos::kView,
      [&](const msg::ThrusterCommand& s) {
        latest.set_thrust(static_cast<int>(s.thrust().size()), s.thrust().data());
      },
      [thrusters](const msg::ThrusterCommand& s) { return thruster_count_mismatch(s, thrusters); });

  // The HEARTBEAT's mode and armed flag: what the controller flies, not what was commanded.
  const double start = steady_s();
  TopicReader<msg::ControllerStatusPubSubType> status_reader(
      participant, topics::kControllerStatus, TopicQos::kView,
      [&](const msg::ControllerStatus& s) { latest.set_report(report_of(s), steady_s() - start); });

  log_line(
      "domain %d, vehicle %u: MAVLink system %u component 1 on UDP %s:%d, telemetry to %s:%d and "
      "every peer, state from %s, %.0f Hz",
      node.dds.domain_id, vehicle_id, vehicle_id, config.address.c_str(), socket->port(),
      config.gcs_address.c_str(), config.gcs_port,
      config.state_from_estimate ? topics::kNavState : topics::kState, config.loop_hz);

  // The pilot's steering (command/pilot_input.h) and GUIDED's waypoints, as rov_inject writes them.
  TopicWriter<msg::ControllerCommandPubSubType> command_writer(
      participant, topics::kControllerCommand, TopicQos::kLatched);
  std::vector<SteeringRequest> requests;
  std::uint64_t commands_written = 0;
  const auto write_requests = [&] {
    mav.take_requests(requests);
    for (const SteeringRequest& r : requests) {
      msg::ControllerCommand sample;
      to_msg(r, sample);
      sample.command_id(new_command_id());
      sample.sim_time(0.0);
      if (const char* why = invalid_reason(sample)) {
        log_line("controller command not sent: %s", why);
        continue;
      }
      command_writer.write(sample);
      ++commands_written;
    }
  };

  std::vector<std::string> events;
  mavlink::ControllerReport report;
  double report_at = 0.0;
  const auto broadcast = [&](double now) {
    return [&, now](const std::uint8_t* data, std::size_t size) {
      socket->broadcast(data, size, now);
    };
  };
  PeriodicLoop loop(config.loop_hz, node.shutdown);
  loop.run([&] {
    const double now = steady_s() - start;
    socket->poll(
        now, config.max_datagrams_per_tick, static_cast<std::size_t>(config.max_datagram_bytes),
        [&](const std::uint8_t* data, std::size_t size, const mavlink::UdpLink::Reply& reply) {
          return mav.receive(data, size, now, reply) > 0;
        },
        [&] { mav.oversized_datagram(); });
    write_requests();
    if (latest.take_report(report, report_at)) mav.controller_report(report, report_at);
    mav.tick(now, latest.get(), broadcast(now));
    mav.take_events(events);
    for (const std::string& e : events) log_line("%.3f s: %s", now, e.c_str());
    return true;
  });

  const mavlink::LinkCounters& c = mav.counters();
  log_line(
      "stopped: timer %s; %llu frames received, dropped: %llu bad checksum, %llu bad length, "
      "%llu unknown id, %llu bad flags, %llu MAVLink 1, %llu garbage bytes, %llu oversized "
      "datagrams; %llu for other systems; %llu commands; %llu frames sent (%llu send errors); %llu "
      "controller commands written",
      loop.stats().describe().c_str(), static_cast<unsigned long long>(c.parse.frames),
      static_cast<unsigned long long>(c.parse.bad_crc),
      static_cast<unsigned long long>(c.parse.bad_length),
      static_cast<unsigned long long>(c.parse.unknown_id),
      static_cast<unsigned long long>(c.parse.bad_flags),
      static_cast<unsigned long long>(c.parse.mavlink1),
      static_cast<unsigned long long>(c.parse.garbage_bytes),
      static_cast<unsigned long long>(c.oversized_datagrams),
      static_cast<unsigned long long>(c.other_system), static_cast<unsigned long long>(c.commands),
      static_cast<unsigned long long>(c.sent),
      static_cast<unsigned long long>(socket->send_errors()),
      static_cast<unsigned long long>(commands_written));
  log_line(
      "failsafes: GCS heartbeat lost %llu times, manual control lost %llu times; %llu button "
      "presses of functions rovsim has nothing for (camera, lights, trims, relays, input hold)",
      static_cast<unsigned long long>(c.gcs_failsafes),
      static_cast<unsigned long long>(c.pilot_failsafes),
      static_cast<unsigned long long>(mav.pilot().unsimulated_presses()));
  return 0;
}

}  // namespace

NodeSpec mavlink_node() {
  return {"rov_mavlink",
          "an ArduSub-compatible MAVLink 2 vehicle over UDP",
          [](CLI::App& app) {
            app.add_option(
                "--port", port_option,
                "UDP port vehicle 1 listens on (vehicle N: + N - 1), overrides the port key");
            app.add_option("--gcs-port", gcs_port_option,
                           "UDP port of the ground station, overrides the gcs_port key");
          },
          run,
          {}};
}

}  // namespace rovsim
