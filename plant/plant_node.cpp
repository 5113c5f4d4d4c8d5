// rov_plant as a component; its contract (topics, keys, clock modes) is in plant_node.h.
#include "plant/plant_node.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "command/command_msg.h"
#include "common/input_watchdog.h"
#include "common/log.h"
#include "common/periodic_loop.h"
#include "common/topic_endpoints.h"
#include "plant/loop_timeliness.h"
#include "plant/plant_checkpoint.h"
#include "plant/plant_config.h"
#include "plant/recorder_gate.h"

namespace rovsim {
namespace {

using Clock = std::chrono::steady_clock;

Clock::duration seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

struct HeldInput {
  bool present = false;
  double sim_time = 0.0;     // [s] the state time it answers
  double valid_until = 0.0;  // [s] the publisher's next sample is due then
};

// The inputs the DDS threads deliver, behind one mutex so that the lockstep wait sees both.
class PlantInbox {
 public:
  PlantInbox(RecorderGate gate, int thruster_count)
      : thrust_(ThrustVector::Zero(thruster_count)),
        efficiency_(ThrustVector::Ones(thruster_count)),
        recorders_(std::move(gate)) {}

  void set_thrust(const msg::ThrusterCommand& s) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (int i = 0; i < thrust_.size(); ++i) thrust_[i] = s.thrust()[i];
      scale_ = s.scale();
      thrust_time_ = {true, s.sim_time(), s.valid_until()};
      thrust_state_seq_ = s.state_seq();
    }
  }
  // Real time: whether the thrust command held satisfies `good` (given what it answers).
  template <typename Good>
  bool thrust_satisfies(Good good) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return thrust_time_.present && good(ThrustAnswer{true, thrust_state_seq_, thrust_time_.sim_time,
                                                     thrust_time_.valid_until});
  }
  // `s` has passed the reader's checks, its sea's ranges among them (sea_problem()). Thruster
  // health comes with it, so that a step takes the health of its own disturbance sample (in
  // lockstep the same in every run). Returns true if the health changed.
  bool set_disturbance(const msg::Disturbance& s) {
    const SeaState sea = sea_from_msg(s);
    std::lock_guard<std::mutex> lock(mutex_);
    for (int i = 0; i < 3; ++i) current_[i] = s.current_ned()[i];
    for (int i = 0; i < kDof; ++i) wrench_[i] = s.wrench_body()[i];
    disturbance_time_ = {true, s.sim_time(), s.valid_until()};
    // The generator's waves, rebuilt only when its sea changes (a command, a schedule).
    if (sea != sea_) {
      sea_ = sea;
      waves_ = sea.calm() ? nullptr : std::make_shared<const WaveField>(sea);
    }
    // Empty (a disturbance writer of the user's own): every thruster healthy.
    const auto& health = s.thruster_efficiency();
    bool changed = false;
    for (int i = 0; i < efficiency_.size(); ++i) {
      const double e = health.empty() ? 1.0 : health[i];
      changed = changed || efficiency_[i] != e;
      efficiency_[i] = e;
    }
    return changed;
  }

  void set_recorder(const msg::RecorderProgress& s) {
    std::lock_guard<std::mutex> lock(mutex_);
    recorders_.update(s.recorder_id(), s.sim_time(), s.ready(), s.finished());
  }
  // Lockstep: what the recorders hold the step at t for ("" if nothing).
  std::string recorder_wait(double t) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return recorders_.waiting_for(t);
  }

  bool has_thrust() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return thrust_time_.present;
  }
  bool has_disturbance() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return disturbance_time_.present;
  }

  // Copies the latest inputs into `inputs`; `scale` is the thrust command's allocation scale,
  // `answer` what that command answered.
  void read(PlantInputs& inputs, double& scale, ThrustAnswer& answer) const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (thrust_time_.present) {
      inputs.thrust_command = thrust_;
      scale = scale_;
      answer = {true, thrust_state_seq_, thrust_time_.sim_time, thrust_time_.valid_until};
    }
    inputs.thruster_efficiency = efficiency_;
    if (disturbance_time_.present) {
      inputs.current_ned = current_;
      inputs.external_wrench_body = wrench_;
      inputs.waves = waves_;
    }
  }

  // Lockstep: nullptr when both inputs are good for sim time t and the recorders let the
  // plant go on, else the topic it waits for.
  const char* missing_for(double t) const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!ready(thrust_time_, t)) return topics::kThrustCommand;
    if (!ready(disturbance_time_, t)) return topics::kDisturbance;
    if (!recorders_.allows(t)) return topics::kRecorderProgress;
    return nullptr;
  }

 private:
  // Good for t: it answers the state at t, or it answered an earlier one and is still valid.
  static bool ready(const HeldInput& in, double t) {
    constexpr double kEps = 1e-9;
    return in.present && (std::abs(in.sim_time - t) < kEps || in.valid_until > t + kEps);
  }

  mutable std::mutex mutex_;
  ThrustVector thrust_;      // [N] per thruster: the command held
  ThrustVector efficiency_;  // per thruster: 1 healthy, 0 failed
  double scale_ = 1.0;
  Vector3d current_ = Vector3d::Zero();
  Vector6d wrench_ = Vector6d::Zero();
  SeaState sea_;                            // the sea of the latest disturbance sample
  std::shared_ptr<const WaveField> waves_;  // its waves; null: calm
  HeldInput thrust_time_;
  std::uint64_t thrust_state_seq_ = 0;
  HeldInput disturbance_time_;
  RecorderGate recorders_;
};

