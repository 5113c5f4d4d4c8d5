// rov_controller — the ASM law of the paper (or the traditional SMC baseline) in NED.
//
//   in:   rovsim/state              (VehicleState)      pose, velocity, sim time, the scale of
//                                                       the last allocation (anti-windup)
//   out:  rovsim/wrench_cmd         (WrenchCommand)     body wrench to allocate
//         rovsim/controller_status  (ControllerStatus)  η_d, e, s, d̂, K1 with every command
//   keys: clock, rate_hz, law, gains, presets.{tuned,paper_table3}.*, reference.*, model_file,
//         model_error.*, dds.*
//
// realtime: each tick of rate_hz that finds a new state computes one command.
// lockstep: each state whose sim time reaches the next tick of rate_hz is answered at once;
// a repeated state (the plant asking again) gets the same command again.
// The reference is evaluated at the state's sim time; d̂ integrates over the sim time between
// commands.
#include <chrono>

#include "common/latest.h"
#include "common/log.h"
#include "common/node_main.h"
#include "common/periodic_loop.h"
#include "common/sim_schedule.h"
#include "common/topic_endpoints.h"
#include "controller/controller_config.h"

using namespace rovsim;

namespace {

struct StateInput {
  Vector6d eta = Vector6d::Zero();
  Vector6d nu = Vector6d::Zero();
  double sim_time = 0.0;
  double command_scale = 1.0;
  std::uint64_t seq = 0;
  bool running = false;  // sim time has started
};

StateInput from_msg(const msg::VehicleState& s) {
  StateInput in;
  for (int i = 0; i < kDof; ++i) {
    in.eta[i] = s.eta()[i];
    in.nu[i] = s.nu()[i];
  }
  in.sim_time = s.sim_time();
  in.command_scale = s.command_scale();
  in.seq = s.seq();
  in.running = s.running();
  return in;
}

template <std::size_t N>
void copy_to(const Vector6d& v, std::array<double, N>& out) {
  for (int i = 0; i < kDof; ++i) out[i] = v[i];
}

// The law, its reference and the two writers: one command per call of answer().
class ControllerNode {
 public:
  ControllerNode(const ControllerConfig& config, DdsParticipant& participant)
      : config_(config),
        controller_(VehicleModel(config.nominal_model), config.gains, config.law),
        reference_(config.make_reference()),
        max_dt_(5.0 / config.rate_hz),
        wrench_writer_(participant, topics::kWrenchCommand, TopicQos::kLoop),
        status_writer_(participant, topics::kControllerStatus, TopicQos::kLoop) {}

  // Computes and publishes the command for this state, valid until sim time valid_until.
  void answer(const StateInput& state, double valid_until) {
    const double dt = answered_ == 0 ? 0.0 : std::clamp(state.sim_time - last_time_, 0.0, max_dt_);
    ++answered_;
    last_time_ = state.sim_time;
    const ReferencePoint ref = reference_->at(state.sim_time);
    const ControllerOutput out =
        controller_.compute(state.eta, state.nu, ref, dt, state.command_scale < 1.0);

    copy_to(out.tau, wrench_.tau());
    wrench_.sim_time(state.sim_time);
    wrench_.valid_until(valid_until);
    wrench_.state_seq(state.seq);

    status_.sim_time(state.sim_time);
    status_.law(controller_.law() == ControlLaw::kAsm ? msg::LAW_ASM : msg::LAW_SMC);
    status_.reference(config_.reference == ReferenceKind::kSpiral ? msg::REFERENCE_SPIRAL
                                                                  : msg::REFERENCE_HOLD);
    copy_to(ref.eta, status_.eta_d());
    copy_to(ref.eta_dot, status_.eta_d_dot());
    copy_to(ref.eta_ddot, status_.eta_d_ddot());
    copy_to(out.error, status_.error());
    copy_to(out.surface, status_.surface());
    copy_to(out.d_hat, status_.d_hat());
    copy_to(out.k1, status_.k1());
    status_.adaptation_frozen(out.adaptation_frozen);
    resend(state.running);
  }

  // Publishes the last command again (lockstep: the plant asked again for the same time).
  void resend(bool plant_running) {
    if (plant_running && !run_started_) {
      run_started_ = true;
      wrench_writer_.restart_sequence();
      status_writer_.restart_sequence();
    }
    wrench_writer_.write(wrench_);
    status_writer_.write(status_);
  }

  bool answered_time(double t) const { return answered_ > 0 && t == last_time_; }
  std::uint64_t commands() const { return answered_; }

 private:
  const ControllerConfig& config_;
  SlidingModeController controller_;
  std::unique_ptr<TrajectoryReference> reference_;
  double max_dt_;  // d̂ never integrates over a long gap
  std::uint64_t answered_ = 0;
  double last_time_ = 0.0;
  bool run_started_ = false;
  msg::WrenchCommand wrench_;
  msg::ControllerStatus status_;
  TopicWriter<msg::WrenchCommandPubSubType> wrench_writer_;
  TopicWriter<msg::ControllerStatusPubSubType> status_writer_;
};

int run(NodeContext& node) {
  const ControllerConfig config = ControllerConfig::from_config(node.config);
  node.config.reject_unknown_keys();

  DdsParticipant participant(node.dds, node.name);
  ControllerNode controller(config, participant);
  Latest<StateInput> latest_state;
  SimSchedule schedule(config.rate_hz);
  const bool lockstep = node.clock == ClockMode::kLockstep;
  TopicReader<msg::VehicleStatePubSubType> state_reader(
      participant, topics::kState, TopicQos::kLoop, [&](const msg::VehicleState& s) {
        if (!lockstep) {
          latest_state.set(from_msg(s));
        } else if (schedule.due(s.sim_time())) {
          controller.answer(from_msg(s), schedule.next_time());
        } else if (controller.answered_time(s.sim_time())) {
          controller.resend(s.running());
        }
      });

  log_line("domain %d, vehicle %u: %s law, gains '%s', %s reference, %.0f Hz, %s clock",
           node.dds.domain_id, node.dds.vehicle_id, to_string(config.law).c_str(),
           config.gains_preset.c_str(),
           config.reference == ReferenceKind::kSpiral ? "spiral" : "hold", config.rate_hz,
           to_string(node.clock));

  std::uint64_t states_seen = 0;
  auto next_wait_message = std::chrono::steady_clock::now();
  PeriodicLoop loop(config.rate_hz, node.shutdown);
  loop.run([&] {
    const std::uint64_t updates = lockstep ? state_reader.accepted() : latest_state.updates();
    if (updates == 0 && std::chrono::steady_clock::now() >= next_wait_message) {
      log_line("waiting for %s", topics::kState);
      next_wait_message += std::chrono::seconds(5);
    }
    if (lockstep || updates == states_seen) return true;  // lockstep answers in the reader
    states_seen = updates;
    StateInput state;
    latest_state.get(state);
    controller.answer(state, state.sim_time + 1.0 / config.rate_hz);
    return true;
  });

  log_line("stopped: %s; %llu commands; dropped state samples %llu",
           lockstep ? "lockstep" : loop.stats().describe().c_str(),
           static_cast<unsigned long long>(controller.commands()),
           static_cast<unsigned long long>(state_reader.rejected()));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return node_main(
      argc, argv,
      {"rov_controller", "adaptive sliding-mode (ASM) or traditional SMC controller", {}, run});
}
