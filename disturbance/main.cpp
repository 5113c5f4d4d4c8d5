// rov_disturbance — the paper's current and external force (eq. 23–26) on the plant's clock.
//
//   in:   rovsim/state        (VehicleState)  sim time only
//   out:  rovsim/disturbance  (Disturbance)   current (NED) and body wrench, at rate_hz
//   keys: rate_hz, model.{preset, force_*, current_*, seed}, dds.*
//
// Each tick draws one sample at the latest sim time the plant published (t = 0 while the plant
// holds), so launch order and start-up delays do not change a run.
#include <atomic>
#include <chrono>

#include "common/latest.h"
#include "common/log.h"
#include "common/node_main.h"
#include "common/periodic_loop.h"
#include "common/topic_endpoints.h"
#include "disturbance/disturbance_model.h"

using namespace rovsim;

namespace {

msg::DisturbancePreset to_msg(DisturbancePreset preset) {
  switch (preset) {
    case DisturbancePreset::kNone:
      return msg::PRESET_NONE;
    case DisturbancePreset::kSmall:
      return msg::PRESET_SMALL;
    case DisturbancePreset::kMedium:
      return msg::PRESET_MEDIUM;
    case DisturbancePreset::kLarge:
      return msg::PRESET_LARGE;
  }
  return msg::PRESET_NONE;
}

int run(NodeContext& node) {
  const double rate_hz = node.config.get_positive("rate_hz", 50.0);
  const DisturbanceConfig model_config =
      DisturbanceConfig::from_config(node.config.section("model"));
  node.config.reject_unknown_keys();

  DisturbanceModel model(model_config);
  DdsParticipant participant(node.dds, node.name);
  Latest<double> sim_time;
  TopicReader<msg::VehicleStatePubSubType> state_reader(
      participant, topics::kState, TopicQos::kLoop,
      [&](const msg::VehicleState& s) { sim_time.set(s.sim_time()); });
  TopicWriter<msg::DisturbancePubSubType> writer(participant, topics::kDisturbance,
                                                 TopicQos::kLoop);
  log_line("domain %d, vehicle %u: preset %s (%.0f N), current %s, seed %llu, %.0f Hz",
           node.dds.domain_id, node.dds.vehicle_id, to_string(model_config.preset).c_str(),
           preset_amplitude_n(model_config.preset), model_config.current_enabled ? "on" : "off",
           static_cast<unsigned long long>(model_config.seed), rate_hz);

  auto next_wait_message = std::chrono::steady_clock::now();
  msg::Disturbance out;
  PeriodicLoop loop(rate_hz, node.shutdown);
  loop.run([&] {
    double t = 0.0;
    if (!sim_time.get(t) && std::chrono::steady_clock::now() >= next_wait_message) {
      log_line("waiting for %s (publishing at t = 0 meanwhile)", topics::kState);
      next_wait_message += std::chrono::seconds(5);
    }
    const DisturbanceSample sample = model.sample(t);
    for (int i = 0; i < 3; ++i) out.current_ned()[i] = sample.current_ned[i];
    for (int i = 0; i < kDof; ++i) out.wrench_body()[i] = sample.wrench_body[i];
    out.current_speed(sample.current_speed_m_s);
    out.current_direction_deg(sample.current_direction_deg);
    out.preset(to_msg(model_config.preset));
    out.amplitude(preset_amplitude_n(model_config.preset));
    out.sim_time(t);
    writer.write(out);
    return true;
  });

  log_line("stopped: %s; dropped state samples %llu", loop.stats().describe().c_str(),
           static_cast<unsigned long long>(state_reader.rejected()));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return node_main(
      argc, argv, {"rov_disturbance", "current and external force generator (eq. 23-26)", {}, run});
}