// Lockstep: steps the plant on the DDS thread that delivers the last missing input, so that a
// tick costs no extra thread wake-up. The main thread only watches for stalls.
class LockstepStepper {
 public:
  // `step_and_publish` integrates one state period and publishes the new state;
  // `publish` publishes the current state again; `time` is the plant's sim time.
  LockstepStepper(const PlantInbox& inbox, std::function<void()> step_and_publish,
                  std::function<void()> publish, std::function<double()> time)
      : inbox_(inbox),
        step_and_publish_(std::move(step_and_publish)),
        publish_(std::move(publish)),
        time_(std::move(time)) {}

  void start() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      started_ = true;
      owner_ = std::this_thread::get_id();
      stepping_thread_ = std::this_thread::get_id();
      publish_();  // the state at t = 0
      advance_while_ready();
    }
    drain();
  }
  // An input arrived. It never waits for mutex_: in a container (rov_sim) the loop's answers
  // arrive inside a write() (intra-process delivery runs the readers' callbacks on the writer's
  // thread), either the plant's own write of the state, whose step loop on this thread takes the
  // input when write() returns (stepping here would recurse once per tick), or another
  // component's write while the plant's thread holds mutex_ and waits for that component (the
  // monitor's progress lock: waiting here would deadlock). A poke that finds mutex_ held leaves
  // `pending_` for the holder, which drains it when it lets go, so no input is missed.
  void poke() {
    if (stepping_thread_.load() == std::this_thread::get_id()) return;
    pending_ = true;
    drain();
  }
  void stop() {
    std::lock_guard<std::mutex> lock(mutex_);
    started_ = false;
  }
  // A recorder's progress report let the plant go on: the plant's own thread steps (see
  // steps_at()), not the recorder's, which would record nothing while it ran the loop; in a
  // container that made the loop and the record take turns on one thread instead of two.
  void wake() {
    {
      std::lock_guard<std::mutex> lock(wake_mutex_);
      woken_ = true;
    }
    woken_cv_.notify_one();
  }
  // The plant's own thread: sleeps until `deadline` or a wake(), steps on after a wake(), then
  // says how many steps the plant has taken. (Nothing wakes it at each step: that wake-up cost
  // the loop a thread switch per tick.)
  std::uint64_t steps_at(Clock::time_point deadline) {
    bool woken = false;
    {
      std::unique_lock<std::mutex> lock(wake_mutex_);
      woken_cv_.wait_until(lock, deadline, [this] { return woken_; });
      woken = woken_;
      woken_ = false;
    }
    if (woken) {
      pending_ = true;
      drain();
    }
    return steps_.load();
  }
  // What the plant is waiting for, at which sim time.
  const char* missing(double& t) {
    const char* what = nullptr;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      t = time_();
      what = inbox_.missing_for(t);
    }
    drain();  // a poke may have found mutex_ held here
    return what;
  }
  // Publishes the current state again: its answer may have been lost at start-up.
  // In a container the answer arrives inside publish_(): step on if it did.
  void ask_again() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stepping_thread_ = std::this_thread::get_id();
      publish_();
      advance_while_ready();
    }
    drain();
  }

 private:
  // Steps while pokes are pending and mutex_ is free; called with mutex_ not held.
  void drain() {
    while (pending_.exchange(false)) {
      std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
      if (!lock.owns_lock()) {
        pending_ = true;  // its holder drains it after letting go
        return;
      }
      if (started_ && !advance_while_ready()) {
        pending_ = true;  // the plant's own thread takes over (it looks within 0.1 s)
        return;
      }
    }
  }

  // Holds mutex_; marks this thread as the stepping one until it returns (see poke()).
  // Another component's thread steps at most kForeignSteps: once the last recorder has
  // finished nothing holds the loop, and a monitor whose final progress report set the plant
  // going would run it until the container stopped, which waits for that monitor to return.
  // Returns false when it stopped for that reason, with the inputs still ready.
  bool advance_while_ready() {
    stepping_thread_ = std::this_thread::get_id();
    const bool foreign = std::this_thread::get_id() != owner_;
    std::uint64_t budget = kForeignSteps;
    bool handed_over = false;
    while (inbox_.missing_for(time_()) == nullptr) {
      if (foreign && budget-- == 0) {
        handed_over = true;
        break;
      }
      step_and_publish_();
      ++steps_;
    }
    stepping_thread_ = std::thread::id();
    return !handed_over;
  }

  // Far more than a recorder's lead lets pass between two of its reports (lockstep.recorder_lead_s
  // · state_hz = 200 steps), so only an open-ended run is handed back.
  static constexpr std::uint64_t kForeignSteps = 2000;

  const PlantInbox& inbox_;
  std::function<void()> step_and_publish_;
  std::function<void()> publish_;
  std::function<double()> time_;
  std::mutex mutex_;
  bool started_ = false;
  std::atomic<std::uint64_t> steps_{0};
  std::atomic<std::thread::id> stepping_thread_{};  // the thread inside advance_while_ready()
  std::thread::id owner_;                           // the plant's own thread (start())
  std::atomic<bool> pending_{false};                // a poke not yet acted on
  std::mutex wake_mutex_;
  std::condition_variable woken_cv_;
  bool woken_ = false;  // wake() called, the plant's own thread not yet up
};

