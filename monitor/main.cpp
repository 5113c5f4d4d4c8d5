// rov_monitor — watches every topic, shows the loop live, records it and scores the run.
//
//   in:   rovsim/state, rovsim/wrench_cmd, rovsim/thrust_cmd, rovsim/disturbance,
//         rovsim/controller_status (every sample: reader history history_depth)
//   out:  nothing on DDS; --csv DIR writes one CSV per topic, --summary FILE the metrics JSON
//   keys: duration_s, display_hz, settle_after_s, history_depth, thrust_limit_n, dds.*
//
// The run is every sample with 0 < t <= duration: the CSVs record it and the metrics score it
// (at t = 0 the plant holds while the loop starts). --duration S stops after S seconds of sim
// time, once the samples answering the last state have had a moment to arrive.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>

#include "common/log.h"
#include "common/node_main.h"
#include "common/periodic_loop.h"
#include "common/topic_endpoints.h"
#include "monitor/console_view.h"
#include "monitor/run_metrics.h"
#include "monitor/summary_json.h"
#include "monitor/topic_csv.h"

using namespace rovsim;

namespace {

// Sim times are sums of steps: 30 s may come out as 30.000000000004.
constexpr double kTimeTolerance = 1e-6;

enum TopicIndex { kState, kWrench, kThrust, kDisturbance, kStatus, kTopicCount };

struct MonitorOptions {
  double duration_s = -1.0;  // < 0: monitor.yaml's duration_s; 0: until Ctrl-C
  double timeout_s = 0.0;    // wall-clock limit; 0: none
  std::string csv_dir;
  std::string summary_path;
};

MonitorOptions& options() {
  static MonitorOptions o;
  return o;
}

template <std::size_t N>
Vector6d to_vector(const std::array<double, N>& a) {
  Vector6d v;
  for (int i = 0; i < 6; ++i) v[i] = a[i];
  return v;
}

// Everything the DDS callbacks update, behind one mutex.
class MonitorRecord {
 public:
  MonitorRecord(double settle_after_s, double duration_s, double thrust_limit_n)
      : metrics_(settle_after_s), duration_s_(duration_s) {
    const char* names[kTopicCount] = {topics::kState, topics::kWrenchCommand,
                                      topics::kThrustCommand, topics::kDisturbance,
                                      topics::kControllerStatus};
    for (int i = 0; i < kTopicCount; ++i) snapshot_.topics[i].name = names[i];
    snapshot_.thrust_limit_n = thrust_limit_n;
  }

  void open_csv(const std::string& dir) {
    std::filesystem::create_directories(dir);
    csv_[kState].open(dir, "state", TopicCsv::header_state());
    csv_[kWrench].open(dir, "wrench_cmd", TopicCsv::header_wrench());
    csv_[kThrust].open(dir, "thrust_cmd", TopicCsv::header_thrust());
    csv_[kDisturbance].open(dir, "disturbance", TopicCsv::header_disturbance());
    csv_[kStatus].open(dir, "controller_status", TopicCsv::header_status());
  }

