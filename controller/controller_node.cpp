// rov_controller as a component; its contract (topics, keys, clock modes) is in controller_node.h.
#include "controller/controller_node.h"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <optional>

#include "command/command_msg.h"
#include "common/command_queue.h"
#include "common/frames.h"
#include "common/input_watchdog.h"
#include "common/log.h"
#include "common/periodic_loop.h"
#include "common/sim_schedule.h"
#include "common/topic_endpoints.h"
#include "controller/controller_config.h"
#include "controller/controller_plugin.h"

namespace rovsim {
namespace {

struct StateInput {
  Vector6d eta = Vector6d::Zero();
  Vector6d nu = Vector6d::Zero();
  double sim_time = 0.0;
  double command_scale = 1.0;
  std::uint64_t seq = 0;
  bool running = false;            // sim time has started
  std::optional<double> altitude;  // [m] nav_state's altitude estimate, when valid
};

// The fields a plant state and a navigator estimate share; `seq` is the plant state's.
template <typename Sample>
StateInput state_input(const Sample& s, std::uint64_t seq) {
  StateInput in;
  for (int i = 0; i < kDof; ++i) {
    in.eta[i] = s.eta()[i];
    in.nu[i] = s.nu()[i];
  }
  in.sim_time = s.sim_time();
  in.command_scale = s.command_scale();
  in.seq = seq;
  in.running = s.running();
  return in;
}

StateInput from_msg(const msg::VehicleState& s) {
  return state_input(s, s.seq());
}

// state_source: estimate — the navigator's estimate, with the sim time, seq (of the plant state
// it answers), command_scale and running of that state.
StateInput from_msg(const msg::NavState& s) {
  StateInput in = state_input(s, s.state_seq());
  if (s.altitude_valid()) in.altitude = s.altitude_m();
  return in;
}

// A steering command as the node applies it: from rovsim/controller_cmd (with its command_id)
// or from the scenario's schedule (id 0).
struct SteeringCommand {
  std::uint64_t id = 0;
  SteeringRequest request;
};

ControlLaw to_law(SteeringLaw law) {
  return law == SteeringLaw::kSmc ? ControlLaw::kSmc : ControlLaw::kAsm;
}

msg::ReferenceKind to_msg(ReferenceKind kind) {
  switch (kind) {
    case ReferenceKind::kSpiral:
      return msg::REFERENCE_SPIRAL;
    case ReferenceKind::kHold:
      return msg::REFERENCE_HOLD;
    case ReferenceKind::kWaypoint:
      return msg::REFERENCE_WAYPOINT;
    case ReferenceKind::kAltitude:
      return msg::REFERENCE_ALTITUDE;
  }
  return msg::REFERENCE_HOLD;
}

template <std::size_t N>
void copy_to(const Vector6d& v, std::array<double, N>& out) {
  for (int i = 0; i < kDof; ++i) out[i] = v[i];
}

// The law, its reference and the two writers: one command per call of answer(). `plugin`: the
// law of `law: plugin` (loaded and configured), which then computes τ instead of the built-in.
class ControllerNode {
 public:
  ControllerNode(const ControllerConfig& config, DdsParticipant& participant,
                 ControllerPlugin* plugin)
      : config_(config),
        plugin_(plugin),
        controller_(VehicleModel(config.nominal_model), config.gains, config.law,
                    config.controlled),
        reference_(config.spiral, config.reference, config.hold_pose, config.steering),
        pilot_(config.pilot),
        events_(config.schedule),
        max_dt_(5.0 / config.rate_hz),
        wrench_writer_(participant, topics::kWrenchCommand, TopicQos::kLoop),
        status_writer_(participant, topics::kControllerStatus, TopicQos::kLoop) {
    reference_.set_altitude_filter_s(config.altitude_filter_s);
  }

  // DDS thread: queue a steering command for the next state answered.
  void on_command(const msg::ControllerCommand& s) {
    commands_.push({s.command_id(), rovsim::from_msg(s)});
  }

