// rov_disturbance — the paper's current and external force (eq. 23–26) on the plant's clock.
//
//   in:   rovsim/state        (VehicleState)  sim time only
//   out:  rovsim/disturbance  (Disturbance)   current (NED) and body wrench, at rate_hz
//   keys: clock, rate_hz, model.{preset, force_*, current_*, seed}, dds.*
//
// realtime: each tick of rate_hz draws one sample at the latest sim time the plant published
// (t = 0 while the plant holds). lockstep: each state whose sim time reaches the next tick of
// rate_hz is answered with a new sample at once; a repeated state gets the same sample again.
// Either way the model runs on the plant's clock, so launch order does not change a run.
#include <atomic>
#include <chrono>

#include "common/latest.h"
#include "common/log.h"
#include "common/node_main.h"
#include "common/periodic_loop.h"
#include "common/sim_schedule.h"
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

// The model and its writer: one sample per call of answer().
class DisturbanceNode {
 public:
  DisturbanceNode(const DisturbanceConfig& config, DdsParticipant& participant)
      : config_(config),
        model_(config),
        writer_(participant, topics::kDisturbance, TopicQos::kLoop) {}

  // Draws and publishes the sample for sim time t, valid until sim time valid_until.
  void answer(double t, double valid_until, bool plant_running) {
    const DisturbanceSample sample = model_.sample(t);
    for (int i = 0; i < 3; ++i) out_.current_ned()[i] = sample.current_ned[i];
    for (int i = 0; i < kDof; ++i) out_.wrench_body()[i] = sample.wrench_body[i];
    out_.current_speed(sample.current_speed_m_s);
    out_.current_direction_deg(sample.current_direction_deg);
    out_.preset(to_msg(config_.preset));
    out_.amplitude(preset_amplitude_n(config_.preset));
    out_.sim_time(t);
    out_.valid_until(valid_until);
    ++samples_;
    resend(plant_running);
  }
  void resend(bool plant_running) {
    if (plant_running && !run_started_) {
      run_started_ = true;
      writer_.restart_sequence();
    }
    writer_.write(out_);
  }
  bool answered_time(double t) const { return samples_ > 0 && t == out_.sim_time(); }

 private:
  DisturbanceConfig config_;
  DisturbanceModel model_;
  TopicWriter<msg::DisturbancePubSubType> writer_;
  msg::Disturbance out_;
  std::uint64_t samples_ = 0;
  bool run_started_ = false;
};

int run(NodeContext& node) {
  const double rate_hz = node.config.get_positive("rate_hz", 50.0);
  const DisturbanceConfig model_config =
      DisturbanceConfig::from_config(node.config.section("model"));
  node.config.reject_unknown_keys();

  DdsParticipant participant(node.dds, node.name);
  DisturbanceNode disturbance(model_config, participant);
  const bool lockstep = node.clock == ClockMode::kLockstep;
  SimSchedule schedule(rate_hz);
  struct StateTime {
    double t = 0.0;
    bool running = false;
  };
  Latest<StateTime> sim_time;
  TopicReader<msg::VehicleStatePubSubType> state_reader(
      participant, topics::kState, TopicQos::kLoop, [&](const msg::VehicleState& s) {
        if (!lockstep) {
          sim_time.set({s.sim_time(), s.running()});
        } else if (schedule.due(s.sim_time())) {
          disturbance.answer(s.sim_time(), schedule.next_time(), s.running());
        } else if (disturbance.answered_time(s.sim_time())) {
          disturbance.resend(s.running());
        }
      });
  log_line("domain %d, vehicle %u: preset %s (%.0f N), current %s, seed %llu, %.0f Hz, %s clock",
           node.dds.domain_id, node.dds.vehicle_id, to_string(model_config.preset).c_str(),
           preset_amplitude_n(model_config.preset), model_config.current_enabled ? "on" : "off",
           static_cast<unsigned long long>(model_config.seed), rate_hz, to_string(node.clock));

  auto next_wait_message = std::chrono::steady_clock::now();
  PeriodicLoop loop(rate_hz, node.shutdown);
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
    disturbance.answer(now.t, now.t + 1.0 / rate_hz, now.running);
    return true;
  });

  log_line("stopped: %s; dropped state samples %llu",
           lockstep ? "lockstep" : loop.stats().describe().c_str(),
           static_cast<unsigned long long>(state_reader.rejected()));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return node_main(
      argc, argv, {"rov_disturbance", "current and external force generator (eq. 23-26)", {}, run});
}
