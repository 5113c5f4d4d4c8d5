#include "monitor/monitor_run.h"

#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <mutex>
#include <optional>
#include <random>
#include <variant>
#include <vector>

#include "command/pilot_input.h"
#include "common/log.h"
#include "common/periodic_loop.h"
#include "common/topic_endpoints.h"
#include "common/topic_names.h"
#include "controller/reference_config.h"
#include "controller/tracking_error.h"
#include "monitor/console_view.h"
#include "monitor/loop_timing.h"
#include "monitor/navigation_error.h"
#include "monitor/record_progress.h"
#include "monitor/record_reader.h"
#include "monitor/run_metrics.h"
#include "monitor/sample_queue.h"
#include "monitor/summary_json.h"
#include "monitor/topic_activity.h"
#include "monitor/topic_csv.h"
#include "monitor/topic_mcap.h"
#include "vehicle/vehicle_file.h"

namespace rovsim {

namespace {

using Clock = std::chrono::steady_clock;

// Sim times are sums of steps: 30 s may come out as 30.000000000004.
constexpr double kTimeTolerance = 1e-6;

// A topic silent for this long no longer holds up the end of a run: longer than Fast DDS's
// default heartbeat period (3 s), within which a lost sample is repaired.
constexpr std::chrono::seconds kSilentTopicDrained{5};

// A loop topic silent for longer than this is shown stale [s].
constexpr double kLoopStaleAfterS = 1.0;

enum TopicIndex { kState, kWrench, kThrust, kDisturbance, kStatus, kTopicCount };

struct RecordedTopic {
  const char* dds_name;
  const char* short_name;  // CSV file and summary "samples" key
  const char* type_name;   // its IDL file: the MCAP channel's schema
  std::string (*csv_header)(int thrusters);
  double stale_after_s;  // TopicActivity::stale_after_s; <= 0 for command topics
};

const RecordedTopic kRecordedTopics[kTopicCount] = {
    {topics::kState, "state", "VehicleState", &TopicCsv::header_state, kLoopStaleAfterS},
    {topics::kWrenchCommand, "wrench_cmd", "WrenchCommand",
     [](int) { return TopicCsv::header_wrench(); }, kLoopStaleAfterS},
    {topics::kThrustCommand, "thrust_cmd", "ThrusterCommand", &TopicCsv::header_thrust,
     kLoopStaleAfterS},
    {topics::kDisturbance, "disturbance", "Disturbance",
     [](int) { return TopicCsv::header_disturbance(); }, kLoopStaleAfterS},
    {topics::kControllerStatus, "controller_status", "ControllerStatus",
     [](int) { return TopicCsv::header_status(); }, kLoopStaleAfterS},
};

// The sensing topics (issue 21), recorded with monitor.yaml record_sensing: true. The recorder is
// ready (rovsim/recorder_progress) only once nav_state is matched too (the sensor samples: see
// progress.watch below); they are not part of the record's progress, continuity or drain checks
// (the five loop topics are): a USBL at 1 Hz would hold the lockstep plant's recorder gate back.
// The seabed's contact and the altimeter (issue 29) are recorded the same way, with monitor.yaml
// record_seabed: true.
enum SensingIndex { kDvl, kDepth, kAhrs, kUsbl, kNav, kSeabed, kAltimeter, kSensingCount };
struct SensingTopic {
  const char* dds_name;
  const char* short_name;
  const char* type_name;
  std::string (*csv_header)();
};
const SensingTopic kSensingTopics[kSensingCount] = {
    {topics::kDvl, "dvl", "DvlSample", &TopicCsv::header_dvl},
    {topics::kDepth, "depth", "DepthSample", &TopicCsv::header_depth},
    {topics::kAhrs, "ahrs", "AhrsSample", &TopicCsv::header_ahrs},
    {topics::kUsbl, "usbl", "UsblSample", &TopicCsv::header_usbl},
    {topics::kNavState, "nav_state", "NavState", &TopicCsv::header_nav_state},
    {topics::kSeabedContact, "seabed_contact", "SeabedContact", &TopicCsv::header_seabed_contact},
    {topics::kAltimeter, "altimeter", "AltimeterSample", &TopicCsv::header_altimeter},
};

std::vector<TopicActivity> watched_topics() {
  std::vector<TopicActivity> out;
  for (const auto& t : kRecordedTopics) {
    TopicActivity a;
    a.name = t.dds_name;
    a.stale_after_s = t.stale_after_s;
    out.push_back(a);
  }
  return out;
}

template <std::size_t N>
Vector6d to_vector(const std::array<double, N>& a) {
  Vector6d v;
  for (int i = 0; i < 6; ++i) v[i] = a[i];
  return v;
}

// Everything the DDS callbacks update, behind one mutex.
std::vector<std::string> topic_names() {
  std::vector<std::string> names;
  for (const RecordedTopic& t : kRecordedTopics) names.push_back(t.short_name);
  return names;
}

class MonitorRecord {
 public:
  // `reference`: the scenario's (controller.yaml `reference:`), against which the states are
  // scored when no controller_status comes (a controller of one's own); nullptr: none known.
  MonitorRecord(double settle_after_s, double duration_s, const ThrusterLayout& layout,
                std::uint32_t vehicle_id, double progress_every_s,
                const RecordContinuity& continuity, std::unique_ptr<TrajectoryReference> reference)
      : metrics_(settle_after_s),
        state_metrics_(settle_after_s),
        reference_(std::move(reference)),
        continuity_(continuity),
        duration_s_(duration_s),
        activity_(watched_topics()),
        progress_(kTopicCount, progress_every_s) {
    snapshot_.set_thruster_limits(layout.max_forward(), layout.max_reverse());
    snapshot_.vehicle_id = vehicle_id;
    thrusters_ = layout.count();
  }

