// rov_allocator as a component; its contract (topics, keys, clock modes) is in allocator_node.h.
#include "allocator/allocator_node.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "allocator/thruster_allocator.h"
#include "common/command_queue.h"
#include "common/input_watchdog.h"
#include "common/log.h"
#include "common/periodic_loop.h"
#include "common/topic_endpoints.h"
#include "vehicle/vehicle_file.h"

namespace rovsim {
namespace {

struct WrenchInput {
  Vector6d tau = Vector6d::Zero();
  double sim_time = 0.0;
  double valid_until = 0.0;
  std::uint64_t seq = 0;
  std::uint64_t state_seq = 0;  // the state the wrench answered
};

WrenchInput from_msg(const msg::WrenchCommand& s) {
  WrenchInput in;
  for (int i = 0; i < kDof; ++i) in.tau[i] = s.tau()[i];
  in.sim_time = s.sim_time();
  in.valid_until = s.valid_until();
  in.seq = s.seq();
  in.state_seq = s.state_seq();
  return in;
}

// The allocation and its writer: one thrust command per wrench command.
class AllocatorNode {
 public:
  // `curves`: one per thruster, whose inverse maps each allocated thrust to the command that
  // gives it (invert_thruster_curves); empty: the thrust is the command.
  AllocatorNode(const ThrusterLayout& layout, std::vector<ThrusterDynamics> curves,
                DdsParticipant& participant, bool lockstep)
      : allocator_(layout),
        curves_(std::move(curves)),
        thrusters_(layout.count()),
        lockstep_(lockstep),
        writer_(participant, topics::kThrustCommand, TopicQos::kLoop) {
    // Sized once: every command has the vehicle's count (nothing allocates per command).
    command_.thrust().assign(thrusters_, 0.0);
    command_.saturated().assign(thrusters_, false);
  }

  // DDS thread: thruster health arrived, stamped with the sim time t_h of the disturbance sample
  // that carries it; it is taken up by the first allocation for a wrench with sim time > t_h
  // (or at t = 0 while the plant holds). Keyed to sim time, not arrival, so that a scheduled
  // fault lands identically in every run (issue 19 item 6). From the latched topic, for an
  // allocator that starts after the fault; from each disturbance sample, for its sim time.
  void on_health(const msg::DisturbanceActive& s) {
    const auto& efficiency = s.thruster_efficiency();
    health_.push({s.sim_time(), ThrustVector::Map(efficiency.data(),
                                                  static_cast<Eigen::Index>(efficiency.size()))});
  }
  // DDS thread: a disturbance sample, with the health from its sim time on (none: all healthy).
  // In lockstep a wrench whose state the plant stepped to with a sample not yet heard here is
  // answered only once it is (see answer()); this is where it is. In a container this may run
  // inside answer()'s own write (the thrust steps the plant, whose state the disturbance
  // answers): it takes no lock answer() holds, and leaves a wrench it frees to that answer().
  void on_disturbance(const msg::Disturbance& s) {
    const auto& efficiency = s.thruster_efficiency();
    health_.push({s.sim_time(),
                  efficiency.empty()
                      ? ThrustVector(ThrustVector::Ones(thrusters_))
                      : ThrustVector(ThrustVector::Map(
                            efficiency.data(), static_cast<Eigen::Index>(efficiency.size())))});
    std::optional<WrenchInput> freed;
    {
      std::lock_guard<std::mutex> lock(hold_mutex_);
      disturbance_until_ = s.valid_until();
      heard_disturbance_ = true;
      if (answering_ != std::this_thread::get_id()) freed = take_covered();
    }
    if (freed) allocate_and_answer(*freed);
  }