  // Computes and publishes the command for this state, valid until sim time valid_until.
  void answer(const StateInput& state, double valid_until) {
    std::lock_guard<std::mutex> lock(mutex_);
    const double dt = answered_ == 0 ? 0.0 : std::clamp(state.sim_time - last_time_, 0.0, max_dt_);
    ++answered_;
    last_time_ = state.sim_time;
    const std::optional<double> seabed = seabed_below(state);
    steer(state, seabed);
    reference_.track_seabed(seabed, state.sim_time);
    // Under the pilot (command/pilot_input.h) its set point, except in guided, which steers by
    // the waypoint reference; the law runs on either.
    const bool pilot = pilot_.active() && !pilot_.guided();
    const ReferencePoint ref =
        pilot ? pilot_.reference(state.eta, kinematic_jacobian(state.eta) * state.nu, dt)
              : reference_.at(state.sim_time);
    ControllerOutput out = plugin_ != nullptr ? compute_plugin(state, ref, dt)
                                              : controller_.compute(state.eta, state.nu, ref, dt,
                                                                    state.command_scale < 1.0);
    if (config_.open_loop) out.tau = config_.open_loop_wrench;  // the law runs, unused
    if (pilot_.active()) out.tau = pilot_.wrench(out.tau);

    copy_to(out.tau, wrench_.tau());
    wrench_.sim_time(state.sim_time);
    wrench_.valid_until(valid_until);

    status_.sim_time(state.sim_time);
    status_.law(plugin_ != nullptr                      ? msg::LAW_PLUGIN
                : config_.open_loop                     ? msg::LAW_OPEN_LOOP
                : controller_.law() == ControlLaw::kAsm ? msg::LAW_ASM
                                                        : msg::LAW_SMC);
    status_.reference(to_msg(reference_.kind()));
    copy_to(ref.eta, status_.eta_d());
    copy_to(ref.eta_dot, status_.eta_d_dot());
    copy_to(ref.eta_ddot, status_.eta_d_ddot());
    copy_to(out.error, status_.error());
    copy_to(out.surface, status_.surface());
    copy_to(out.d_hat, status_.d_hat());
    copy_to(out.k1, status_.k1());
    status_.adaptation_frozen(out.adaptation_frozen);
    status_.last_command_id(last_command_id_);
    status_.law_transfer(controller_.law_transfer());
    status_.reference_transfer(reference_.transfer(state.sim_time));
    copy_to(reference_.target(state.sim_time), status_.reference_target());
    // The pilot's input as flown (rov_mavlink's HEARTBEAT reports it) and the link's failsafes.
    const PilotInput& p = pilot_.input();
    status_.pilot_active(pilot_.active());
    status_.pilot_mode(static_cast<msg::PilotMode>(static_cast<int>(p.mode)));
    status_.pilot_armed(pilot_.active() && p.armed);
    status_.pilot_gcs_failsafe(static_cast<msg::PilotFailsafe>(static_cast<int>(link_gcs_)));
    status_.pilot_input_failsafe(static_cast<msg::PilotFailsafe>(static_cast<int>(link_input_)));
    send(state.running, state.seq);
  }

  // Publishes the last command again, as the answer to the state `state_seq` at the same sim
  // time (the plant holding t = 0, or asking again in lockstep).
  void resend(bool plant_running, std::uint64_t state_seq) {
    std::lock_guard<std::mutex> lock(mutex_);
    send(plant_running, state_seq);
  }

  // DDS thread: a state arrived (answered or not), for the failsafe.
  void state_arrived() {
    std::lock_guard<std::mutex> lock(mutex_);
    last_arrival_ = steady_seconds();
  }