  // Before open_csv() and open_mcap(): record the sensing topics too.
  void record_sensing() { sensing_ = true; }
  // Before open_csv() and open_mcap(): record the seabed's contact too.
  void record_seabed() { seabed_ = true; }
  // Before open_csv() and open_mcap(): record rovsim/tether too (tether.csv, opened at its first
  // sample: its columns are that cable's nodes).
  void record_tether() { tether_ = true; }
  bool records(int sensing_index) const {
    return sensing_index == kSeabed || sensing_index == kAltimeter ? seabed_ : sensing_;
  }

  void open_csv(const std::string& dir) {
    std::filesystem::create_directories(dir);
    csv_dir_ = dir;
    for (int i = 0; i < kTopicCount; ++i) {
      csv_[i].open(dir, kRecordedTopics[i].short_name, kRecordedTopics[i].csv_header(thrusters_));
    }
    for (int i = 0; i < kSensingCount; ++i) {
      if (!records(i)) continue;
      sensing_csv_[i].open(dir, kSensingTopics[i].short_name, kSensingTopics[i].csv_header());
    }
  }

  // --mcap FILE: the same samples as the CSVs, on the topics' wire names (`dds`'s vehicle and
  // naming).
  void open_mcap(const std::string& path, const DdsSettings& dds) {
    mcap_ = std::make_unique<TopicMcap>(path);
    for (int i = 0; i < kTopicCount; ++i) {
      mcap_channels_[i] = mcap_->add_topic(
          wire_topic_name(kRecordedTopics[i].dds_name, dds.vehicle_id, dds.ros2_names),
          kRecordedTopics[i].type_name);
    }
    for (int i = 0; i < kSensingCount; ++i) {
      if (!records(i)) continue;
      sensing_channels_[i] = mcap_->add_topic(
          wire_topic_name(kSensingTopics[i].dds_name, dds.vehicle_id, dds.ros2_names),
          kSensingTopics[i].type_name);
    }
    if (tether_) {
      tether_channel_ = mcap_->add_topic(
          wire_topic_name(topics::kTether, dds.vehicle_id, dds.ros2_names), "Tether");
    }
  }
  // Writes the MCAP file's summary: the record is complete, and later samples (past the run)
  // are not recorded there.
  void close_mcap() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!mcap_) return;
    mcap_->close();
    mcap_.reset();
  }