// ---- Thrust failsafe (real time) ----------------------------------------------------------
// Once a thrust command has arrived, the plant applies zero thrust (VehicleState.thrust_failsafe)
// while no thrust command has arrived for timeout_s of wall time (steady clock), or the one held
// is stale in sim time: its valid_until more than timeout_s behind the plant's clock (real time
// honours valid_until; in lockstep the plant waits for its inputs instead, and this is off).
// Each change is logged once.
class ThrustFailsafe {
 public:
  explicit ThrustFailsafe(double timeout_s) : watchdog_(timeout_s) {}

  // DDS thread: a thrust command arrived.
  void arrived() { last_arrival_ns_ = Clock::now().time_since_epoch().count(); }

  // The step at sim time t is about to apply `held`: true if it must apply zero thrust instead.
  bool zero_thrust(double t, const ThrustAnswer& held) {
    const double now = seconds_of(Clock::now().time_since_epoch().count());
    const std::int64_t arrival = last_arrival_ns_;
    if (arrival != 0) watchdog_.feed(seconds_of(arrival));
    watchdog_.check(now);
    const bool expired = held.present && t > held.valid_until + watchdog_.timeout_s();
    const bool active = watchdog_.tripped() || expired;
    if (active && !active_) {
      ++trips_;
      if (watchdog_.tripped()) {
        log_line("t = %.3f s: failsafe: no %s for %.3f s (timeout %g s): zero thrust", t,
                 topics::kThrustCommand, watchdog_.age(now), watchdog_.timeout_s());
      } else {
        log_line(
            "t = %.3f s: failsafe: the %s held expired at t = %.3f s (valid_until + timeout "
            "%g s): zero thrust",
            t, topics::kThrustCommand, held.valid_until, watchdog_.timeout_s());
      }
    } else if (!active && active_) {
      log_line("t = %.3f s: failsafe cleared: %s is back", t, topics::kThrustCommand);
    }
    active_ = active;
    return active_;
  }
  bool active() const { return active_; }
  int trips() const { return trips_; }
  double timeout_s() const { return watchdog_.timeout_s(); }

 private:
  static double seconds_of(std::int64_t ticks) {
    return std::chrono::duration<double>(Clock::duration(ticks)).count();
  }
  InputWatchdog watchdog_;
  std::atomic<std::int64_t> last_arrival_ns_{0};  // Clock ticks; 0: none yet
  bool active_ = false;
  int trips_ = 0;
};
// ---- end of the thrust failsafe ------------------------------------------------------------

// What the last step applied, for the state that closes it.
struct StepAnswer {
  std::int64_t thrust_state_seq = -1;  // VehicleState.thrust_state_seq
  bool on_time = false;
};

void fill_state(const PlantSimulator& plant, bool running, bool lockstep, double scale,
                const StepAnswer& answer, msg::VehicleState& out) {
  const Vector6d eta = plant.eta();
  for (int i = 0; i < kDof; ++i) {
    out.eta()[i] = eta[i];
    out.nu()[i] = plant.nu()[i];
    out.nu_dot()[i] = plant.nu_dot()[i];
  }
  out.thrust().resize(plant.thruster_count());
  for (int i = 0; i < plant.thruster_count(); ++i) out.thrust()[i] = plant.thrust()[i];
  out.thrust_clamped_steps(plant.clamped_steps());
  out.sim_time(plant.time());
  out.command_scale(scale);
  out.running(running);
  out.lockstep(lockstep);
  out.thrust_state_seq(answer.thrust_state_seq);
  out.thrust_on_time(running && answer.on_time);
}

void fill_contact(const PlantSimulator& plant, std::uint64_t state_seq, msg::SeabedContact& out) {
  const SeabedContactReport r = plant.seabed_report();
  out.sim_time(plant.time());
  out.state_seq(state_seq);
  out.on_bottom(r.points_in_contact > 0);
  out.points_in_contact(static_cast<std::uint32_t>(r.points_in_contact));
  out.normal_force_n(r.normal_force_n);
  for (int i = 0; i < 3; ++i) out.force_ned()[i] = r.force_ned[i];
  for (int i = 0; i < kDof; ++i) out.wrench_body()[i] = r.wrench_body[i];
  out.max_penetration_m(r.max_penetration_m);
  out.lowest_clearance_m(r.lowest_clearance_m);
  out.seabed_depth_m(r.seabed_depth_m);
  out.altitude_m(r.altitude_m);
}