  // Timer: the stale-state failsafe. While tripped nothing is commanded and the status (the
  // last one, failsafe = true) is published at every tick.
  void check_failsafe(InputWatchdog& watchdog) {
    std::lock_guard<std::mutex> lock(mutex_);
    const double now = steady_seconds();
    if (last_arrival_ > 0.0) watchdog.feed(last_arrival_);
    switch (watchdog.check(now)) {
      case InputWatchdog::Change::kTripped:
        log_line("failsafe: no %s for %.3f s (timeout %g s): not commanding", topics::kState,
                 watchdog.age(now), watchdog.timeout_s());
        break;
      case InputWatchdog::Change::kCleared:
        log_line("failsafe cleared: %s is back; commanding again", topics::kState);
        break;
      case InputWatchdog::Change::kNone:
        break;
    }
    if (!watchdog.tripped()) return;
    status_.failsafe(true);
    status_writer_.write(status_);
  }

  bool answered_time(double t) const { return answered_ > 0 && t == last_time_; }
  std::uint64_t commands() const { return answered_; }
  std::uint64_t steering_commands() const { return steered_; }

 private:
  static double steady_seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }

  ControllerOutput compute_plugin(const StateInput& state, const ReferencePoint& ref, double dt) {
    ControllerInput in;
    in.t = state.sim_time;
    in.dt = dt;
    in.eta = state.eta;
    in.nu = state.nu;
    in.reference = ref;
    in.allocator_saturated = state.command_scale < 1.0;
    const std::uint64_t failures = plugin_->compute_failures();
    ControllerOutput out = plugin_->compute(in);
    if (failures == 0 && plugin_->compute_failures() > 0) {
      log_line(
          "the plug-in's compute() threw at %s; its wrench is NaN (dropped by the "
          "allocator); further throws counted",
          plugin_->first_failure().c_str());
    }
    return out;
  }

  void send(bool plant_running, std::uint64_t state_seq) {
    status_.failsafe(false);
    wrench_.state_seq(state_seq);
    if (plant_running && !run_started_) {
      run_started_ = true;
      wrench_writer_.restart_sequence();
      status_writer_.restart_sequence();
    }
    wrench_writer_.write(wrench_);
    status_writer_.write(status_);
  }

  // The seabed's depth below the vehicle: the estimate's z plus its altitude (state_source:
  // estimate), or the seabed file's depth at the true x y (truth); nothing without either.
  std::optional<double> seabed_below(const StateInput& state) const {
    if (config_.state_from_estimate) {
      if (state.altitude) return state.eta[2] + *state.altitude;
      return std::nullopt;
    }
    if (config_.seabed) return config_.seabed->depth(state.eta[0], state.eta[1]);
    return std::nullopt;
  }

  // The scenario's events due at the state's sim time (all of them, in order), then the oldest
  // live steering command waiting, if any: one per state, so that each command_id is echoed in
  // at least one status sample.
  void steer(const StateInput& state, const std::optional<double>& seabed) {
    const double t = state.sim_time;
    while (const SteeringSchedule::Event* e = events_.take_due(t)) {
      char origin[200];
      std::snprintf(origin, sizeof(origin), "scheduled event %zu/%zu (at_s %g) '%s' applied",
                    events_.applied(), events_.size(), e->at_s, e->text.c_str());
      apply({0, e->command}, state, seabed, origin);
    }
    if (commands_.take_all(incoming_)) {
      backlog_.insert(backlog_.end(), incoming_.begin(), incoming_.end());
    }
    if (backlog_.empty()) return;
    const SteeringCommand c = backlog_.front();
    backlog_.erase(backlog_.begin());
    char origin[40];
    std::snprintf(origin, sizeof(origin), "command %llu", static_cast<unsigned long long>(c.id));
    apply(c, state, seabed, origin);
    last_command_id_ = c.id;
  }