  void on(const msg::VehicleState& s) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (s.running() && !running_) {
      running_ = true;
      run_started_ = Clock::now();
    }
    latest_time_ = std::max(latest_time_, s.sim_time());
    if (running_ && duration_s_ > 0.0 && latest_time_ >= duration_s_ - kTimeTolerance &&
        run_wall_s_ < 0.0) {
      run_wall_s_ = std::chrono::duration<double>(Clock::now() - run_started_).count();
    }
    snapshot_.eta = to_vector(s.eta());
    snapshot_.lockstep = s.lockstep();
    if (sensing_ && s.running())
      nav_error_.add_truth(s.sim_time(), to_vector(s.eta()), to_vector(s.nu()));
    note_failsafe(snapshot_.plant_failsafe, s.thrust_failsafe(), "rov_plant: zero thrust",
                  s.sim_time());
    if (arrived(kState, s.sim_time(), s)) {
      timing_.add_state(s.seq(), s.source_time_ns(), s.thrust_on_time());
      if (reference_) score_state(s);
    }
  }
  void on(const msg::WrenchCommand& s) {
    std::lock_guard<std::mutex> lock(mutex_);
    arrived(kWrench, s.sim_time(), s);
  }
  void on(const msg::ThrusterCommand& s) {
    std::lock_guard<std::mutex> lock(mutex_);
    ThrustVector thrust(thrusters_);
    for (int i = 0; i < thrusters_; ++i) {
      thrust[i] = s.thrust()[i];
      snapshot_.saturated[i] = s.saturated()[i];
    }
    snapshot_.thrust = thrust;
    snapshot_.command_scale = s.scale();
    note_failsafe(snapshot_.allocator_failsafe, s.failsafe(), "rov_allocator: zero thrust",
                  s.sim_time());
    if (arrived(kThrust, s.sim_time(), s)) {
      metrics_.add_thrust(s.sim_time(), thrust);
      state_metrics_.add_thrust(s.sim_time(), thrust);
      timing_.add_answer(s.state_seq(), s.source_time_ns());
    }
  }
  void on(const msg::Disturbance& s) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (int i = 0; i < 3; ++i) snapshot_.current_ned[i] = s.current_ned()[i];
    snapshot_.current_speed = s.current_speed();
    snapshot_.current_direction_deg = s.current_direction_deg();
    snapshot_.disturbance_wrench = to_vector(s.wrench_body());
    disturbance_ = preset_name(s.preset());
    snapshot_.disturbance_preset = disturbance_;
    snapshot_.disturbance_amplitude_n = s.amplitude();
    arrived(kDisturbance, s.sim_time(), s);
  }
  void on(const msg::ControllerStatus& s) {
    std::lock_guard<std::mutex> lock(mutex_);
    law_ = law_name(s.law());
    snapshot_.law = law_;
    snapshot_.reference = reference_name(s.reference());
    snapshot_.adaptation_frozen = s.adaptation_frozen();
    note_failsafe(snapshot_.controller_failsafe, s.failsafe(), "rov_controller: no state",
                  s.sim_time());
    note_pilot(s);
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

  // rovsim/disturbance_active: thruster health and what rov_inject has changed. Shown, not
  // recorded (it is a configuration-like topic, published on change).
  void on(const msg::DisturbanceActive& s) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (int i = 0; i < thrusters_; ++i) {
      snapshot_.thruster_efficiency[i] = s.thruster_efficiency()[i];
    }
    DisturbanceOverrides& o = snapshot_.overrides;
    o.known = true;
    o.preset_scale = s.scale();
    o.force_active = s.force_active();
    for (int i = 0; i < kDof; ++i) o.force[i] = s.force()[i];
    o.force_frame = s.force_frame() == msg::FORCE_FRAME_NED ? "ned" : "body";
    o.force_pulse = s.force_pulse();
    o.force_remaining_s = s.force_remaining_s();
    o.current_mode = s.current_mode() == msg::CURRENT_MODE_OVERRIDE ? "override"
                     : s.current_mode() == msg::CURRENT_MODE_OFF    ? "off"
                                                                    : "model";
    o.last_command = s.last_command_id() == 0 ? "" : s.last_command_detail();
  }

  void on(const msg::DvlSample& s) { sensed(kDvl, s); }
  void on(const msg::DepthSample& s) { sensed(kDepth, s); }
  void on(const msg::AhrsSample& s) { sensed(kAhrs, s); }
  void on(const msg::UsblSample& s) { sensed(kUsbl, s); }
  void on(const msg::AltimeterSample& s) { sensed(kAltimeter, s); }
  void on(const msg::SeabedContact& s) {
    if (!sensed(kSeabed, s)) return;
    std::lock_guard<std::mutex> lock(mutex_);
    SeabedView& b = snapshot_.seabed;
    b.known = true;
    b.on_bottom = s.on_bottom();
    b.points_in_contact = static_cast<int>(s.points_in_contact());
    b.normal_force_n = s.normal_force_n();
    b.altitude_m = s.altitude_m();
    b.seabed_depth_m = s.seabed_depth_m();
  }
  void on(const msg::Tether& s) {
    std::lock_guard<std::mutex> lock(mutex_);
    const double t = s.sim_time();
    if (!tether_ || t <= 0.0 || (duration_s_ > 0.0 && t > duration_s_ + kTimeTolerance)) return;
    const int nodes = static_cast<int>(s.node_position_ned().size() / 3);
    if (!csv_dir_.empty() && !tether_csv_.is_open()) {
      tether_csv_.open(csv_dir_, "tether", TopicCsv::header_tether(nodes));
      tether_csv_nodes_ = nodes;
    }
    if (tether_csv_.is_open()) {
      if (nodes == tether_csv_nodes_) {
        tether_csv_.write(s);
      } else if (tether_other_nodes_++ == 0) {
        log_line("t = %.3f s: a tether of %d nodes, tether.csv has %d: not in the CSV", t, nodes,
                 tether_csv_nodes_);
      }
    }
    if (mcap_) mcap_->write(tether_channel_, s);
    ++tether_samples_;
    TetherView& v = snapshot_.tether;
    v.known = true;
    v.segments = static_cast<int>(s.segments());
    v.vehicle_tension_n = s.vehicle_tension_n();
    v.top_tension_n = s.top_tension_n();
    v.max_tension_n = s.max_tension_n();
    v.breaking_strength_n = s.breaking_strength_n();
    v.over_breaking_strength = s.over_breaking_strength();
    if (s.over_breaking_strength()) ++v.samples_over;
    v.largest_tension_n = std::max(v.largest_tension_n, s.max_tension_n());
  }
  void on(const msg::NavState& s) {
    if (!sensed(kNav, s) || !s.initialized()) return;
    std::lock_guard<std::mutex> lock(mutex_);
    Eigen::Matrix<double, 12, 12> covariance;
    for (int i = 0; i < 12; ++i) {
      for (int j = 0; j < 12; ++j) covariance(i, j) = s.covariance()[12 * i + j];
    }
    nav_error_.add_estimate(s.sim_time(), to_vector(s.eta()), to_vector(s.nu()), covariance);
  }

  bool finished() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return duration_s_ > 0.0 && running_ && latest_time_ >= duration_s_ - kTimeTolerance;
  }
  bool running() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return running_;
  }
  // [s] wall time from the first running state to the state at the duration; < 0: not yet.
  double run_wall_s() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return run_wall_s_;
  }
  // Every sample of the run has arrived: each topic has delivered one past the duration (a
  // reliable reader delivers in order, so nothing of the run is still missing), or never
  // published, or has been silent for kSilentTopicDrained (its writer is gone).
  bool drained(Clock::time_point now) const {
    std::lock_guard<std::mutex> lock(mutex_);
    for (int i = 0; i < kTopicCount; ++i) {
      const bool silent = now - last_arrival_[i] >= kSilentTopicDrained;
      if (received_[i] > 0 && !past_duration_[i] && !silent) return false;
    }
    return true;
  }

  // True when a rovsim/recorder_progress report is due; `complete_up_to` is what to report.
  // Never past the duration: the lockstep plant then stops recorder_lead_s beyond it, with the
  // samples that show the run has ended, instead of running on until this recorder has finished.
  bool progress_report_due(bool ready, double& complete_up_to) {
    std::lock_guard<std::mutex> lock(mutex_);
    complete_up_to = capped_progress();
    return progress_.report_due(ready);
  }
  double complete_up_to() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return capped_progress();
  }

  double capped_progress() const {
    const double t = progress_.complete_up_to();
    return duration_s_ > 0.0 ? std::min(t, duration_s_) : t;
  }

  MonitorSnapshot snapshot() {
    std::lock_guard<std::mutex> lock(mutex_);
    snapshot_.topics = activity_.activity(Clock::now());
    snapshot_.sim_time = latest_time_;
    snapshot_.running = running_;
    snapshot_.loop = timing_.summary();
    snapshot_.record_notes = continuity_lines();
    for (int i = 0; i < 3; ++i) {
      snapshot_.relative_error_pct[i] =
          amplitude_[i] > 0.0 ? 100.0 * snapshot_.error[i] / amplitude_[i] : 0.0;
    }
    if (nav_error_.known()) {
      NavigationView& n = snapshot_.navigation;
      n.known = true;
      n.eta_error = nav_error_.latest_error().head<6>();
      n.eta_three_sigma = nav_error_.latest_three_sigma().head<6>();
      n.position_rms_m = nav_error_.summary().position_rms_m;
    }
    return snapshot_;
  }

  nlohmann::json summary() const {
    std::lock_guard<std::mutex> lock(mutex_);
    const bool from_state = scored_[kStatus] == 0 && reference_;
    nlohmann::json j = to_json((from_state ? state_metrics_ : metrics_).summary());
    // Where the tracking figures come from: the controller's own report of e, or (a controller
    // that publishes no status) the recorded states against the scenario's reference.
    j["tracking_from"] = from_state ? "state" : scored_[kStatus] > 0 ? "controller_status" : "none";
    j.update(to_json(timing_.summary()));
    j["controller"] = law_;
    j["disturbance"] = disturbance_;
    nlohmann::json samples;
    for (int i = 0; i < kTopicCount; ++i) samples[kRecordedTopics[i].short_name] = scored_[i];
    for (int i = 0; i < kSensingCount; ++i) {
      if (records(i)) samples[kSensingTopics[i].short_name] = sensing_samples_[i];
    }
    if (tether_) samples["tether"] = tether_samples_;
    if (sensing_) {
      const NavigationErrorSummary n = nav_error_.summary();
      static const char* kNames[12] = {"x", "y", "z", "phi", "theta", "psi",
                                       "u", "v", "w", "p",   "q",     "r"};
      nlohmann::json nav;
      nav["samples"] = n.samples;
      nav["position_rms_m"] = n.position_rms_m;
      nav["mean_nees"] = n.mean_nees;
      nav["nees_inside_95"] = n.nees_inside_95;
      nav["nees_above_95"] = n.nees_above_95;
      nav["nees_batches"] = n.nees_batches;
      nav["nees_correlation_samples"] = n.nees_correlation_samples;
      nav["nees_effective_samples"] = n.nees_effective_samples;
      nav["mean_nees_95"] = {n.mean_nees_low_95, n.mean_nees_high_95};
      for (int i = 0; i < 12; ++i) {
        nav["rms"][kNames[i]] = n.rms[i];
        nav["max_abs"][kNames[i]] = n.max_abs[i];
        nav["within_3sigma"][kNames[i]] = n.within_3sigma[i];
      }
      j["navigation"] = nav;
    }
    j["samples"] = samples;
    j.update(to_json(continuity_.summary(), topic_names()));
    return j;
  }

  // One line each for what the record misses: a late start, resets, rewinds and outages.
  std::vector<std::string> continuity_report() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return continuity_lines();
  }

 private:
  std::vector<std::string> continuity_lines() const {
    const RecordContinuitySummary& c = continuity_.summary();
    std::vector<std::string> lines;
    char text[200];
    if (c.starts_late) {
      std::snprintf(text, sizeof(text),
                    "the record starts late, at t = %.3f s: what came before is missing",
                    c.starts_at_s);
      lines.push_back(text);
    }
    for (const RecordJump& r : c.resets) {
      std::snprintf(text, sizeof(text), "sim time reset from t = %.3f s to %.3f s (a new run)",
                    r.from_sim_s, r.to_sim_s);
      lines.push_back(text);
    }
    for (const RecordJump& r : c.rewinds) {
      std::snprintf(text, sizeof(text),
                    "sim time went back from t = %.3f s to %.3f s (a restarted plant resumed)",
                    r.from_sim_s, r.to_sim_s);
      lines.push_back(text);
    }
    for (const RecordOutage& o : c.outages) {
      std::snprintf(text, sizeof(text), "outage of %s: %.3f s with no sample, t = %.3f to %.3f s",
                    kRecordedTopics[o.topic].short_name, o.gap_s, o.from_sim_s, o.to_sim_s);
      lines.push_back(text);
    }
    return lines;
  }

  // A state of the run against the scenario's reference: e = η − η_d(t), as controller_status
  // reports it (controller/tracking_error.h). Until a status has come, the dashboard shows it.
  void score_state(const msg::VehicleState& s) {
    const ReferencePoint ref = reference_->at(s.sim_time());
    const Vector6d eta = to_vector(s.eta());
    const Vector6d error = tracking_error(eta, ref.eta);
    state_metrics_.add_tracking(s.sim_time(), ref.eta, error);
    if (scored_[kStatus] > 0) return;
    snapshot_.eta_desired = ref.eta;
    snapshot_.error = error;
    for (int i = 0; i < 3; ++i) amplitude_[i] = std::max(amplitude_[i], std::abs(ref.eta[i]));
  }

  // Records a sensing sample of the run (0 < t <= duration); true if it belongs to the run.
  template <typename Sample>
  bool sensed(int topic, const Sample& s) {
    std::lock_guard<std::mutex> lock(mutex_);
    const double t = s.sim_time();
    const bool in_run = t > 0.0 && (duration_s_ <= 0.0 || t <= duration_s_ + kTimeTolerance);
    if (!in_run) return false;
    if (sensing_csv_[topic].is_open()) sensing_csv_[topic].write(s);
    if (mcap_) mcap_->write(sensing_channels_[topic], s);
    ++sensing_samples_[topic];
    return true;
  }

  // The pilot's mode and its link's failsafes (ControllerStatus.pilot_*): shown, and each
  // failsafe logged when it trips (with its action) and when it clears.
  void note_pilot(const msg::ControllerStatus& s) {
    PilotView& p = snapshot_.pilot;
    const auto action = [](msg::PilotFailsafe f) {
      return f == msg::PILOT_FAILSAFE_NONE ? std::string()
                                           : std::string(pilot_failsafe_action(
                                                 static_cast<PilotFailsafe>(static_cast<int>(f))));
    };
    const std::string gcs = action(s.pilot_gcs_failsafe()),
                      input = action(s.pilot_input_failsafe());
    const auto log_change = [&](const std::string& before, const std::string& now,
                                const char* what) {
      if (before == now) return;
      if (now.empty()) {
        log_line("t = %.3f s: failsafe cleared (rov_mavlink: %s)", s.sim_time(), what);
      } else {
        log_line("t = %.3f s: failsafe TRIPPED (rov_mavlink: %s lost: %s)", s.sim_time(), what,
                 now.c_str());
      }
    };
    log_change(p.gcs_failsafe, gcs, "GCS heartbeat");
    log_change(p.input_failsafe, input, "pilot input");
    p.known = p.known || s.pilot_active() || !gcs.empty() || !input.empty();
    p.active = s.pilot_active();
    p.mode = pilot_mode_name(static_cast<PilotMode>(static_cast<int>(s.pilot_mode())));
    p.armed = s.pilot_armed();
    p.gcs_failsafe = gcs;
    p.input_failsafe = input;
  }

  // A process's failsafe flag, as its status sample reports it: each change logged once.
  static void note_failsafe(bool& shown, bool now, const char* what, double sim_time) {
    if (now == shown) return;
    shown = now;
    log_line("t = %.3f s: failsafe %s (%s)", sim_time, now ? "TRIPPED" : "cleared", what);
  }

  // Counts the sample; records and scores it if it belongs to the run: 0 < t <= duration.
  // (Samples at t = 0 are the start-up handshake, whose length depends on DDS discovery.)
  template <typename Sample>
  bool arrived(int topic, double sim_time, const Sample& s) {
    const Clock::time_point now = Clock::now();
    activity_.arrived(topic, now);
    ++received_[topic];
    last_arrival_[topic] = now;
    progress_.arrived(topic, sim_time);
    if (duration_s_ > 0.0 && sim_time > duration_s_ + kTimeTolerance) past_duration_[topic] = true;
    const bool in_run =
        sim_time > 0.0 && (duration_s_ <= 0.0 || sim_time <= duration_s_ + kTimeTolerance);
    if (!in_run) return false;
    if (csv_[topic].is_open()) csv_[topic].write(s);
    if (mcap_) mcap_->write(mcap_channels_[topic], s);
    ++scored_[topic];
    continuity_.add(topic, sim_time, 1e-9 * static_cast<double>(s.source_time_ns()),
                    snapshot_.lockstep);
    return true;
  }

  mutable std::mutex mutex_;
  RunMetrics metrics_;        // tracking from controller_status, thrust
  RunMetrics state_metrics_;  // tracking from the states against reference_, thrust
  std::unique_ptr<TrajectoryReference> reference_;
  int thrusters_ = 0;  // the vehicle's count: per-thruster CSV columns and snapshot entries
  RecordContinuity continuity_;
  LoopTiming timing_;
  double duration_s_;
  bool running_ = false;
  Clock::time_point run_started_;
  double run_wall_s_ = -1.0;
  double latest_time_ = 0.0;
  std::string law_ = "unknown";
  std::string disturbance_ = "unknown";
  Vector3d amplitude_ = Vector3d::Zero();
  std::array<TopicCsv, kTopicCount> csv_;
  std::unique_ptr<TopicMcap> mcap_;  // --mcap FILE
  std::array<int, kTopicCount> mcap_channels_{};
  std::array<std::uint64_t, kTopicCount> scored_{};
  std::array<std::uint64_t, kTopicCount> received_{};
  std::array<Clock::time_point, kTopicCount> last_arrival_{};
  std::array<bool, kTopicCount> past_duration_{};
  bool sensing_ = false;
  bool seabed_ = false;
  std::array<TopicCsv, kSensingCount> sensing_csv_;
  std::array<int, kSensingCount> sensing_channels_{};
  std::array<std::uint64_t, kSensingCount> sensing_samples_{};
  std::string csv_dir_;  // --csv DIR ("": none)
  bool tether_ = false;
  TopicCsv tether_csv_;
  int tether_csv_nodes_ = 0;              // the nodes of tether.csv's header
  std::uint64_t tether_other_nodes_ = 0;  // samples of another node count, not in the CSV
  int tether_channel_ = 0;
  std::uint64_t tether_samples_ = 0;
  NavigationError nav_error_;
  TopicActivityTracker activity_;
  RecordProgress progress_;
  MonitorSnapshot snapshot_;
};