  void on(const msg::VehicleState& s) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (s.running()) running_ = true;
    latest_time_ = std::max(latest_time_, s.sim_time());
    snapshot_.eta = to_vector(s.eta());
    arrived(kState, s.sim_time(), s);
  }
  void on(const msg::WrenchCommand& s) {
    std::lock_guard<std::mutex> lock(mutex_);
    arrived(kWrench, s.sim_time(), s);
  }
  void on(const msg::ThrusterCommand& s) {
    std::lock_guard<std::mutex> lock(mutex_);
    ThrustVector thrust;
    for (int i = 0; i < kThrusterCount; ++i) {
      thrust[i] = s.thrust()[i];
      snapshot_.saturated[i] = s.saturated()[i];
    }
    snapshot_.thrust = thrust;
    if (arrived(kThrust, s.sim_time(), s)) metrics_.add_thrust(s.sim_time(), thrust);
  }
  void on(const msg::Disturbance& s) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (int i = 0; i < 3; ++i) snapshot_.current_ned[i] = s.current_ned()[i];
    snapshot_.disturbance_wrench = to_vector(s.wrench_body());
    static const char* names[] = {"none", "small", "medium", "large"};
    disturbance_ = names[static_cast<int>(s.preset())];
    snapshot_.disturbance =
        disturbance_ + " (" + std::to_string(static_cast<int>(s.amplitude())) + " N)";
    arrived(kDisturbance, s.sim_time(), s);
  }
  void on(const msg::ControllerStatus& s) {
    std::lock_guard<std::mutex> lock(mutex_);
    law_ = s.law() == msg::LAW_ASM ? "asm" : "smc";
    snapshot_.law = law_;
    snapshot_.eta_desired = to_vector(s.eta_d());
    snapshot_.error = to_vector(s.error());
    snapshot_.d_hat = to_vector(s.d_hat());
    if (arrived(kStatus, s.sim_time(), s)) {
      metrics_.add_tracking(s.sim_time(), snapshot_.eta_desired, snapshot_.error);
      for (int i = 0; i < 3; ++i) {
        amplitude_[i] = std::max(amplitude_[i], std::abs(snapshot_.eta_desired[i]));
      }
    }
  }

  bool finished() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return duration_s_ > 0.0 && running_ && latest_time_ >= duration_s_ - kTimeTolerance;
  }
  bool running() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return running_;
  }

  MonitorSnapshot snapshot(double period_s) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto now = std::chrono::steady_clock::now();
    for (int i = 0; i < kTopicCount; ++i) {
      TopicActivity& t = snapshot_.topics[i];
      t.samples = received_[i];
      t.rate_hz = (received_[i] - received_at_last_snapshot_[i]) / period_s;
      received_at_last_snapshot_[i] = received_[i];
      t.age_s =
          received_[i] == 0 ? -1.0 : std::chrono::duration<double>(now - last_arrival_[i]).count();
    }
    snapshot_.sim_time = latest_time_;
    snapshot_.running = running_;
    for (int i = 0; i < 3; ++i) {
      snapshot_.relative_error_pct[i] =
          amplitude_[i] > 0.0 ? 100.0 * snapshot_.error[i] / amplitude_[i] : 0.0;
    }
    return snapshot_;
  }

  nlohmann::json summary() const {
    std::lock_guard<std::mutex> lock(mutex_);
    nlohmann::json j = to_json(metrics_.summary());
    j["controller"] = law_;
    j["disturbance"] = disturbance_;
    j["samples"] = {{"state", scored_[kState]},
                    {"wrench_cmd", scored_[kWrench]},
                    {"thrust_cmd", scored_[kThrust]},
                    {"disturbance", scored_[kDisturbance]},
                    {"controller_status", scored_[kStatus]}};
    return j;
  }

 private:
  // Counts the sample; records and scores it if it belongs to the run: 0 < t <= duration.
  // (Samples at t = 0 are the start-up handshake, whose length depends on DDS discovery.)
  template <typename Sample>
  bool arrived(int topic, double sim_time, const Sample& s) {
    ++received_[topic];
    last_arrival_[topic] = std::chrono::steady_clock::now();
    const bool in_run =
        sim_time > 0.0 && (duration_s_ <= 0.0 || sim_time <= duration_s_ + kTimeTolerance);
    if (!in_run) return false;
    if (csv_[topic].is_open()) csv_[topic].write(s);
    ++scored_[topic];
    return true;
  }

  mutable std::mutex mutex_;
  RunMetrics metrics_;
  double duration_s_;
  bool running_ = false;
  double latest_time_ = 0.0;
  std::string law_ = "unknown";
  std::string disturbance_ = "unknown";
  Vector3d amplitude_ = Vector3d::Zero();
  std::array<TopicCsv, kTopicCount> csv_;
  std::array<std::uint64_t, kTopicCount> received_{};
  std::array<std::uint64_t, kTopicCount> received_at_last_snapshot_{};
  std::array<std::uint64_t, kTopicCount> scored_{};
  std::array<std::chrono::steady_clock::time_point, kTopicCount> last_arrival_{};
  MonitorSnapshot snapshot_;
};

