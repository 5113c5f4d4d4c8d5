// rov_disturbance as a component; its contract (topics, keys, clock modes) is in
// disturbance_node.h.
#include "disturbance/disturbance_node.h"

#include <atomic>
#include <chrono>
#include <utility>

#include "command/command_msg.h"
#include "common/command_queue.h"
#include "common/latest.h"
#include "common/log.h"
#include "common/periodic_loop.h"
#include "common/sim_schedule.h"
#include "common/topic_endpoints.h"
#include "disturbance/disturbance_schedule.h"
#include "disturbance/injection_msg.h"
#include "disturbance/injection_state.h"
#include "seabed/seabed_file.h"
#include "vehicle/vehicle_file.h"
#include "water/water_properties.h"

namespace rovsim {
namespace {

struct ReceivedCommand {
  std::uint64_t id = 0;
  InjectionCommand command;
};

// The model with its injection, and the two writers: one sample per call of answer().
class DisturbanceNode {
 public:
  DisturbanceNode(const DisturbanceConfig& config, int thruster_count, DisturbanceSchedule events,
                  double active_period_s, DdsParticipant& participant)
      : injection_(config, thruster_count),
        events_(std::move(events)),
        active_period_s_(active_period_s),
        writer_(participant, topics::kDisturbance, TopicQos::kLoop),
        active_writer_(participant, topics::kDisturbanceActive, TopicQos::kLatched) {}

  // DDS thread: queue a command for the next sample.
  void on_command(const msg::DisturbanceCommand& s) {
    commands_.push({s.command_id(), from_msg(s)});
  }

  // Draws and publishes the sample for sim time t, valid until sim time valid_until. `euler`:
  // the vehicle's attitude (for NED forces); `position`: where it is (for the waves).
  void answer(double t, double valid_until, bool plant_running, const Vector3d& euler,
              const Vector3d& position) {
    apply_scheduled(t);
    apply_commands(t);
    const DisturbanceSample sample = injection_.sample(t, euler, position);
    for (int i = 0; i < 3; ++i) out_.current_ned()[i] = sample.current_ned[i];
    for (int i = 0; i < kDof; ++i) out_.wrench_body()[i] = sample.wrench_body[i];
    out_.current_speed(sample.current_speed_m_s);
    out_.current_direction_deg(sample.current_direction_deg);
    out_.preset(preset_to_msg(injection_.active().preset));
    out_.amplitude(injection_.active().amplitude_n);
    write_waves(injection_.active().waves, sample.waves);
    const ThrustVector& efficiency = injection_.active().thruster_efficiency;
    out_.thruster_efficiency().assign(efficiency.data(), efficiency.data() + efficiency.size());
    out_.sim_time(t);
    out_.valid_until(valid_until);
    ++samples_;
    // The confirmation first: in a container the loop sample is stepped on inside its write().
    publish_active(t, plant_running);
    resend(plant_running);
  }
  // The last sample again (lockstep: the plant asked again). While the plant holds t = 0,
  // commands are applied now, so that rov_inject hears back before sim time starts.
  void resend(bool plant_running) {
    if (plant_running && !run_started_) {
      run_started_ = true;
      writer_.restart_sequence();
    }
    writer_.write(out_);
  }
  void apply_while_holding(double t) {
    if (apply_commands(t)) publish_active(t, false);
  }
  bool answered_time(double t) const { return samples_ > 0 && t == out_.sim_time(); }
  const DisturbanceConfig& scenario() const { return injection_.scenario(); }
  std::uint64_t commands_applied() const { return applied_; }
  std::uint64_t commands_rejected() const { return rejected_; }
  const DisturbanceSchedule& events() const { return events_; }

 private:
  // The scenario's events due at sim time t, before any live command of the same sample.
  void apply_scheduled(double t) {
    while (const DisturbanceSchedule::Event* e = events_.take_due(t)) {
      const CommandOutcome outcome = injection_.apply(e->command, t);
      log_line("t = %.3f s: scheduled event %zu/%zu (at_s %g) '%s' %s: %s", t, events_.applied(),
               events_.size(), e->at_s, e->text.c_str(), outcome.applied ? "applied" : "rejected",
               outcome.detail.c_str());
    }
  }

