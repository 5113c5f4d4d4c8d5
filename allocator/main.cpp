// rov_allocator — turns the controller's body wrench into eight thrust commands.
//
//   in:   rovsim/wrench_cmd  (WrenchCommand)    requested body wrench
//   out:  rovsim/thrust_cmd  (ThrusterCommand)  thrusts, achieved wrench, saturation flags
//   keys: rate_hz, layout_file, dds.*
//
// Each tick that finds a new wrench command allocates it (least thrust, |f_i| <= f_max, the
// direction of an out-of-reach wrench kept) and publishes the result.
#include <chrono>

#include "allocator/thruster_allocator.h"
#include "common/latest.h"
#include "common/log.h"
#include "common/node_main.h"
#include "common/periodic_loop.h"
#include "common/topic_endpoints.h"

using namespace rovsim;

namespace {

struct WrenchInput {
  Vector6d tau = Vector6d::Zero();
  double sim_time = 0.0;
  std::uint64_t seq = 0;
};

int run(NodeContext& node) {
  const double rate_hz = node.config.get_positive("rate_hz", 200.0);
  const ConfigNode layout_file =
      ConfigNode::load_file(node.config.resolve_path("layout_file", "../thrusters.yaml"));
  const ThrusterLayout layout = ThrusterLayout::from_config(layout_file);
  layout_file.reject_unknown_keys();
  node.config.reject_unknown_keys();

  ThrusterAllocator allocator(layout);
  DdsParticipant participant(node.dds, node.name);
  Latest<WrenchInput> wrench_input;
  TopicReader<msg::WrenchCommandPubSubType> wrench_reader(
      participant, topics::kWrenchCommand, TopicQos::kLoop, [&](const msg::WrenchCommand& s) {
        WrenchInput in;
        for (int i = 0; i < kDof; ++i) in.tau[i] = s.tau()[i];
        in.sim_time = s.sim_time();
        in.seq = s.seq();
        wrench_input.set(in);
      });
  TopicWriter<msg::ThrusterCommandPubSubType> thrust_writer(participant, topics::kThrustCommand,
                                                            TopicQos::kLoop);
  log_line("domain %d, vehicle %u: %d thrusters, %.0f Hz", node.dds.domain_id, node.dds.vehicle_id,
           kThrusterCount, rate_hz);

  std::uint64_t seen = 0;
  std::uint64_t out_of_reach = 0;
  auto next_wait_message = std::chrono::steady_clock::now();
  msg::ThrusterCommand command;
  PeriodicLoop loop(rate_hz, node.shutdown);
  loop.run([&] {
    const std::uint64_t updates = wrench_input.updates();
    if (updates == seen) {
      if (updates == 0 && std::chrono::steady_clock::now() >= next_wait_message) {
        log_line("waiting for %s", topics::kWrenchCommand);
        next_wait_message += std::chrono::seconds(5);
      }
      return true;
    }
    seen = updates;
    WrenchInput wrench;
    wrench_input.get(wrench);
    const AllocationResult result = allocator.allocate(wrench.tau);
    if (!result.reachable) ++out_of_reach;
    for (int i = 0; i < kThrusterCount; ++i) {
      command.thrust()[i] = result.thrust[i];
      command.saturated()[i] = result.saturated[i];
    }
    for (int i = 0; i < kDof; ++i) {
      command.requested_wrench()[i] = wrench.tau[i];
      command.achieved_wrench()[i] = result.achieved_wrench[i];
    }
    command.scale(result.scale);
    command.sim_time(wrench.sim_time);
    command.wrench_seq(wrench.seq);
    thrust_writer.write(command);
    return true;
  });

  log_line("stopped: %s; %llu allocations, %llu out of reach; dropped wrench samples %llu",
           loop.stats().describe().c_str(),
           static_cast<unsigned long long>(thrust_writer.written()),
           static_cast<unsigned long long>(out_of_reach),
           static_cast<unsigned long long>(wrench_reader.rejected()));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return node_main(argc, argv,
                   {"rov_allocator", "least-thrust allocation over the eight thrusters", {}, run});
}