// monitor.yaml reference_file (controller.yaml beside it by default): the scenario's reference
// (its `reference:` section), against which a run without rovsim/controller_status is scored.
// A file that is not there (a monitor.yaml copied alone) leaves such a run without tracking
// figures, which the log says; one that is there must be valid.
// Read after the monitor's own keys are checked, so that a misspelt key is the one line said.
std::unique_ptr<TrajectoryReference> scenario_reference(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) {
    log_line("reference_file %s: no such file; a run without %s gets no tracking figures",
             path.c_str(), topics::kControllerStatus);
    return nullptr;
  }
  return ReferenceConfig::from_config(ConfigNode::load_file(path).section("reference")).make();
}

// Every sample the recorder takes, in one queue: the five loop topics first (they report
// progress), then disturbance_active, then the sensing topics.
using RecordQueue =
    SampleQueue<msg::VehicleState, msg::WrenchCommand, msg::ThrusterCommand, msg::Disturbance,
                msg::ControllerStatus, msg::DisturbanceActive, msg::DvlSample, msg::DepthSample,
                msg::AhrsSample, msg::UsblSample, msg::NavState, msg::SeabedContact,
                msg::AltimeterSample, msg::Tether>;
static_assert(std::variant_size_v<RecordQueue::Item> == kTopicCount + 1 + kSensingCount + 1);
// [s, wall] how often the record's thread looks at its queue in lockstep, where the plant is held
// by its reports (far inside lockstep.recorder_lead_s). In real time the callbacks record, as
// before: no thread of its own.
constexpr double kLockstepQueueWakeS = 0.001;
// [Hz] how often a lockstep monitor looks for the end of its run (see the display loop).
constexpr double kLockstepEndPollHz = 200.0;
// [Hz] how often a real-time monitor looks at its readers (see the display loop).
constexpr double kRealtimePollHz = 20.0;
constexpr double kRealtimeQueueWakeS = 0.0;