  // Lockstep: the state at t came from a step with the disturbance sample that was valid until
  // t; until that sample has been heard here (its health may have changed), the wrench waits
  // for it. In a container it always has; between processes it arrives on another path than
  // the wrench, one hop instead of three, and under load not always first.
  void answer(const WrenchInput& wrench) {
    {
      std::lock_guard<std::mutex> lock(hold_mutex_);
      if (lockstep_ && heard_disturbance_ && !covered(wrench.sim_time)) {
        held_ = wrench;
        ++held_count_;
        return;
      }
    }
    allocate_and_answer(wrench);
  }

  // Allocates `first` and writes its thrust; then any held wrench that a disturbance sample
  // heard inside that write freed.
  void allocate_and_answer(const WrenchInput& first) {
    std::optional<WrenchInput> next = first;
    while (next) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        answering_ = std::this_thread::get_id();
        allocate(*next);
        answering_ = std::thread::id();
      }
      std::lock_guard<std::mutex> lock(hold_mutex_);
      next = take_covered();
    }
  }

  void allocate(const WrenchInput& wrench) {
    last_arrival_ = steady_seconds();
    take_health(wrench.sim_time);
    // The controller restarted its sequence: sim time started (see TopicWriter).
    if (writer_.written() > 0 && wrench.seq <= last_wrench_seq_) writer_.restart_sequence();
    last_wrench_seq_ = wrench.seq;
    const AllocationResult result = allocator_.allocate(wrench.tau);
    if (!result.reachable) ++out_of_reach_;
    for (int i = 0; i < thrusters_; ++i) {
      command_.thrust()[i] =
          curves_.empty() ? result.thrust[i] : curves_[i].command_for(result.thrust[i]);
      command_.saturated()[i] = result.saturated[i];
    }
    for (int i = 0; i < kDof; ++i) {
      command_.requested_wrench()[i] = wrench.tau[i];
      command_.achieved_wrench()[i] = result.achieved_wrench[i];
    }
    command_.scale(result.scale);
    command_.sim_time(wrench.sim_time);
    command_.valid_until(wrench.valid_until);
    command_.wrench_seq(wrench.seq);
    command_.state_seq(wrench.state_seq);
    command_.failsafe(false);
    writer_.write(command_);
  }

  // Timer: the stale-wrench failsafe. While tripped, commands zero thrust at every tick; the
  // sim time and valid_until stay those of the last wrench (the plant sees it is stale too).
  void check_failsafe(InputWatchdog& watchdog) {
    std::lock_guard<std::mutex> lock(mutex_);
    const double now = steady_seconds();
    if (last_arrival_ > 0.0) watchdog.feed(last_arrival_);
    switch (watchdog.check(now)) {
      case InputWatchdog::Change::kTripped:
        log_line("failsafe: no %s for %.3f s (timeout %g s): commanding zero thrust",
                 topics::kWrenchCommand, watchdog.age(now), watchdog.timeout_s());
        break;
      case InputWatchdog::Change::kCleared:
        log_line("failsafe cleared: %s is back; allocating again", topics::kWrenchCommand);
        break;
      case InputWatchdog::Change::kNone:
        break;
    }
    if (!watchdog.tripped()) return;
    for (int i = 0; i < thrusters_; ++i) {
      command_.thrust()[i] = 0.0;
      command_.saturated()[i] = false;
    }
    for (int i = 0; i < kDof; ++i) command_.achieved_wrench()[i] = 0.0;
    command_.failsafe(true);
    writer_.write(command_);
    ++failsafe_commands_;
  }

  std::uint64_t allocations() const { return writer_.written() - failsafe_commands_; }
  std::uint64_t held() const { return held_count_; }
  std::uint64_t health_changes() const { return health_changes_; }
  std::uint64_t out_of_reach() const { return out_of_reach_; }
  std::uint64_t failsafe_commands() const { return failsafe_commands_; }