// The cable at the plant's state now (its ends where the vehicle and the top are).
void fill_tether(const PlantSimulator& plant, std::uint64_t state_seq, msg::Tether& out) {
  const TetherModel& tether = *plant.tether();
  const TetherModel::Measurement m = tether.measure(plant.tether_ends());
  out.sim_time(plant.time());
  out.state_seq(state_seq);
  out.segments(static_cast<std::uint32_t>(tether.params().segments));
  out.length_m(tether.params().length_m);
  out.top_tension_n(m.top_tension_n);
  out.vehicle_tension_n(m.bottom_tension_n);
  out.max_tension_n(m.max_tension_n);
  out.breaking_strength_n(tether.params().breaking_strength_n);
  out.over_breaking_strength(m.max_tension_n > tether.params().breaking_strength_n);
  for (int i = 0; i < 3; ++i) out.vehicle_force_ned()[i] = m.vehicle_force[i];
  std::vector<double>& nodes = out.node_position_ned();
  nodes.resize(3 * static_cast<std::size_t>(tether.node_count()));  // reserved: no allocation
  for (int i = 0; i < tether.node_count(); ++i) {
    for (int k = 0; k < 3; ++k)
      nodes[3 * static_cast<std::size_t>(i) + k] = tether.positions()[i][k];
  }
}
static_assert(TetherParams::kMaxSegments + 1 == kMaxTetherNodes,
              "idl/Tether.idl's node_position_ned bound holds the longest cable's nodes");

// When rovsim/tether is due: each time the sim time passes a multiple of 1 / publish_hz.
class TetherSchedule {
 public:
  TetherSchedule(double publish_hz, double start_time)
      : hz_(publish_hz), last_(period_index(start_time)) {}
  bool due(double t) {
    const long long k = period_index(t);
    if (k <= last_) return false;
    last_ = k;
    return true;
  }

 private:
  long long period_index(double t) const {
    return static_cast<long long>(std::floor(t * hz_ + 1e-6));  // sim times are sums of steps
  }
  double hz_;
  long long last_;
};

bool fresh_start = false;  // --fresh

// The checkpoint a restarted plant continues from, if there is one to continue: it exists, is
// of this domain and vehicle, and is recent. Logs what it decides. A damaged file is a
// ConfigError (exit 2): the user decides, with --fresh, that the run it held is lost.
std::optional<PlantCheckpoint> resumable_checkpoint(const std::string& path, const DdsSettings& dds,
                                                    double resume_within_s, bool fresh) {
  if (fresh) {
    std::error_code ignored;
    if (std::filesystem::remove(path, ignored)) log_line("--fresh: removed %s", path.c_str());
    return std::nullopt;
  }
  std::optional<PlantCheckpoint> c;
  try {
    c = read_plant_checkpoint(path);
  } catch (const std::runtime_error& e) {
    throw ConfigError(std::string(e.what()) + " (start with --fresh to begin a new run)");
  }
  if (!c) return std::nullopt;
  std::error_code error;
  const auto written = std::filesystem::last_write_time(path, error);
  const double age =
      error ? 1e9
            : std::chrono::duration<double>(std::filesystem::file_time_type::clock::now() - written)
                  .count();
  if (c->domain_id != dds.domain_id || c->vehicle_id != dds.vehicle_id) {
    log_line("%s is of domain %d, vehicle %u: not resumed, a new run starts", path.c_str(),
             c->domain_id, c->vehicle_id);
    return std::nullopt;
  }
  if (age > resume_within_s) {
    log_line("%s is %.0f s old (restart.resume_within_s %.0f s): not resumed, a new run starts",
             path.c_str(), age, resume_within_s);
    return std::nullopt;
  }
  const Vector3d p = c->state.position;
  log_line(
      "resuming the run that %s left %.1f s ago (it did not stop cleanly): t = %.3f s, "
      "x %.3f y %.3f z %.3f m, state seq %llu; --fresh starts a new run instead",
      path.c_str(), age, c->state.time, p[0], p[1], p[2],
      static_cast<unsigned long long>(c->state_seq));
  return c;
}

// Logs the tether's tension past its breaking strength (once per excursion) and, at the end,
// the largest tension of the run.
class TetherWatch {
 public:
  explicit TetherWatch(double breaking_strength_n) : breaking_(breaking_strength_n) {}
  void check(const PlantSimulator& plant) {
    const TetherModel::Measurement m = plant.tether()->measure(plant.tether_ends());
    if (m.max_tension_n > largest_) {
      largest_ = m.max_tension_n;
      largest_time_ = plant.time();
    }
    last_ = m;
    const bool over = m.max_tension_n > breaking_;
    if (over && !over_) {
      ++excursions_;
      log_line(
          "t = %.3f s: tether tension %.1f N is past its breaking strength %.0f N (top %.1f "
          "N, vehicle %.1f N)",
          plant.time(), m.max_tension_n, breaking_, m.top_tension_n, m.bottom_tension_n);
    }
    over_ = over;
  }
  void report() const {
    log_line(
        "tether: largest tension %.2f N at t = %.3f s (breaking strength %.0f N, exceeded %d "
        "times); last: top %.2f N, vehicle %.2f N",
        largest_, largest_time_, breaking_, excursions_, last_.top_tension_n,
        last_.bottom_tension_n);
  }