// Publishes rovsim/recorder_progress, which the lockstep plant's RecorderGate waits on: this
// recorder is ready once a writer has matched on every recorded topic (both ways, for a writer of
// this process: common/local_writers.h), and reports how far its
// record is complete every progress_every_s of sim time. Called from the DDS threads.
// In real time (`paced` false) no plant is paced by the reports: only the first, the ready one
// (a plant in the same container waits for it at t = 0) and the finished one go out. The reports
// between, 10 a second per vehicle through Fast DDS's reliable intra-process delivery, were 3.6 %
// of a composed fleet's CPU, and the readiness looked at on every sample more (perf, issue 32).
class ProgressPublisher {
 public:
  ProgressPublisher(DdsParticipant& participant, bool paced)
      : writer_(participant, topics::kRecorderProgress, TopicQos::kLatched), paced_(paced) {
    std::random_device device;
    sample_.recorder_id((static_cast<std::uint64_t>(device()) << 32) ^ device());
  }

  // The recorded topics' readers: matched() > 0 on each makes this recorder ready.
  void watch(std::vector<std::function<int()>> matched) {
    std::lock_guard<std::mutex> lock(mutex_);
    matched_ = std::move(matched);
  }
  void maybe_report(MonitorRecord& record) {
    if (done_) return;  // real time, ready reported (or finished): nothing more until finish()
    std::lock_guard<std::mutex> lock(mutex_);
    if (finished_) return;
    bool ready = !matched_.empty();
    for (const auto& m : matched_) ready = ready && m() > 0;
    double complete_up_to = 0.0;
    if (!record.progress_report_due(ready, complete_up_to)) return;
    write(complete_up_to, ready, false);
    if (ready && !paced_) done_ = true;
  }
  // The recording has ended: the plant must not wait for this recorder any more. Forgets the
  // readers, which may now be destroyed.
  void finish(const MonitorRecord& record) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      finished_ = true;
      matched_.clear();
      write(record.complete_up_to(), sample_.ready(), true);
    }
    // Outside the lock: the DDS thread that brings the acknowledgement also delivers samples,
    // whose callbacks take it.
    writer_.wait_for_acknowledgments(1.0);
  }

 private:
  void write(double complete_up_to, bool ready, bool finished) {
    sample_.sim_time(complete_up_to);
    sample_.ready(ready);
    sample_.finished(finished);
    writer_.write(sample_);
  }

  std::mutex mutex_;
  TopicWriter<msg::RecorderProgressPubSubType> writer_;
  msg::RecorderProgress sample_;
  std::vector<std::function<int()>> matched_;
  bool finished_ = false;
  const bool paced_;               // lockstep: every report (see the top)
  std::atomic<bool> done_{false};  // real time: the ready report has gone out
};

}  // namespace