  // Applies every queued command at sim time t; true if there was one.
  bool apply_commands(double t) {
    if (!commands_.take_all(received_)) return false;
    for (const ReceivedCommand& c : received_) {
      const CommandOutcome outcome = injection_.apply(c.command, t);
      (outcome.applied ? applied_ : rejected_)++;
      log_line("t = %.3f s: command %llu %s: %s", t, static_cast<unsigned long long>(c.id),
               outcome.applied ? "applied" : "rejected", outcome.detail.c_str());
      for (int i = kRecent - 1; i > 0; --i) {
        active_.recent_command_ids()[i] = active_.recent_command_ids()[i - 1];
        active_.recent_command_results()[i] = active_.recent_command_results()[i - 1];
      }
      const msg::CommandResult result =
          outcome.applied ? msg::COMMAND_APPLIED : msg::COMMAND_REJECTED;
      active_.recent_command_ids()[0] = c.id;
      active_.recent_command_results()[0] = result;
      active_.last_command_id(c.id);
      active_.last_command_result(result);
      active_.last_command_time(t);
      active_.last_command_detail(outcome.detail.substr(0, kDetailLength));
      active_news_ = true;
    }
    return true;
  }

  void write_waves(const SeaState& sea, const WaveKinematics& at_vehicle) {
    for (int i = 0; i < 3; ++i) {
      out_.wave_velocity_ned()[i] = at_vehicle.velocity_ned[i];
      out_.wave_acceleration_ned()[i] = at_vehicle.acceleration_ned[i];
    }
    out_.wave_elevation(at_vehicle.elevation_m);
    sea_to_msg(sea, out_);
  }

  // On a change, and every active_period_s of sim time while the plant runs.
  void publish_active(double t, bool plant_running) {
    const bool changed = injection_.take_changed() || active_news_;
    const bool due = plant_running && t + kTimeTolerance >= next_active_time_;
    if (!changed && !due) return;
    active_news_ = false;
    to_msg(injection_.active(), t, active_);
    active_writer_.write(active_);
    next_active_time_ = t + active_period_s_;
  }

  static constexpr int kRecent = 8;                  // recent_command_ids in the IDL
  static constexpr std::size_t kDetailLength = 159;  // string<160>
  static constexpr double kTimeTolerance = 1e-9;