 private:
  double breaking_;
  double largest_ = 0.0, largest_time_ = 0.0;
  bool over_ = false;
  int excursions_ = 0;
  TetherModel::Measurement last_;
};

int run(NodeContext& node) {
  const PlantConfig config = PlantConfig::from_config(node.config);
  const ConfigNode lockstep_keys = node.config.section("lockstep");
  const double resend_s = lockstep_keys.get_positive("resend_s", 0.5);
  const double stall_report_s = lockstep_keys.get_positive("stall_report_s", 5.0);
  const int recorders = lockstep_keys.get("recorders", 1);
  if (recorders < 0) lockstep_keys.fail("recorders", "must be >= 0");
  const double recorder_lead_s = lockstep_keys.get_positive("recorder_lead_s", 1.0);
  if (recorder_lead_s * config.state_hz >= kWriterHistoryDepth) {
    lockstep_keys.fail("recorder_lead_s", "must be below " + std::to_string(kWriterHistoryDepth) +
                                              " state periods (the writers' history)");
  }
  const ConfigNode restart_keys = node.config.section("restart");
  std::string checkpoint_path = restart_keys.get("checkpoint_file", std::string());
  checkpoint_path = checkpoint_path.empty()
                        ? default_plant_checkpoint_path(node.dds.domain_id, node.dds.vehicle_id)
                        : restart_keys.resolve_path("checkpoint_file", "");
  const double checkpoint_every_s = restart_keys.get_positive("checkpoint_every_s", 0.02);
  const double resume_within_s = restart_keys.get_positive("resume_within_s", 60.0);
  ThrustFailsafe thrust_failsafe(
      node.config.section("failsafe").get_in_range("timeout_s", 0.2, 0.001, 60.0));
  node.config.reject_unknown_keys();
  const bool lockstep = node.clock == ClockMode::kLockstep;

  PlantSimulator plant(VehicleModel(config.vehicle), config.layout, config.thruster_dynamics,
                       config.initial);
  if (config.seabed) {
    plant.set_seabed_contact(
        SeabedContact(config.seabed->seabed, config.seabed->contact, config.contact_points));
    log_line("seabed: %s (%s, depth %.2f to %.2f m), %zu contact points",
             config.seabed_file.c_str(), config.seabed->seabed.is_flat() ? "flat" : "grid",
             config.seabed->seabed.min_depth(), config.seabed->seabed.max_depth(),
             config.contact_points.size());
  }
  if (config.tether_enabled) {
    // Laid straight and at rest from the top to the vehicle; a resumed run's nodes below.
    plant.attach_tether(config.tether, config.tether_attachment, config.water.density_kg_m3,
                        config.water.gravity_m_s2,
                        config.seabed ? &config.seabed->seabed : nullptr);
  }
  const std::optional<PlantCheckpoint> resumed =
      resumable_checkpoint(checkpoint_path, node.dds, resume_within_s, fresh_start);
  if (resumed) {
    plant.restore(resumed->state);
    if (plant.tether()) {
      log_line(plant.tether_restored()
                   ? "tether: its %d nodes resumed from the checkpoint"
                   : "tether: the checkpoint has no nodes of this %d-node cable: laid straight "
                     "and at rest again",
               plant.tether()->node_count());
    }
  }
  TetherWatch tether_watch(config.tether.breaking_strength_n);
  PlantCheckpointKeeper checkpoint(checkpoint_path, checkpoint_every_s);
  DdsParticipant participant(node.dds, node.name);
  TopicWriter<msg::VehicleStatePubSubType> state_writer(participant, topics::kState,
                                                        TopicQos::kLoop);
  std::optional<TopicWriter<msg::SeabedContactPubSubType>> contact_writer;
  if (config.seabed) contact_writer.emplace(participant, topics::kSeabedContact, TopicQos::kLoop);
  msg::SeabedContact contact;
  std::optional<TopicWriter<msg::TetherPubSubType>> tether_writer;
  if (config.tether_enabled) tether_writer.emplace(participant, topics::kTether, TopicQos::kLoop);
  msg::Tether tether_sample;
  tether_sample.node_position_ned().reserve(3 * kMaxTetherNodes);
  TetherSchedule tether_schedule(config.tether_publish_hz, plant.time());
  std::string outside_seabed;  // the first pose beyond a seabed grid with outside: error
  const int thrusters = config.layout.count();
  // Real time: only a container's own recorders are waited for, and only at t = 0
  // (NodeContext::container_recorders); nothing past it consults the gate.
  const int start_recorders = lockstep ? recorders : node.container_recorders;
  PlantInbox inbox(RecorderGate(start_recorders, recorder_lead_s), thrusters);
  const int steps = config.steps_per_state();
  const double dt = 1.0 / config.physics_hz;
  msg::VehicleState state;
  PlantInputs inputs;
  double scale = resumed ? resumed->command_scale : 1.0;
  ThrustAnswer thrust_answer;
  StepAnswer step_answer;
  LoopTimeliness timeliness;
  // Writes `state` (filled); a running state is remembered for the commands that answer it.
  auto write_state = [&] {
    state_writer.write(state);
    if (!state.running()) return;
    timeliness.published(state.seq(), state.sim_time());
    const double now = std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
    if (!checkpoint.due(now)) return;  // the snapshot (the tether's nodes too) only when due
    PlantCheckpoint c{node.dds.domain_id, node.dds.vehicle_id, state.seq(), scale,
                      plant.snapshot()};
    checkpoint.maybe_write(c, now);
  };
  // The contact and the tether go out before the state of the same pose, so that a recorder
  // has them when it sees the state.
  auto publish = [&](bool running) {
    if (plant.tether() && running) tether_watch.check(plant);
    fill_state(plant, running, lockstep, scale, step_answer, state);
    state.thrust_failsafe(thrust_failsafe.active());
    if (tether_writer && running && tether_schedule.due(plant.time())) {
      fill_tether(plant, state_writer.next_sequence(), tether_sample);
      tether_writer->write(tether_sample);
    }
    if (contact_writer && running) {
      fill_contact(plant, state_writer.next_sequence(), contact);
      contact_writer->write(contact);
      const Vector3d p = plant.position();
      if (outside_seabed.empty()) {
        outside_seabed = config.seabed->seabed.outside_error(p.x(), p.y());
        if (!outside_seabed.empty()) {
          log_line("t = %.3f s: %s (%s: outside: error): stopping", plant.time(),
                   outside_seabed.c_str(), config.seabed_file.c_str());
          node.shutdown.request();
        }
      }
    }
    write_state();
  };
  auto advance = [&] {
    inbox.read(inputs, scale, thrust_answer);
    // Every state at t = 0 is the same one (the plant holds it until the loop answers), so an
    // answer to any of them answers the run's first state, seq 0. Otherwise the first step's
    // thrust_state_seq depended on which handshake answer happened to be held (0 or -1, and
    // two lockstep records differed in that one field).
    if (plant.time() == 0.0 && thrust_answer.present && thrust_answer.sim_time == 0.0) {
      thrust_answer.state_seq = 0;
    }
    if (!lockstep && thrust_failsafe.zero_thrust(plant.time(), thrust_answer)) {
      inputs.thrust_command = ThrustVector::Zero(thrusters);  // the thrust failsafe
    }
    step_answer.thrust_state_seq = timeliness.answers_run_state(thrust_answer)
                                       ? static_cast<std::int64_t>(thrust_answer.state_seq)
                                       : -1;
    step_answer.on_time = timeliness.step(plant.time(), thrust_answer);
    for (int k = 0; k < steps; ++k) plant.step(inputs, dt);
  };
  LockstepStepper stepper(
      inbox,
      [&] {
        advance();
        publish(true);
      },
      write_state, [&] { return plant.time(); });
  // Real time: one state period per tick; a tick waits for the thrust answering its state.
  PeriodicLoop loop(config.state_hz, node.shutdown, node.timer);
  // Declared after everything their callbacks use, so they are destroyed first.
  TopicReader<msg::ThrusterCommandPubSubType> thrust_reader(
      participant, topics::kThrustCommand, TopicQos::kLoop,
      [&](const msg::ThrusterCommand& s) {
        thrust_failsafe.arrived();
        inbox.set_thrust(s);
        if (lockstep) {
          stepper.poke();
        } else {
          loop.input_arrived();
        }
      },
      [forward = config.thrust_reject_forward(), reverse = config.thrust_reject_reverse()](
          const msg::ThrusterCommand& s) { return beyond_bounds(s, forward, reverse); },
      thrust_failsafe.timeout_s());
  TopicReader<msg::DisturbancePubSubType> disturbance_reader(
      participant, topics::kDisturbance, TopicQos::kLoop,
      [&](const msg::Disturbance& s) {
        if (inbox.set_disturbance(s)) {
          std::string text;
          for (const double e : s.thruster_efficiency()) {
            char number[32];
            std::snprintf(number, sizeof(number), " %g", e);
            text += number;
          }
          log_line("t = %.3f s: thruster efficiency now%s", s.sim_time(),
                   text.empty() ? " 1 (all)" : text.c_str());
        }
        if (lockstep) stepper.poke();
      },
      [bounds = config.disturbance_bounds, thrusters](const msg::Disturbance& s) -> const char* {
        if (const char* why = beyond_bounds(s, bounds)) return why;
        if (const char* why = thruster_count_mismatch(s, thrusters)) return why;
        if (!sea_from_msg(s).invalid_reason().empty()) return "the sea's numbers are out of range";
        return nullptr;
      });
  TopicReader<msg::RecorderProgressPubSubType> recorder_reader(
      participant, topics::kRecorderProgress, TopicQos::kLatched,
      [&](const msg::RecorderProgress& s) {
        inbox.set_recorder(s);
        if (lockstep) stepper.wake();
      });
  if (config.tether_enabled) {
    const TetherParams& t = config.tether;
    log_line(
        "tether: %g m in %d segments, d %g m, %g kg/m, %g N/m in water, EA %g N, breaking "
        "%g N; stiffest rate %.0f 1/s x step %.2f",
        t.length_m, t.segments, t.diameter_m, t.mass_per_m_kg, t.weight_in_water_n_per_m,
        t.axial_stiffness_n, t.breaking_strength_n, plant.tether()->stiffest_rate(),
        plant.tether()->stiffest_rate() / config.physics_hz);
  }
  log_line("vehicle file %s: %s, %d thrusters", config.vehicle_file.c_str(),
           config.vehicle_name.c_str(), thrusters);
  int dynamic = 0;
  for (const ThrusterDynamicsParams& p : config.thruster_dynamics) dynamic += p.ideal() ? 0 : 1;
  if (dynamic == 0) {
    log_line("thruster dynamics: none (every thruster delivers its command at once)");
  } else {
    const ThrusterDynamicsParams& p = config.thruster_dynamics.front();
    log_line(
        "thruster dynamics on %d of %d thrusters (the first: lag %g s, slew %g N/s (0 = none), "
        "dead band %g N, %s forward and %s reverse curve)",
        dynamic, thrusters, p.time_constant_s, p.slew_rate_n_s, p.dead_band_n,
        p.forward.identity() ? "identity" : "tabled", p.reverse.identity() ? "identity" : "tabled");
  }
  log_line("domain %d, vehicle %u: physics %.0f Hz, state %.0f Hz, %s clock", node.dds.domain_id,
           node.dds.vehicle_id, config.physics_hz, config.state_hz, to_string(node.clock));
  log_line(
      "limits: thrust clamped to the thrusters' limits, dropped beyond %g x; disturbance dropped "
      "beyond %g m/s, %g N, %g N m",
      config.thrust_reject_factor, config.disturbance_bounds.current_m_s,
      config.disturbance_bounds.force_n, config.disturbance_bounds.moment_n_m);

  // Hold t = 0 on the wall clock until the loop answers.
  const auto start = Clock::now();
  auto next_wait_message = start;
  std::string last_wait_reason;
  bool running = false;
  PeriodicLoop hold(config.state_hz, node.shutdown, node.timer);
  hold.run([&] {
    const bool have_thrust = inbox.has_thrust(), have_disturbance = inbox.has_disturbance();
    const std::string recorder_wait = inbox.recorder_wait(0.0);
    const double waited = std::chrono::duration<double>(Clock::now() - start).count();
    if (have_thrust && have_disturbance && recorder_wait.empty()) {
      log_line("inputs%s arrived after %.1f s: sim time starts",
               start_recorders > 0 ? " and recorders" : "", waited);
      running = true;
      return false;
    }
    if (waited >= config.start_wait_s) {
      // In lockstep the first step still waits for whatever is missing, with stall reports.
      log_line("no %s after %.0f s: starting without it",
               !have_thrust        ? topics::kThrustCommand
               : !have_disturbance ? topics::kDisturbance
                                   : topics::kRecorderProgress,
               waited);
      running = true;
      return false;
    }
    char why[200];
    if (!have_thrust || !have_disturbance) {
      std::snprintf(why, sizeof(why), "waiting for %s%s%s",
                    have_thrust ? "" : topics::kThrustCommand,
                    !have_thrust && !have_disturbance ? " and " : "",
                    have_disturbance ? "" : topics::kDisturbance);
    } else {
      std::snprintf(why, sizeof(why), "%s on %s (%s)", recorder_wait.c_str(),
                    topics::kRecorderProgress,
                    lockstep ? "start rov_monitor, or set lockstep.recorders: 0"
                             : "the container's monitor of this vehicle");
    }
    // Every 5 s, and at once when the reason changes.
    if (Clock::now() >= next_wait_message || why != last_wait_reason) {
      log_line("holding t = 0: %s", why);
      last_wait_reason = why;
      next_wait_message = Clock::now() + std::chrono::seconds(5);
    }
    publish(false);
    return true;
  });
  if (!running) {  // stopped while holding: a resumed run stays resumable
    if (!resumed) checkpoint.remove();
    return 0;
  }

  if (resumed) {
    state_writer.continue_sequence(resumed->state_seq + 1);
  } else {
    state_writer.restart_sequence();
  }
  timeliness.restart();
  const auto run_start = Clock::now();
  const double cpu_start = process_cpu_seconds();
  std::uint64_t stalls = 0;
  std::string summary;
  if (!lockstep) {
    // The first tick publishes the state at t = 0; each later one integrates the period since
    // the last state with what answered it, and publishes the state at its end. A tick that
    // does not find the answer to the state that opened the step waits for it, at most until
    // one state period after that state went out: a tick of the plant's own that ran late
    // (the next one then follows at once, on the absolute schedule) does not cut the loop's
    // time short. Never more than half a period past the tick's start, so that the next tick
    // still comes on its absolute deadline: sim time keeps to the wall clock.
    // (In a container the wait holds no thread: the shared timer runs the others meanwhile.)
    const Clock::duration state_period = seconds(1.0 / config.state_hz);
    Clock::time_point last_published;
    bool first = true;
    loop.run(
        [&] {
          if (!first) advance();
          first = false;
          publish(true);
          last_published = Clock::now();
          return true;
        },
        [&] {
          return first || inbox.thrust_satisfies([&](const ThrustAnswer& a) {
            return timeliness.on_time(plant.time(), a);
          });
        },
        [&] {
          return first ? Clock::time_point::min()
                       : std::min(last_published + state_period, Clock::now() + state_period / 2);
        });
    summary = loop.stats().describe();
  } else {
    fill_state(plant, true, lockstep, scale, step_answer, state);
    stepper.start();
    std::uint64_t seen = 0;
    while (!node.shutdown.requested()) {
      const auto wait_start = Clock::now();
      auto next_resend = wait_start + seconds(resend_s);
      auto next_report = wait_start + seconds(stall_report_s);
      std::uint64_t now_steps;
      // Look a few times a second, to notice Ctrl-C; act only when the plant stops stepping.
      while ((now_steps = stepper.steps_at(Clock::now() + seconds(0.1))) == seen &&
             !node.shutdown.requested()) {
        const auto now = Clock::now();
        double t = 0.0;
        const char* missing = stepper.missing(t);
        if (missing == nullptr) continue;
        // The resend clock counts time spent waiting for the loop, not for a recorder.
        if (missing == topics::kRecorderProgress) next_resend = now + seconds(resend_s);
        if (now >= next_report) {
          ++stalls;
          if (missing == topics::kRecorderProgress) {
            log_line(
                "stalled at t = %.3f s: waiting for %s on %s after %.0f s (a recorder that "
                "stopped without finishing?)",
                t, inbox.recorder_wait(t).c_str(), missing,
                std::chrono::duration<double>(now - wait_start).count());
          } else {
            log_line(
                "stalled at t = %.3f s: no %s for this step after %.0f s (is every process of "
                "the loop running, all with clock: lockstep?)",
                t, missing, std::chrono::duration<double>(now - wait_start).count());
          }
          next_report += seconds(stall_report_s);
        }
        // A recorder needs no resend (it has the state); a repeat would be recorded twice.
        if (now >= next_resend && missing != topics::kRecorderProgress) {
          stepper.ask_again();  // the same state: the same answers are expected
          next_resend += seconds(resend_s);
        }
      }
      seen = now_steps;
    }
    stepper.stop();
    const double wall = std::chrono::duration<double>(Clock::now() - run_start).count();
    char text[200];
    std::snprintf(text, sizeof(text),
                  "lockstep: %.3f s of sim time in %.3f s of wall time (%.1fx real time), "
                  "cpu %.2f s, %llu stall reports",
                  plant.time(), wall, wall > 0 ? plant.time() / wall : 0.0,
                  process_cpu_seconds() - cpu_start, static_cast<unsigned long long>(stalls));
    summary = text;
  }

  log_line(
      "stopped at t = %.3f s: %s; %llu of %llu steps (%.2f %%) applied the thrust answering the "
      "state that opened them; dropped samples: thrust_cmd %llu, disturbance %llu",
      plant.time(), summary.c_str(), static_cast<unsigned long long>(timeliness.on_time()),
      static_cast<unsigned long long>(timeliness.steps()), 100.0 * timeliness.fraction(),
      static_cast<unsigned long long>(thrust_reader.rejected()),
      static_cast<unsigned long long>(disturbance_reader.rejected()));
  checkpoint.remove();  // a clean stop: the next start is a new run
  if (contact_writer) {
    log_line("seabed contact: %llu samples published",
             static_cast<unsigned long long>(contact_writer->written()));
  }
  if (!outside_seabed.empty()) return 1;
  log_line(
      "thrust failsafe: %d trips; dropped samples of a second writer: thrust_cmd %llu, "
      "disturbance %llu; of other vehicles: thrust_cmd %llu, disturbance %llu",
      thrust_failsafe.trips(), static_cast<unsigned long long>(thrust_reader.foreign_writer()),
      static_cast<unsigned long long>(disturbance_reader.foreign_writer()),
      static_cast<unsigned long long>(thrust_reader.other_vehicle()),
      static_cast<unsigned long long>(disturbance_reader.other_vehicle()));
  log_line(
      "thrust clamped to the thrusters' limits in %llu of %llu steps; non-finite thrust in %llu",
      static_cast<unsigned long long>(plant.clamped_steps()),
      static_cast<unsigned long long>(plant.steps()),
      static_cast<unsigned long long>(plant.non_finite_steps()));
  if (plant.tether()) {
    tether_watch.report();
    log_line("tether: %llu samples published on %s (%g Hz of sim time)",
             static_cast<unsigned long long>(tether_writer->written()), topics::kTether,
             config.tether_publish_hz);
  }
  return 0;
}

}  // namespace

NodeSpec plant_node() {
  return {"rov_plant",
          "the vehicle's 6-DOF dynamics (Fossen), owner of sim time",
          [](CLI::App& app) {
            app.add_flag("--fresh", fresh_start,
                         "start a new run at t = 0 even if a killed run left a checkpoint");
          },
          run,
          {topics::kState, topics::kSeabedContact, topics::kTether}};
}

}  // namespace rovsim