void add_monitor_options(CLI::App& app, MonitorOptions& o) {
  app.add_option("--duration", o.duration_s,
                 "stop after this many seconds of sim time (default: duration_s; 0: Ctrl-C)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--timeout", o.timeout_s, "give up after this many seconds of wall time (exit 1)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--csv", o.csv_dir, "record every sample, one CSV per topic");
  app.add_option("--summary", o.summary_path, "write the run's metrics as JSON");
  app.add_option("--mcap", o.mcap_path, "record every sample as one MCAP file (Foxglove)");
}

int run_monitor(NodeContext& node, MonitorOptions opt) {
  const double yaml_duration_s = node.config.get_non_negative("duration_s", 0.0);
  if (opt.duration_s < 0.0) opt.duration_s = yaml_duration_s;
  const double display_hz = node.config.get_rate_hz("display_hz", 5.0, kMaxDisplayHz);
  const double settle_after_s = node.config.get_non_negative("settle_after_s", 10.0);
  const VehicleDescription vehicle =
      VehicleDescription::load(node.config.resolve_path("vehicle_file", "vehicle.yaml"));
  const double progress_every_s = node.config.get_positive("progress_every_s", 0.1);
  const ConfigNode batch_keys = node.config.section("data_sharing_batch");
  const double realtime_batch_s =
      batch_keys.get_in_range("realtime_s", 0.02, 0.0, kMaxRecordBatchS);
  const double lockstep_batch_s =
      batch_keys.get_in_range("lockstep_s", 0.005, 0.0, kMaxLockstepRecordBatchS);
  const double batch_s = node.clock == ClockMode::kLockstep ? lockstep_batch_s : realtime_batch_s;
  const ConfigNode continuity_keys = node.config.section("continuity");
  const RecordContinuity continuity(kTopicCount, kState,
                                    continuity_keys.get_positive("outage_after_s", 0.25),
                                    continuity_keys.get_positive("late_start_after_s", 0.1),
                                    continuity_keys.get_positive("reset_after_s", 0.5));
  // record_sensing: the sensing topics too (issue 21; config/paper-sensed).
  const bool record_sensing = node.config.get("record_sensing", false);
  // record_seabed: rovsim/seabed_contact too (issue 29; a scenario with a seabed).
  const bool record_seabed = node.config.get("record_seabed", false);
  // record_tether: rovsim/tether too (issue 30; a scenario with plant.yaml tether.enabled).
  const bool record_tether = node.config.get("record_tether", false);
  const std::string reference_file = node.config.resolve_path("reference_file", "controller.yaml");
  node.config.reject_unknown_keys();
  std::unique_ptr<TrajectoryReference> reference = scenario_reference(reference_file);

  MonitorRecord record(settle_after_s, opt.duration_s, vehicle.layout, node.dds.vehicle_id,
                       progress_every_s, continuity, std::move(reference));
  if (record_sensing) record.record_sensing();
  if (record_seabed) record.record_seabed();
  if (record_tether) record.record_tether();
  if (!opt.csv_dir.empty()) record.open_csv(opt.csv_dir);
  if (!opt.mcap_path.empty()) record.open_mcap(opt.mcap_path, node.dds);

  DdsParticipant participant(node.dds, node.name);
  ProgressPublisher progress(participant, node.clock == ClockMode::kLockstep);
  // In lockstep the record is kept on a thread of its own (monitor/sample_queue.h): the callbacks
  // only queue the samples, so a loop in the same process does not wait for its recorder.
  RecordQueue queue(
      [&record, &progress](const RecordQueue::Item& item) {
        std::visit([&record](const auto& sample) { record.on(sample); }, item);
        if (item.index() < kTopicCount) progress.maybe_report(record);
      },
      node.clock == ClockMode::kLockstep ? kLockstepQueueWakeS : kRealtimeQueueWakeS);
  auto forward = [&queue](const auto& sample) { queue.push(sample); };
  // Samples of another thruster count are not this vehicle's: dropped and counted, so that every
  // row of a record has the columns of its header.
  const int thrusters = vehicle.layout.count();
  // The loop's topics: TRANSIENT_LOCAL readers, and a VOLATILE one for a writer that offers
  // only that (monitor/record_reader.h), added from the loop below.
  RecordReader<msg::VehicleStatePubSubType> state(
      participant, topics::kState, forward,
      [thrusters](const msg::VehicleState& s) { return thruster_count_mismatch(s, thrusters); });
  RecordReader<msg::WrenchCommandPubSubType> wrench(participant, topics::kWrenchCommand, forward);
  RecordReader<msg::ThrusterCommandPubSubType> thrust(
      participant, topics::kThrustCommand, forward,
      [thrusters](const msg::ThrusterCommand& s) { return thruster_count_mismatch(s, thrusters); });
  RecordReader<msg::DisturbancePubSubType> disturbance(participant, topics::kDisturbance, forward);
  RecordReader<msg::ControllerStatusPubSubType> status(participant, topics::kControllerStatus,
                                                       forward);
  TopicReader<msg::DisturbanceActivePubSubType> active(
      participant, topics::kDisturbanceActive, TopicQos::kLatched, forward,
      [thrusters](const msg::DisturbanceActive& s) {
        return thruster_count_mismatch(s, thrusters);
      });
  std::optional<TopicReader<msg::DvlSamplePubSubType>> dvl;
  std::optional<TopicReader<msg::DepthSamplePubSubType>> depth;
  std::optional<TopicReader<msg::AhrsSamplePubSubType>> ahrs;
  std::optional<TopicReader<msg::UsblSamplePubSubType>> usbl;
  std::optional<TopicReader<msg::NavStatePubSubType>> nav;
  if (record_sensing) {
    dvl.emplace(participant, topics::kDvl, TopicQos::kRecord, forward);
    depth.emplace(participant, topics::kDepth, TopicQos::kRecord, forward);
    ahrs.emplace(participant, topics::kAhrs, TopicQos::kRecord, forward);
    usbl.emplace(participant, topics::kUsbl, TopicQos::kRecord, forward);
    nav.emplace(participant, topics::kNavState, TopicQos::kRecord, forward);
  }
  std::optional<TopicReader<msg::SeabedContactPubSubType>> seabed;
  std::optional<TopicReader<msg::AltimeterSamplePubSubType>> altimeter;
  if (record_seabed) {
    seabed.emplace(participant, topics::kSeabedContact, TopicQos::kRecord, forward);
    altimeter.emplace(participant, topics::kAltimeter, TopicQos::kRecord, forward);
  }
  std::optional<TopicReader<msg::TetherPubSubType>> tether;
  if (record_tether) tether.emplace(participant, topics::kTether, TopicQos::kRecord, forward);
  const bool batched = state.take_in_batches(batch_s) && wrench.take_in_batches(batch_s) &&
                       thrust.take_in_batches(batch_s) && disturbance.take_in_batches(batch_s) &&
                       status.take_in_batches(batch_s);
  if (batched && batch_s > 0.0) {
    log_line("data-sharing: the records are taken in batches of %g ms (data_sharing_batch)",
             1e3 * batch_s);
  }
  // Ready once every topic a loop must have is matched: not controller_status, which only
  // rov_controller writes (a controller of one's own need not: its run is scored from the
  // states; docs/own-controller.md). A status writer matched later is recorded from its history.
  std::vector<std::function<int()>> recorded = {
      [&] { return state.matched_both_ways(); }, [&] { return wrench.matched_both_ways(); },
      [&] { return thrust.matched_both_ways(); }, [&] { return disturbance.matched_both_ways(); }};
  // record_sensing: ready only once nav_state is matched too, so that it is recorded from t = 0.
  // Not the sensor samples: rov_sensors creates its writers once it hears the plant, which holds
  // t = 0 until this recorder is ready; the navigator holds t = 0 until they match (its
  // sensors_matched gate), and this recorder's readers are created before the loop starts.
  if (record_sensing) recorded.push_back([&] { return nav->matched_both_ways(); });
  // record_seabed: the plant writes rovsim/seabed_contact from its start, like the state. With
  // the sensors recorded too, ready only once their writers are matched: with the controller on
  // the truth (config/bluerov2-survey) the plant does not wait for the navigator, whose gate
  // would hold t = 0 for them, and the sensors' records started at a time that varied.
  if (record_seabed) recorded.push_back([&] { return seabed->matched_both_ways(); });
  // record_tether: the plant writes rovsim/tether from its start, like the state.
  if (record_tether) recorded.push_back([&] { return tether->matched_both_ways(); });
  if (record_seabed && record_sensing) {
    recorded.push_back([&] { return dvl->matched_both_ways(); });
    recorded.push_back([&] { return depth->matched_both_ways(); });
    recorded.push_back([&] { return ahrs->matched_both_ways(); });
    recorded.push_back([&] { return usbl->matched_both_ways(); });
  }
  progress.watch(std::move(recorded));
  log_line("domain %d, vehicle %u: watching 5 topics%s%s%s%s%s", node.dds.domain_id,
           node.dds.vehicle_id, record_sensing ? " and the 5 sensing topics" : "",
           record_seabed ? " and the seabed's contact" : "", record_tether ? " and the tether" : "",
           opt.duration_s > 0 ? ", stopping at sim time " : "",
           opt.duration_s > 0 ? std::to_string(opt.duration_s).c_str() : "");

  const bool terminal = isatty(STDOUT_FILENO);
  const bool colour = terminal && std::getenv("NO_COLOR") == nullptr;
  if (terminal) std::fputs("\033[2J", stdout);
  const int ticks_per_line = std::max(1, static_cast<int>(display_hz + 0.5));  // plain: 1 line/s
  // In lockstep the end of the run is looked for more often than the display is drawn: the
  // container (or scripts/campaign) waits for this recorder, and a 5 Hz look cost up to 0.2 s
  // of a run that takes 0.15 s.
  // In real time a look every 1/kRealtimePollHz bounds how long a VOLATILE writer goes
  // unrecorded before its reader is added (monitor/record_reader.h).
  const double poll_hz = std::max(
      display_hz, node.clock == ClockMode::kLockstep ? kLockstepEndPollHz : kRealtimePollHz);
  const int polls_per_frame = std::max(1, static_cast<int>(poll_hz / display_hz + 0.5));
  const auto start = Clock::now();
  int exit_code = 0;
  int tick = 0;
  int poll = 0;
  PeriodicLoop loop(display_hz * polls_per_frame, node.shutdown, node.timer);
  loop.run([&] {
    // Once the state has reached the duration, the samples that answer the last states may
    // still be on their way: a recorder that falls behind in lockstep, or a lost sample that
    // waits for its repair, lags by more than a moment.
    if (record.finished() && record.drained(Clock::now())) return false;
    if (opt.timeout_s > 0.0 &&
        Clock::now() - start > std::chrono::duration<double>(opt.timeout_s)) {
      log_line("timed out after %.0f s of wall time %s", opt.timeout_s,
               record.running() ? "before the duration was reached"
                                : "with the plant still holding t = 0");
      exit_code = 1;
      return false;
    }
    state.add_volatile_reader_if_refused();
    wrench.add_volatile_reader_if_refused();
    thrust.add_volatile_reader_if_refused();
    disturbance.add_volatile_reader_if_refused();
    status.add_volatile_reader_if_refused();
    if (poll++ % polls_per_frame != 0) return true;
    MonitorSnapshot snap = record.snapshot();
    const int writers[kTopicCount] = {state.writers(), wrench.writers(), thrust.writers(),
                                      disturbance.writers(), status.writers()};
    for (int i = 0; i < kTopicCount && i < static_cast<int>(snap.topics.size()); ++i) {
      snap.topics[i].writers = writers[i];
    }
    if (terminal) {
      std::fputs(terminal_frame(render_dashboard(snap, colour)).c_str(), stdout);
      std::fflush(stdout);
    } else if (tick % ticks_per_line == 0) {
      std::printf("%s\n", render_line(snap).c_str());
      std::fflush(stdout);
    }
    ++tick;
    return true;
  });

  queue.stop();  // what has arrived is recorded; later samples are past the run
  progress.finish(record);
  if (const double wall = record.run_wall_s(); wall > 0.0) {
    log_line("the run's %.3f s of sim time took %.3f s of wall time (%.1fx real time)",
             opt.duration_s, wall, opt.duration_s / wall);
  }
  for (const std::string& line : record.continuity_report()) log_line("%s", line.c_str());
  if (!opt.mcap_path.empty()) {
    record.close_mcap();
    log_line("MCAP record written to %s", opt.mcap_path.c_str());
  }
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
  if (tether) {
    log_line("tether: dropped samples %llu", static_cast<unsigned long long>(tether->rejected()));
  }
  return exit_code;
}

}  // namespace rovsim
