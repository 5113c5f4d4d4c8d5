// rov_plant — the vehicle: integrates the 6-DOF model and owns sim time.
//
//   in:   rovsim/thrust_cmd   (ThrusterCommand)  thrust per thruster, held until the next one
//         rovsim/disturbance  (Disturbance)      current and external body wrench, held likewise
//   out:  rovsim/state        (VehicleState)     at rates.state_hz
//   keys: vehicle_file, layout_file, rates.{physics_hz,state_hz}, thruster_time_constant_s,
//         initial.{eta,nu}, start_wait_s, dds.*
//
// Each tick of the state rate integrates physics_hz/state_hz RK4 steps with the latest inputs,
// then publishes. Sim time stays at 0 (running = false) until a thrust command and a disturbance
// sample have arrived, or start_wait_s has passed.
#include <chrono>

#include "common/latest.h"
#include "common/log.h"
#include "common/node_main.h"
#include "common/periodic_loop.h"
#include "common/topic_endpoints.h"
#include "plant/plant_config.h"

using namespace rovsim;

namespace {

void fill_state(const PlantSimulator& plant, bool running, msg::VehicleState& out) {
  const Vector6d eta = plant.eta();
  for (int i = 0; i < kDof; ++i) {
    out.eta()[i] = eta[i];
    out.nu()[i] = plant.nu()[i];
    out.nu_dot()[i] = plant.nu_dot()[i];
  }
  for (int i = 0; i < kThrusterCount; ++i) out.thrust()[i] = plant.thrust()[i];
  out.sim_time(plant.time());
  out.running(running);
}

int run(NodeContext& node) {
  const PlantConfig config = PlantConfig::from_config(node.config);
  node.config.reject_unknown_keys();

  PlantSimulator plant(VehicleModel(config.vehicle), config.layout, config.thruster_time_constant_s,
                       config.initial);
  DdsParticipant participant(node.dds, node.name);
  Latest<PlantInputs> thrust_input;       // only thrust_command is used from it
  Latest<PlantInputs> disturbance_input;  // only current and wrench are used from it
  TopicReader<msg::ThrusterCommandPubSubType> thrust_reader(
      participant, topics::kThrustCommand, TopicQos::kLoop, [&](const msg::ThrusterCommand& s) {
        PlantInputs in;
        for (int i = 0; i < kThrusterCount; ++i) in.thrust_command[i] = s.thrust()[i];
        thrust_input.set(in);
      });
  TopicReader<msg::DisturbancePubSubType> disturbance_reader(
      participant, topics::kDisturbance, TopicQos::kLoop, [&](const msg::Disturbance& s) {
        PlantInputs in;
        for (int i = 0; i < 3; ++i) in.current_ned[i] = s.current_ned()[i];
        for (int i = 0; i < kDof; ++i) in.external_wrench_body[i] = s.wrench_body()[i];
        disturbance_input.set(in);
      });
  TopicWriter<msg::VehicleStatePubSubType> state_writer(participant, topics::kState,
                                                        TopicQos::kLoop);

  const int steps = config.steps_per_state();
  const double dt = 1.0 / config.physics_hz;
  bool running = false;
  const auto start = std::chrono::steady_clock::now();
  auto next_wait_message = start;
  msg::VehicleState state;
  PlantInputs inputs;
  PeriodicLoop loop(config.state_hz, node.shutdown);
  log_line("domain %d, vehicle %u: physics %.0f Hz, state %.0f Hz", node.dds.domain_id,
           node.dds.vehicle_id, config.physics_hz, config.state_hz);

  loop.run([&] {
    const auto now = std::chrono::steady_clock::now();
    if (!running) {
      const bool have_thrust = thrust_input.updates() > 0;
      const bool have_disturbance = disturbance_input.updates() > 0;
      const double waited = std::chrono::duration<double>(now - start).count();
      if (have_thrust && have_disturbance) {
        running = true;
        log_line("inputs arrived after %.1f s: sim time starts", waited);
      } else if (waited >= config.start_wait_s) {
        running = true;
        log_line("no %s after %.0f s: starting with zero input",
                 have_thrust ? "disturbance" : "thrust command", waited);
      } else if (now >= next_wait_message) {
        log_line("holding t = 0: waiting for %s%s%s", have_thrust ? "" : topics::kThrustCommand,
                 !have_thrust && !have_disturbance ? " and " : "",
                 have_disturbance ? "" : topics::kDisturbance);
        next_wait_message = now + std::chrono::seconds(5);
      }
    }
    if (running) {
      PlantInputs latest;
      if (thrust_input.get(latest)) inputs.thrust_command = latest.thrust_command;
      if (disturbance_input.get(latest)) {
        inputs.current_ned = latest.current_ned;
        inputs.external_wrench_body = latest.external_wrench_body;
      }
      for (int k = 0; k < steps; ++k) plant.step(inputs, dt);
    }
    fill_state(plant, running, state);
    state_writer.write(state);
    return true;
  });

  log_line("stopped at t = %.3f s: %s; dropped samples: thrust_cmd %llu, disturbance %llu",
           plant.time(), loop.stats().describe().c_str(),
           static_cast<unsigned long long>(thrust_reader.rejected()),
           static_cast<unsigned long long>(disturbance_reader.rejected()));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return node_main(
      argc, argv,
      {"rov_plant", "the vehicle's 6-DOF dynamics (Fossen), owner of sim time", {}, run});
}