  // One steering command at the state's sim time; `origin` names it in the log.
  void apply(const SteeringCommand& c, const StateInput& state, const std::optional<double>& seabed,
             const char* origin) {
    const double t = state.sim_time;
    const SteeringRequest& r = c.request;
    switch (r.kind) {
      case SteeringKind::kHold:
        pilot_.deactivate();
        reference_.hold(state.eta, t);
        log_line("t = %.3f s: %s: hold x %.2f y %.2f z %.2f m, heading %.1f deg", t, origin,
                 state.eta[0], state.eta[1], state.eta[2], state.eta[5] * 180.0 / M_PI);
        break;
      case SteeringKind::kWaypoint:
        if (!pilot_.guided()) pilot_.deactivate();
        reference_.go_to(r.waypoint[0], r.waypoint[1], r.waypoint[2], r.waypoint[3], t);
        log_line("t = %.3f s: %s: waypoint x %.2f y %.2f z %.2f m, heading %.1f deg", t, origin,
                 r.waypoint[0], r.waypoint[1], r.waypoint[2], r.waypoint[3] * 180.0 / M_PI);
        break;
      case SteeringKind::kSpiral:
        pilot_.deactivate();
        reference_.resume_spiral(t);
        log_line("t = %.3f s: %s: spiral resumed at its time %.3f s", t, origin,
                 reference_.spiral_clock(t));
        break;
      case SteeringKind::kLaw:
        if (plugin_ != nullptr) {
          log_line("t = %.3f s: %s: law %s ignored: the law is the plug-in %s", t, origin,
                   to_string(to_law(r.law)).c_str(), plugin_->path().c_str());
          break;
        }
        controller_.switch_law(to_law(r.law), config_.law_transfer_s);
        log_line("t = %.3f s: %s: law %s, bumpless over %.1f s", t, origin,
                 to_string(to_law(r.law)).c_str(), config_.law_transfer_s);
        break;
      case SteeringKind::kPilot:
        apply_pilot(r.pilot, state, origin);
        ++steered_;
        return;
      case SteeringKind::kAltitude: {
        if (!seabed) {
          log_line("t = %.3f s: %s: altitude %.2f m refused: no altitude to hold it by (%s)", t,
                   origin, r.altitude_m,
                   config_.state_from_estimate
                       ? "nav_state has no valid altitude: is the DVL locked?"
                       : "controller.yaml has no seabed_file");
          ++steered_;
          return;
        }
        pilot_.deactivate();
        const double x = r.altitude_here ? state.eta[0] : r.waypoint[0];
        const double y = r.altitude_here ? state.eta[1] : r.waypoint[1];
        const double psi = r.altitude_here ? state.eta[5] : r.waypoint[3];
        reference_.hold_altitude(r.altitude_m, x, y, psi, *seabed, t);
        log_line(
            "t = %.3f s: %s: altitude %.2f m above the seabed (at %.2f m) at x %.2f y %.2f m, "
            "heading %.1f deg",
            t, origin, r.altitude_m, *seabed, x, y, psi * 180.0 / M_PI);
        break;
      }
    }
    if (r.kind != SteeringKind::kLaw) {
      log_line("reference moves over %.1f s", reference_.transition_s());
    }
    ++steered_;
  }

  // A pilot sample: logged only when the mode or arming changes (sticks come at tens of Hz).
  void apply_pilot(const PilotInput& input, const StateInput& state, const char* origin) {
    const double t = state.sim_time;
    const bool was_active = pilot_.active(), was_guided = pilot_.guided();
    const PilotInput before = pilot_.input();
    // The link's failsafes are shown whether or not its mode is flown.
    if (input.gcs_failsafe != link_gcs_ || input.input_failsafe != link_input_) {
      log_line("t = %.3f s: %s: the pilot's link: GCS failsafe %s, pilot input failsafe %s", t,
               origin, pilot_failsafe_action(input.gcs_failsafe),
               pilot_failsafe_action(input.input_failsafe));
    }
    link_gcs_ = input.gcs_failsafe;
    link_input_ = input.input_failsafe;
    const std::string refusal = pilot_.command(input, state.eta);
    if (!refusal.empty()) {
      if (input.mode != refused_mode_)
        log_line("t = %.3f s: %s: refused: %s", t, origin, refusal.c_str());
      refused_mode_ = input.mode;
      return;
    }
    refused_mode_.reset();
    if (pilot_.guided() && !was_guided) reference_.hold(state.eta, t);  // guided starts holding
    if (!was_active || before.mode != input.mode || before.armed != input.armed) {
      log_line("t = %.3f s: %s: pilot %s, %s at x %.2f y %.2f z %.2f m, heading %.1f deg", t,
               origin, pilot_mode_name(input.mode),
               input.armed ? "armed" : "disarmed (zero wrench)", state.eta[0], state.eta[1],
               state.eta[2], state.eta[5] * 180.0 / M_PI);
    }
  }