int run(NodeContext& node) {
  MonitorOptions& opt = options();
  const double yaml_duration_s = node.config.get_non_negative("duration_s", 0.0);
  if (opt.duration_s < 0.0) opt.duration_s = yaml_duration_s;
  const double display_hz = node.config.get_positive("display_hz", 5.0);
  const double settle_after_s = node.config.get_non_negative("settle_after_s", 10.0);
  const int depth = node.config.get("history_depth", 1024);
  if (depth < 1) node.config.fail("history_depth", "must be >= 1");
  const double thrust_limit_n = node.config.get_positive("thrust_limit_n", 5000.0);
  node.config.reject_unknown_keys();

  MonitorRecord record(settle_after_s, opt.duration_s, thrust_limit_n);
  if (!opt.csv_dir.empty()) record.open_csv(opt.csv_dir);

  DdsParticipant participant(node.dds, node.name);
  auto forward = [&record](const auto& sample) { record.on(sample); };
  TopicReader<msg::VehicleStatePubSubType> state(participant, topics::kState, TopicQos::kRecord,
                                                 forward, depth);
  TopicReader<msg::WrenchCommandPubSubType> wrench(participant, topics::kWrenchCommand,
                                                   TopicQos::kRecord, forward, depth);
  TopicReader<msg::ThrusterCommandPubSubType> thrust(participant, topics::kThrustCommand,
                                                     TopicQos::kRecord, forward, depth);
  TopicReader<msg::DisturbancePubSubType> disturbance(participant, topics::kDisturbance,
                                                      TopicQos::kRecord, forward, depth);
  TopicReader<msg::ControllerStatusPubSubType> status(participant, topics::kControllerStatus,
                                                      TopicQos::kRecord, forward, depth);
  log_line("domain %d, vehicle %u: watching 5 topics%s%s", node.dds.domain_id, node.dds.vehicle_id,
           opt.duration_s > 0 ? ", stopping at sim time " : "",
           opt.duration_s > 0 ? std::to_string(opt.duration_s).c_str() : "");

  const bool terminal = isatty(STDOUT_FILENO);
  const int ticks_per_line = std::max(1, static_cast<int>(display_hz + 0.5));  // plain: 1 line/s
  const auto start = std::chrono::steady_clock::now();
  int exit_code = 0;
  int tick = 0;
  PeriodicLoop loop(display_hz, node.shutdown);
  std::optional<std::chrono::steady_clock::time_point> finished_at;
  loop.run([&] {
    if (record.finished()) {
      const auto now = std::chrono::steady_clock::now();
      if (!finished_at) finished_at = now;
      if (now - *finished_at >= std::chrono::milliseconds(300)) return false;
    }
    if (opt.timeout_s > 0.0 &&
        std::chrono::steady_clock::now() - start > std::chrono::duration<double>(opt.timeout_s)) {
      log_line("timed out after %.0f s of wall time %s", opt.timeout_s,
               record.running() ? "before the duration was reached"
                                : "with the plant still holding t = 0");
      exit_code = 1;
      return false;
    }
    const MonitorSnapshot snap = record.snapshot(loop.period_s());
    if (terminal) {
      std::fputs(render_table(snap).c_str(), stdout);
      std::fflush(stdout);
    } else if (tick % ticks_per_line == 0) {
      std::printf("%s\n", render_line(snap).c_str());
      std::fflush(stdout);
    }
    ++tick;
    return true;
  });

  const nlohmann::json summary = record.summary();
  if (!opt.summary_path.empty()) {
    const std::filesystem::path path(opt.summary_path);
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
    std::ofstream(opt.summary_path) << summary.dump(2) << "\n";
    log_line("summary written to %s", opt.summary_path.c_str());
  }
  log_line(
      "stopped: %s; dropped samples: state %llu, wrench %llu, thrust %llu, disturbance "
      "%llu, status %llu",
      loop.stats().describe().c_str(), static_cast<unsigned long long>(state.rejected()),
      static_cast<unsigned long long>(wrench.rejected()),
      static_cast<unsigned long long>(thrust.rejected()),
      static_cast<unsigned long long>(disturbance.rejected()),
      static_cast<unsigned long long>(status.rejected()));
  return exit_code;
}

}  // namespace

int main(int argc, char** argv) {
  NodeSpec spec{
      "rov_monitor", "watches, records and scores every rovsim topic",
      [](CLI::App& app) {
        MonitorOptions& o = options();
        app.add_option("--duration", o.duration_s,
                       "stop after this many seconds of sim time (default: duration_s; 0: Ctrl-C)")
            ->check(CLI::NonNegativeNumber);
        app.add_option("--timeout", o.timeout_s,
                       "give up after this many seconds of wall time (exit 1)")
            ->check(CLI::NonNegativeNumber);
        app.add_option("--csv", o.csv_dir, "record every sample, one CSV per topic");
        app.add_option("--summary", o.summary_path, "write the run's metrics as JSON");
      },
      run};
  return node_main(argc, argv, spec);
}
