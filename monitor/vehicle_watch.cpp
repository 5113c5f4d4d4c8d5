#include "monitor/vehicle_watch.h"

#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <set>

#include "common/dds_participant.h"
#include "common/log.h"
#include "common/topic_endpoints.h"
#include "monitor/state_topic_listener.h"
#include "monitor/vehicle_roster.h"

namespace rovsim {

namespace {

using namespace eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

// One vehicle's state reader, on a participant of that vehicle (its topic names and its key).
class WatchedVehicle {
 public:
  WatchedVehicle(DdsSettings settings, std::uint32_t vehicle, const std::string& name)
      : participant_(with_vehicle(settings, vehicle), name),
        reader_(participant_, topics::kState, TopicQos::kLoop, [this](const msg::VehicleState& s) {
          std::lock_guard<std::mutex> lock(mutex_);
          ++line_.states;
          line_.sim_time = s.sim_time();
          line_.running = s.running();
          line_.position = Vector3d(s.eta()[0], s.eta()[1], s.eta()[2]);
          line_.yaw = s.eta()[5];
        }) {
    line_.vehicle = vehicle;
  }
  // The line to print, with the state rate since the previous call (or since this watch began).
  VehicleLine line() {
    const auto now = std::chrono::steady_clock::now();
    std::lock_guard<std::mutex> lock(mutex_);
    const double period_s = std::chrono::duration<double>(now - since_).count();
    line_.state_hz =
        period_s > 0.0 ? static_cast<double>(line_.states - states_before_) / period_s : 0.0;
    states_before_ = line_.states;
    since_ = now;
    return line_;
  }

 private:
  static DdsSettings with_vehicle(DdsSettings settings, std::uint32_t vehicle) {
    settings.vehicle_id = vehicle;
    return settings;
  }
  DdsParticipant participant_;
  std::mutex mutex_;
  VehicleLine line_;
  std::uint64_t states_before_ = 0;
  std::chrono::steady_clock::time_point since_ = std::chrono::steady_clock::now();
  TopicReader<msg::VehicleStatePubSubType> reader_;
};

}  // namespace

void add_vehicles_options(CLI::App& app, VehiclesOptions& options) {
  app.add_option("--for", options.for_s, "stop after this many seconds (default: Ctrl-C)")
      ->check(CLI::NonNegativeNumber);
}

int run_vehicles(NodeContext& node, const VehiclesOptions& options) {
  StateTopicListener listener(node.dds.ros2_names);
  DdsParticipant discovery(node.dds, node.name + " vehicles", &listener);
  std::map<std::uint32_t, std::unique_ptr<WatchedVehicle>> watched;
  log_line("domain %d: watching every vehicle's rovsim/.../state%s", node.dds.domain_id,
           options.for_s > 0.0 ? "" : " until Ctrl-C");
  constexpr double kPeriodS = 1.0;
  const auto start = std::chrono::steady_clock::now();
  for (;;) {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double wait_s =
        options.for_s > 0.0 ? std::min(kPeriodS, options.for_s - elapsed) : kPeriodS;
    const bool stopped =
        wait_s > 0.0 &&
        node.shutdown.wait_for(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
            std::chrono::duration<double>(wait_s)));
    // Entities are made here, never in a discovery callback (a DDS thread).
    for (std::uint32_t vehicle : listener.vehicles()) {
      if (watched.count(vehicle) == 0) {
        watched[vehicle] = std::make_unique<WatchedVehicle>(
            node.dds, vehicle, node.name + " vehicles " + std::to_string(vehicle));
      }
    }
    std::printf("%s", watched.empty() ? "no vehicle found yet\n" : "");
    for (auto& [vehicle, watch] : watched) {
      std::printf("%s\n", render_vehicle_line(watch->line()).c_str());
    }
    std::fflush(stdout);
    const bool done = options.for_s > 0.0 && elapsed + wait_s >= options.for_s;
    if (stopped || done) break;
  }
  return 0;
}

}  // namespace rovsim
