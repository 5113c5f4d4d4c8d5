// rov_controller — the ASM law of the paper (or the traditional SMC baseline) in NED.
//
//   in:   rovsim/state              (VehicleState)      pose, velocity and sim time
//         rovsim/thrust_cmd         (ThrusterCommand)   allocator saturation, for anti-windup
//   out:  rovsim/wrench_cmd         (WrenchCommand)     body wrench to allocate
//         rovsim/controller_status  (ControllerStatus)  η_d, e, s, d̂, K1 with every command
//   keys: rate_hz, law, gains, presets.{tuned,paper_table3}.*, reference.*, model_file,
//         model_error.*, dds.*
//
// Each tick that finds a new state computes one command; the reference is evaluated at the
// state's sim time and d̂ integrates over the sim time between states.
#include <chrono>

#include "common/latest.h"
#include "common/log.h"
#include "common/node_main.h"
#include "common/periodic_loop.h"
#include "common/topic_endpoints.h"
#include "controller/controller_config.h"

using namespace rovsim;

namespace {

struct StateInput {
  Vector6d eta = Vector6d::Zero();
  Vector6d nu = Vector6d::Zero();
  double sim_time = 0.0;
  std::uint64_t seq = 0;
};

template <std::size_t N>
void copy_to(const Vector6d& v, std::array<double, N>& out) {
  for (int i = 0; i < kDof; ++i) out[i] = v[i];
}

int run(NodeContext& node) {
  const ControllerConfig config = ControllerConfig::from_config(node.config);
  node.config.reject_unknown_keys();

  SlidingModeController controller(VehicleModel(config.nominal_model), config.gains, config.law);
  const std::unique_ptr<TrajectoryReference> reference = config.make_reference();

  DdsParticipant participant(node.dds, node.name);
  Latest<StateInput> state_input;
  Latest<bool> allocator_saturated;
  TopicReader<msg::VehicleStatePubSubType> state_reader(
      participant, topics::kState, TopicQos::kLoop, [&](const msg::VehicleState& s) {
        StateInput in;
        for (int i = 0; i < kDof; ++i) {
          in.eta[i] = s.eta()[i];
          in.nu[i] = s.nu()[i];
        }
        in.sim_time = s.sim_time();
        in.seq = s.seq();
        state_input.set(in);
      });
  TopicReader<msg::ThrusterCommandPubSubType> thrust_reader(
      participant, topics::kThrustCommand, TopicQos::kLoop,
      [&](const msg::ThrusterCommand& s) { allocator_saturated.set(s.scale() < 1.0); });
  TopicWriter<msg::WrenchCommandPubSubType> wrench_writer(participant, topics::kWrenchCommand,
                                                          TopicQos::kLoop);
  TopicWriter<msg::ControllerStatusPubSubType> status_writer(participant, topics::kControllerStatus,
                                                             TopicQos::kLoop);

  log_line("domain %d, vehicle %u: %s law, gains '%s', %s reference, %.0f Hz", node.dds.domain_id,
           node.dds.vehicle_id, to_string(config.law).c_str(), config.gains_preset.c_str(),
           config.reference == ReferenceKind::kSpiral ? "spiral" : "hold", config.rate_hz);

  std::uint64_t states_seen = 0;
  double last_time = 0.0;
  const double max_dt = 5.0 / config.rate_hz;  // d̂ never integrates over a long gap
  auto next_wait_message = std::chrono::steady_clock::now();
  msg::WrenchCommand wrench;
  msg::ControllerStatus status;
  PeriodicLoop loop(config.rate_hz, node.shutdown);
  loop.run([&] {
    const std::uint64_t updates = state_input.updates();
    if (updates == states_seen) {
      if (updates == 0 && std::chrono::steady_clock::now() >= next_wait_message) {
        log_line("waiting for %s", topics::kState);
        next_wait_message += std::chrono::seconds(5);
      }
      return true;
    }
    StateInput state;
    state_input.get(state);
    const double dt = states_seen == 0 ? 0.0 : std::clamp(state.sim_time - last_time, 0.0, max_dt);
    states_seen = updates;
    last_time = state.sim_time;
    bool saturated = false;
    allocator_saturated.get(saturated);

    const ReferencePoint ref = reference->at(state.sim_time);
    const ControllerOutput out = controller.compute(state.eta, state.nu, ref, dt, saturated);

    copy_to(out.tau, wrench.tau());
    wrench.sim_time(state.sim_time);
    wrench.state_seq(state.seq);
    wrench_writer.write(wrench);

    status.sim_time(state.sim_time);
    status.law(controller.law() == ControlLaw::kAsm ? msg::LAW_ASM : msg::LAW_SMC);
    status.reference(config.reference == ReferenceKind::kSpiral ? msg::REFERENCE_SPIRAL
                                                                : msg::REFERENCE_HOLD);
    copy_to(ref.eta, status.eta_d());
    copy_to(ref.eta_dot, status.eta_d_dot());
    copy_to(ref.eta_ddot, status.eta_d_ddot());
    copy_to(out.error, status.error());
    copy_to(out.surface, status.surface());
    copy_to(out.d_hat, status.d_hat());
    copy_to(out.k1, status.k1());
    status.adaptation_frozen(out.adaptation_frozen);
    status_writer.write(status);
    return true;
  });

  log_line("stopped: %s; %llu commands; dropped samples: state %llu, thrust_cmd %llu",
           loop.stats().describe().c_str(),
           static_cast<unsigned long long>(wrench_writer.written()),
           static_cast<unsigned long long>(state_reader.rejected()),
           static_cast<unsigned long long>(thrust_reader.rejected()));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return node_main(
      argc, argv,
      {"rov_controller", "adaptive sliding-mode (ASM) or traditional SMC controller", {}, run});
}