  const ControllerConfig& config_;
  ControllerPlugin* plugin_;  // law: plugin; else nullptr
  SlidingModeController controller_;
  SteeredReference reference_;
  PilotControl pilot_;
  std::optional<PilotMode> refused_mode_;          // the last refusal logged (once per mode asked)
  PilotFailsafe link_gcs_ = PilotFailsafe::kNone;  // as the last pilot sample said
  PilotFailsafe link_input_ = PilotFailsafe::kNone;
  SteeringSchedule events_;  // the scenario's, with its own progress
  CommandQueue<SteeringCommand> commands_;
  std::vector<SteeringCommand> incoming_;
  std::vector<SteeringCommand> backlog_;
  std::uint64_t last_command_id_ = 0;
  std::uint64_t steered_ = 0;
  double max_dt_;  // d̂ never integrates over a long gap
  std::uint64_t answered_ = 0;
  double last_time_ = 0.0;
  bool run_started_ = false;
  msg::WrenchCommand wrench_;
  msg::ControllerStatus status_;
  TopicWriter<msg::WrenchCommandPubSubType> wrench_writer_;
  TopicWriter<msg::ControllerStatusPubSubType> status_writer_;
  std::mutex mutex_;           // the state reader's callback and the timer's failsafe
  double last_arrival_ = 0.0;  // [s, steady clock] of the last state; 0: none yet
};

int run(NodeContext& node) {
  const ControllerConfig config = ControllerConfig::from_config(node.config);
  InputWatchdog watchdog(
      node.config.section("failsafe").get_in_range("timeout_s", 0.2, 0.001, 60.0));
  node.config.reject_unknown_keys();
  // law: plugin: loaded and configured before anything starts; a refusal exits 2, naming it.
  std::optional<ControllerPlugin> plugin;
  const VehicleModel nominal_model(config.nominal_model);
  if (!config.plugin_path.empty()) {
    try {
      plugin.emplace(ControllerPlugin::load(config.plugin_path));
    } catch (const ControllerPluginError& e) {
      node.config.fail("plugin", e.what());
    }
    try {
      plugin->configure(config.plugin_params,
                        ControllerContext{&nominal_model, config.controlled, config.rate_hz});
    } catch (const ControllerPluginError& e) {
      node.config.fail("plugin_params", e.what());
    }
  }

  DdsParticipant participant(node.dds, node.name);
  ControllerNode controller(config, participant, plugin ? &*plugin : nullptr);
  SimSchedule schedule(config.rate_hz);
  StateRateCheck rate_check(config.rate_hz);
  std::atomic<double> state_hz{0.0};  // [Hz] as learned; 0 until then
  std::atomic<bool> rate_refused{false};
  // Both sources answer alike: a state (true or estimated) reaching the next tick gets a command.
  auto on_state = [&](const StateInput& s) {
    if (rate_refused) return;
    controller.state_arrived();
    if (state_hz == 0.0) {
      const auto verdict = rate_check.observe(s.seq, s.sim_time, s.running);
      if (verdict != StateRateCheck::Verdict::kUnknown) state_hz = rate_check.state_hz();
      if (verdict == StateRateCheck::Verdict::kRefused) {
        rate_refused = true;
        node.shutdown.request();
        return;
      }
    }
    if (schedule.due(s.sim_time)) {
      controller.answer(s, schedule.next_time());
    } else if (controller.answered_time(s.sim_time)) {
      controller.resend(s.running, s.seq);
    }
  };
  std::optional<TopicReader<msg::VehicleStatePubSubType>> state_reader;
  std::optional<TopicReader<msg::NavStatePubSubType>> estimate_reader;
  if (config.state_from_estimate) {
    estimate_reader.emplace(
        participant, topics::kNavState, TopicQos::kLoop,
        [&](const msg::NavState& s) { on_state(from_msg(s)); },
        TopicReader<msg::NavStatePubSubType>::Check{}, watchdog.timeout_s());
  } else {
    state_reader.emplace(
        participant, topics::kState, TopicQos::kLoop,
        [&](const msg::VehicleState& s) { on_state(from_msg(s)); },
        [thrusters = config.thruster_count](const msg::VehicleState& s) {
          return thruster_count_mismatch(s, thrusters);
        },
        watchdog.timeout_s());
  }
  const char* state_topic = config.state_from_estimate ? topics::kNavState : topics::kState;
  auto states_accepted = [&] {
    return state_reader ? state_reader->accepted() : estimate_reader->accepted();
  };
  TopicReader<msg::ControllerCommandPubSubType> command_reader(
      participant, topics::kControllerCommand, TopicQos::kLatched,
      [&](const msg::ControllerCommand& s) { controller.on_command(s); });

  log_line(
      "domain %d, vehicle %u: %s law, gains '%s', %s reference, %.0f Hz, state from %s, %s clock, "
      "%zu scheduled events",
      node.dds.domain_id, node.dds.vehicle_id,
      plugin             ? ("plug-in " + plugin->path()).c_str()
      : config.open_loop ? "open_loop"
                         : to_string(config.law).c_str(),
      config.gains_preset.c_str(), config.reference == ReferenceKind::kSpiral ? "spiral" : "hold",
      config.rate_hz, state_topic, to_string(node.clock), config.schedule.size());

  // The timer: nothing here computes a command (the state reader does).
  auto next_wait_message = std::chrono::steady_clock::now();
  PeriodicLoop loop(config.rate_hz, node.shutdown, node.timer);
  loop.run([&] {
    if (states_accepted() == 0 && std::chrono::steady_clock::now() >= next_wait_message) {
      log_line("waiting for %s", state_topic);
      next_wait_message += std::chrono::seconds(5);
    }
    // Real time only: in lockstep a stalled loop (a frozen recorder) is no lost input.
    if (node.clock == ClockMode::kRealtime) controller.check_failsafe(watchdog);
    return true;
  });

  if (rate_refused) {
    char what[300];
    std::snprintf(what, sizeof(what),
                  "%g Hz does not divide the plant's state rate, %g Hz (learned from the "
                  "sim_time spacing of %s): use %g Hz divided by a whole number",
                  config.rate_hz, state_hz.load(), state_topic, state_hz.load());
    node.config.fail("rate_hz", what);
  }
  log_line(
      "stopped: timer %s; %llu commands (answering %g Hz states at %g Hz), %llu steering "
      "commands; failsafe: %d trips; dropped samples: %s %llu (and %llu of a second writer, "
      "%llu of other vehicles), controller_cmd %llu",
      loop.stats().describe().c_str(), static_cast<unsigned long long>(controller.commands()),
      state_hz.load(), config.rate_hz,
      static_cast<unsigned long long>(controller.steering_commands()), watchdog.trips(),
      state_topic,
      static_cast<unsigned long long>(state_reader ? state_reader->rejected()
                                                   : estimate_reader->rejected()),
      static_cast<unsigned long long>(state_reader ? state_reader->foreign_writer()
                                                   : estimate_reader->foreign_writer()),
      static_cast<unsigned long long>(state_reader ? state_reader->other_vehicle()
                                                   : estimate_reader->other_vehicle()),
      static_cast<unsigned long long>(command_reader.rejected()));
  if (plugin && plugin->compute_failures() > 0) {
    log_line("the plug-in's compute() threw %llu times (first at %s)",
             static_cast<unsigned long long>(plugin->compute_failures()),
             plugin->first_failure().c_str());
  }
  return 0;
}

}  // namespace

NodeSpec controller_node() {
  return {"rov_controller",
          "adaptive sliding-mode (ASM) or traditional SMC controller",
          {},
          run,
          {topics::kWrenchCommand, topics::kControllerStatus}};
}

}  // namespace rovsim