 private:
  static double steady_seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }

  // With hold_mutex_ held.
  bool covered(double t) const { return t <= disturbance_until_ + kTimeTolerance; }
  std::optional<WrenchInput> take_covered() {
    std::optional<WrenchInput> out;
    if (held_ && covered(held_->sim_time)) out.swap(held_);
    return out;
  }

  // Re-allocates only when the health changed (the precomputation is not for every step).
  void take_health(double t) {
    if (health_.take_all(arrived_)) {
      pending_health_.insert(pending_health_.end(), arrived_.begin(), arrived_.end());
      // In sim-time order: the latched copy of a change may come after later samples.
      std::stable_sort(pending_health_.begin(), pending_health_.end(),
                       [](const Health& a, const Health& b) { return a.t < b.t; });
    }
    // The latest health stamped before t (at t = 0: at 0 too); later ones wait.
    std::size_t due = 0;
    while (due < pending_health_.size() &&
           (pending_health_[due].t < t || (t == 0.0 && pending_health_[due].t == 0.0))) {
      ++due;
    }
    if (due == 0) return;
    const ThrustVector e = pending_health_[due - 1].efficiency;
    pending_health_.erase(pending_health_.begin(), pending_health_.begin() + due);
    if (e == allocator_.thruster_efficiency()) return;
    try {
      allocator_.set_thruster_efficiency(e);
      ++health_changes_;
      std::string text;
      for (int i = 0; i < e.size(); ++i) {
        char number[32];
        std::snprintf(number, sizeof(number), " %g", e[i]);
        text += number;
      }
      log_line("thruster efficiency now%s: allocating over the rest", text.c_str());
    } catch (const std::invalid_argument& error) {
      log_line("ignored thruster health: %s", error.what());
    }
  }

  static constexpr double kTimeTolerance = 1e-9;  // [s] sim times are k · period

  ThrusterAllocator allocator_;
  std::vector<ThrusterDynamics> curves_;  // empty: no inversion
  int thrusters_;                         // the vehicle's count
  bool lockstep_;
  TopicWriter<msg::ThrusterCommandPubSubType> writer_;
  struct Health {
    double t = 0.0;  // [s] sim time of the disturbance sample that set it
    ThrustVector efficiency;
  };
  CommandQueue<Health> health_;
  std::vector<Health> arrived_;
  std::vector<Health> pending_health_;  // stamped at or after the last wrench's sim time
  std::uint64_t health_changes_ = 0;
  msg::ThrusterCommand command_;
  std::uint64_t out_of_reach_ = 0;
  std::uint64_t last_wrench_seq_ = 0;
  std::mutex mutex_;           // allocate() on a DDS thread, check_failsafe() on the timer
  double last_arrival_ = 0.0;  // [s, steady clock] of the last wrench command; 0: none yet
  std::uint64_t failsafe_commands_ = 0;
  // The lockstep hold (answer()), behind a mutex of its own that no write holds.
  std::mutex hold_mutex_;
  bool heard_disturbance_ = false;  // a restarted allocator answers at once until it has
  double disturbance_until_ = 0.0;  // [s] valid_until of the latest disturbance sample
  std::optional<WrenchInput> held_;
  std::uint64_t held_count_ = 0;
  std::atomic<std::thread::id> answering_{};  // the thread inside allocate(), if any
};