  InjectionState injection_;
  DisturbanceSchedule events_;
  double active_period_s_;
  TopicWriter<msg::DisturbancePubSubType> writer_;
  TopicWriter<msg::DisturbanceActivePubSubType> active_writer_;
  CommandQueue<ReceivedCommand> commands_;
  std::vector<ReceivedCommand> received_;
  msg::Disturbance out_;
  msg::DisturbanceActive active_;
  bool active_news_ = false;
  double next_active_time_ = 0.0;
  std::uint64_t samples_ = 0;
  std::uint64_t applied_ = 0;
  std::uint64_t rejected_ = 0;
  bool run_started_ = false;
};

Vector3d attitude(const msg::VehicleState& s) {
  return Vector3d(s.eta()[3], s.eta()[4], s.eta()[5]);
}

Vector3d position(const msg::VehicleState& s) {
  return Vector3d(s.eta()[0], s.eta()[1], s.eta()[2]);
}

int run(NodeContext& node) {
  const double rate_hz = node.config.get_rate_hz("rate_hz", 50.0, kMaxDisturbanceHz);
  DisturbanceConfig model_config = DisturbanceConfig::from_config(node.config.section("model"));
  // The water the waves are on (water.yaml; none: deep sea water).
  const WaterProperties water = WaterProperties::from_water_file_key(node.config);
  model_config.waves.depth_m = water.depth_m;
  // With a seabed, the waves' depth is its depth under the scenario's origin (linear theory
  // takes one depth; a grid's varies, the origin is where the scenarios put the work).
  const std::string seabed_file = seabed_file_key(node.config);
  if (!seabed_file.empty()) {
    const double depth = SeabedDescription::load(seabed_file).seabed.depth(0.0, 0.0);
    // 0 would mean deep water to the dispersion relation, and above it there is no sea.
    if (!(depth > 0.0)) {
      node.config.fail("seabed_file", seabed_file + ": the seabed under the origin is at " +
                                          std::to_string(depth) +
                                          " m, not below the surface: the waves need water "
                                          "depth there (> 0 m)");
    }
    model_config.waves.depth_m = depth;
  }
  model_config.waves.gravity_m_s2 = water.gravity_m_s2;
  const double active_period_s =
      node.config.section("injection").get_positive("active_period_s", 1.0);
  const int thrusters =
      VehicleDescription::load(node.config.resolve_path("vehicle_file", "vehicle.yaml"))
          .layout.count();
  DisturbanceSchedule events = disturbance_schedule(node.config, model_config, thrusters);
  node.config.reject_unknown_keys();

  DdsParticipant participant(node.dds, node.name);
  DisturbanceNode disturbance(model_config, thrusters, std::move(events), active_period_s,
                              participant);
  const bool lockstep = node.clock == ClockMode::kLockstep;
  SimSchedule schedule(rate_hz);
  struct StateTime {
    double t = 0.0;
    bool running = false;
    Vector3d euler = Vector3d::Zero();
    Vector3d position = Vector3d::Zero();
  };
  Latest<StateTime> sim_time;
  TopicReader<msg::VehicleStatePubSubType> state_reader(
      participant, topics::kState, TopicQos::kLoop,
      [&](const msg::VehicleState& s) {
        if (!lockstep) {
          sim_time.set({s.sim_time(), s.running(), attitude(s), position(s)});
        } else if (schedule.due(s.sim_time())) {
          disturbance.answer(s.sim_time(), schedule.next_time(), s.running(), attitude(s),
                             position(s));
        } else if (disturbance.answered_time(s.sim_time())) {
          if (!s.running()) disturbance.apply_while_holding(s.sim_time());
          disturbance.resend(s.running());
        }
      },
      [thrusters](const msg::VehicleState& s) { return thruster_count_mismatch(s, thrusters); });
  // Declared after the node whose queue it fills, so it is destroyed first.
  TopicReader<msg::DisturbanceCommandPubSubType> command_reader(
      participant, topics::kDisturbanceCommand, TopicQos::kLatched,
      [&](const msg::DisturbanceCommand& s) { disturbance.on_command(s); });
  log_line(
      "domain %d, vehicle %u: preset %s (%.0f N), current %s, seed %llu, %.0f Hz, %s clock, "
      "%zu scheduled events; waves: %s",
      node.dds.domain_id, node.dds.vehicle_id, to_string(model_config.preset).c_str(),
      model_config.force_amplitude_n(), model_config.current_enabled ? "on" : "off",
      static_cast<unsigned long long>(model_config.seed), rate_hz, to_string(node.clock),
      disturbance.events().size(), model_config.waves.describe().c_str());

  auto next_wait_message = std::chrono::steady_clock::now();
  PeriodicLoop loop(rate_hz, node.shutdown, node.timer);
  loop.run([&] {
    const bool have_state = lockstep ? state_reader.accepted() > 0 : sim_time.updates() > 0;
    if (!have_state && std::chrono::steady_clock::now() >= next_wait_message) {
      log_line("waiting for %s%s", topics::kState,
               lockstep ? "" : " (publishing at t = 0 meanwhile)");
      next_wait_message += std::chrono::seconds(5);
    }
    if (lockstep) return true;  // lockstep answers in the reader
    StateTime now;
    sim_time.get(now);
    disturbance.answer(now.t, now.t + 1.0 / rate_hz, now.running, now.euler, now.position);
    return true;
  });

  log_line(
      "stopped: %s; commands applied %llu, rejected %llu; dropped samples: state %llu, "
      "disturbance_cmd %llu",
      lockstep ? "lockstep" : loop.stats().describe().c_str(),
      static_cast<unsigned long long>(disturbance.commands_applied()),
      static_cast<unsigned long long>(disturbance.commands_rejected()),
      static_cast<unsigned long long>(state_reader.rejected()),
      static_cast<unsigned long long>(command_reader.rejected()));
  return 0;
}

}  // namespace

NodeSpec disturbance_node() {
  return {"rov_disturbance",
          "current and external force generator (eq. 23-26)",
          {},
          run,
          {topics::kDisturbance}};
}

}  // namespace rovsim