int run(NodeContext& node) {
  const double rate_hz = node.config.get_rate_hz("rate_hz", 200.0, kMaxControlHz);
  const double wrench_reject_factor =
      node.config.get_in_range("wrench_reject_factor", 20000.0, 1.0, 1.0e6);
  const VehicleDescription vehicle =
      VehicleDescription::load(node.config.resolve_path("vehicle_file", "vehicle.yaml"));
  const ThrusterLayout& layout = vehicle.layout;
  std::vector<ThrusterDynamics> curves;
  if (node.config.get("invert_thruster_curves", false)) {
    if (vehicle.thruster_dynamics.empty()) {
      node.config.fail("invert_thruster_curves",
                       "true needs thruster_dynamics (a dead band or curves) in the vehicle file");
    }
    for (const ThrusterDynamicsParams& p : vehicle.thruster_dynamics) curves.emplace_back(p);
  }
  InputWatchdog watchdog(
      node.config.section("failsafe").get_in_range("timeout_s", 0.2, 0.001, 60.0));
  node.config.reject_unknown_keys();
  const Vector6d wrench_limit = wrench_reject_factor * layout.max_wrench();

  DdsParticipant participant(node.dds, node.name);
  AllocatorNode allocator(layout, std::move(curves), participant,
                          node.clock == ClockMode::kLockstep);
  TopicReader<msg::WrenchCommandPubSubType> wrench_reader(
      participant, topics::kWrenchCommand, TopicQos::kLoop,
      [&](const msg::WrenchCommand& s) { allocator.answer(from_msg(s)); },
      [&](const msg::WrenchCommand& s) { return beyond_bounds(s, wrench_limit); },
      watchdog.timeout_s());
  TopicReader<msg::DisturbanceActivePubSubType> health_reader(
      participant, topics::kDisturbanceActive, TopicQos::kLatched,
      [&](const msg::DisturbanceActive& s) { allocator.on_health(s); },
      [thrusters = layout.count()](const msg::DisturbanceActive& s) {
        return thruster_count_mismatch(s, thrusters);
      });
  TopicReader<msg::DisturbancePubSubType> disturbance_reader(
      participant, topics::kDisturbance, TopicQos::kLoop,
      [&](const msg::Disturbance& s) { allocator.on_disturbance(s); },
      [thrusters = layout.count()](const msg::Disturbance& s) {
        return thruster_count_mismatch(s, thrusters);
      });
  log_line("domain %d, vehicle %u: %s, %d thrusters, %.0f Hz, %s clock", node.dds.domain_id,
           node.dds.vehicle_id, vehicle.name.c_str(), layout.count(), rate_hz,
           to_string(node.clock));

  // The timer: nothing here allocates (the reader does).
  auto next_wait_message = std::chrono::steady_clock::now();
  PeriodicLoop loop(rate_hz, node.shutdown, node.timer);
  loop.run([&] {
    if (wrench_reader.accepted() == 0 && std::chrono::steady_clock::now() >= next_wait_message) {
      log_line("waiting for %s", topics::kWrenchCommand);
      next_wait_message += std::chrono::seconds(5);
    }
    // Real time only: in lockstep a stalled loop (a frozen recorder) is no lost input.
    if (node.clock == ClockMode::kRealtime) allocator.check_failsafe(watchdog);
    return true;
  });

  log_line(
      "stopped: timer %s; %llu allocations, %llu out of reach, %llu thruster health changes, "
      "%llu wrenches held for their disturbance sample; failsafe: %d trips, %llu zero-thrust "
      "commands; dropped samples: wrench %llu (and %llu of a second writer, %llu of other "
      "vehicles), disturbance %llu, disturbance_active %llu",
      loop.stats().describe().c_str(), static_cast<unsigned long long>(allocator.allocations()),
      static_cast<unsigned long long>(allocator.out_of_reach()),
      static_cast<unsigned long long>(allocator.health_changes()),
      static_cast<unsigned long long>(allocator.held()), watchdog.trips(),
      static_cast<unsigned long long>(allocator.failsafe_commands()),
      static_cast<unsigned long long>(wrench_reader.rejected()),
      static_cast<unsigned long long>(wrench_reader.foreign_writer()),
      static_cast<unsigned long long>(wrench_reader.other_vehicle()),
      static_cast<unsigned long long>(disturbance_reader.rejected()),
      static_cast<unsigned long long>(health_reader.rejected()));
  return 0;
}

}  // namespace

NodeSpec allocator_node() {
  return {"rov_allocator",
          "least-thrust allocation over the vehicle's thrusters",
          {},
          run,
          {topics::kThrustCommand}};
}

}  // namespace rovsim
