// rov_navigator as a component; its contract (topics, keys, clock modes) is in navigator_node.h.
#include "navigation/navigator_node.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "common/log.h"
#include "common/periodic_loop.h"
#include "common/sim_schedule.h"
#include "common/topic_endpoints.h"
#include "navigation/navigator.h"

namespace rovsim {
namespace {

template <typename M, typename Sample>
void stamp_from(const Sample& s, M& m) {
  m.measurement_time = s.measurement_time();
  m.publish_time = s.sim_time();
  m.valid = s.valid();
}

Vector3d vector3(const std::array<double, 3>& a) {
  return Vector3d(a[0], a[1], a[2]);
}

class NavigatorNode {
 public:
  NavigatorNode(const NavigatorConfig& config, bool lockstep, DdsParticipant& participant)
      : navigator_(config),
        schedule_(config.rate_hz),
        lockstep_(lockstep),
        writer_(participant, topics::kNavState, TopicQos::kLoop) {}

  void on_state(const msg::VehicleState& s) {
    std::lock_guard<std::mutex> lock(mutex_);
    Vector6d eta;
    Vector6d nu;
    for (int i = 0; i < kDof; ++i) {
      eta[i] = s.eta()[i];
      nu[i] = s.nu()[i];
    }
    Pending p;
    p.seq = s.seq();
    p.t = s.sim_time();
    p.running = s.running();
    p.command_scale = s.command_scale();
    // A repeat of a state still waiting: answer it under the newer seq.
    if (!pending_.empty() && pending_.back().t == p.t && pending_.back().running == p.running) {
      pending_.back().seq = p.seq;
      pending_.back().command_scale = p.command_scale;
    } else {
      p.expected = navigator_.on_state(p.t, p.running, eta, nu);
      p.input_for = navigator_.input_needed_for();
      pending_.push_back(p);
    }
    drain();
  }

  void on(const msg::DvlSample& s) {
    DvlMeasurement m;
    stamp_from(s, m);
    m.velocity_body = vector3(s.velocity_body());
    m.altitude_m = s.altitude_m();
    add(m);
  }
  void on(const msg::DepthSample& s) {
    DepthMeasurement m;
    stamp_from(s, m);
    m.depth_m = s.depth_m();
    add(m);
  }
  void on(const msg::AhrsSample& s) {
    AhrsMeasurement m;
    stamp_from(s, m);
    m.euler = vector3(s.euler());
    m.angular_rate = vector3(s.angular_rate());
    add(m);
  }
  // In rov_sim a thrust command can arrive inside this node's own nav_state write (controller →
  // allocator → thrust_cmd delivered on the writing thread, which holds mutex_ in drain()): it is
  // queued in an inbox of its own, which drain() empties before each state; only a command on
  // another thread drains at once.
  void on(const msg::ThrusterCommand& s) {
    Thrust t;
    t.sim_time = s.sim_time();
    t.valid_until = s.valid_until();
    for (int i = 0; i < kDof; ++i) t.wrench[i] = s.achieved_wrench()[i];
    t.thrust.resize(static_cast<Eigen::Index>(s.thrust().size()));
    for (std::size_t i = 0; i < s.thrust().size(); ++i) t.thrust[i] = s.thrust()[i];
    {
      std::lock_guard<std::mutex> lock(inbox_mutex_);
      inbox_.push_back(t);
    }
    if (draining_thread_.load() == std::this_thread::get_id()) return;  // drain() takes it
    std::lock_guard<std::mutex> lock(mutex_);
    drain();
  }
  void on(const msg::AltimeterSample& s) {
    AltimeterMeasurement m;
    stamp_from(s, m);
    m.range_m = s.range_m();
    m.confidence_pct = s.confidence_pct();
    add(m);
  }
  void on(const msg::UsblSample& s) {
    UsblMeasurement m;
    stamp_from(s, m);
    m.position_ned = vector3(s.position_ned());
    m.slant_range_m = s.slant_range_m();
    m.sigma_m = s.sigma_m();
    add(m);
  }

  // Lockstep: whether every sensor topic has a writer matched. Until then a held state (t = 0)
  // is not answered, so sim time cannot start before the samples can reach this node (a
  // VOLATILE reader in rov_sim would lose the first ones).
  void set_sensors_matched(std::function<bool()> matched) { sensors_matched_ = std::move(matched); }

  std::uint64_t answers() const { return answers_; }
  std::size_t waiting() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return pending_.size();
  }
  NavigationStats stats() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return navigator_.filter().stats();
  }

 private:
  struct Pending {
    std::uint64_t seq = 0;
    double t = 0.0;
    bool running = false;
    double command_scale = 1.0;
    SensorCounts expected{};
    double input_for = 0.0;  // the answer needs the thrust acting from this sim time on
  };

  template <typename M>
  void add(const M& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    navigator_.add(m);
    drain();
  }

  struct Thrust {
    double sim_time = 0.0;
    double valid_until = 0.0;
    Vector6d wrench = Vector6d::Zero();
    ThrustVector thrust;
  };

  void take_inbox() {
    std::lock_guard<std::mutex> lock(inbox_mutex_);
    for (const Thrust& t : inbox_)
      navigator_.add_thrust(t.sim_time, t.valid_until, t.thrust, t.wrench);
    inbox_.clear();
  }

  // Answers the waiting states, oldest first, as far as their samples are in.
  void drain() {
    draining_thread_.store(std::this_thread::get_id());
    drain_pending();
    draining_thread_.store(std::thread::id());
  }
  void drain_pending() {
    for (;;) {
      take_inbox();
      if (pending_.empty()) return;
      const Pending& p = pending_.front();
      if (!p.running && lockstep_ && sensors_matched_ && !sensors_matched_()) {
        pending_.pop_front();  // the plant holds t = 0 and publishes it again
        continue;
      }
      const bool ready = !p.running || !lockstep_ ||
                         (navigator_.complete(p.expected) && navigator_.input_ready(p.input_for));
      if (!ready) return;
      answer(p);
      pending_.pop_front();
    }
  }

  void answer(const Pending& p) {
    if (!p.running) {
      // While the plant holds t = 0: the state itself, every time.
      publish(navigator_.answer(p.t, navigator_.received()), p);
      return;
    }
    const SensorCounts& take = lockstep_ ? p.expected : navigator_.received();
    if (schedule_.due(p.t)) {
      publish(navigator_.answer(p.t, take), p);
    } else if (answered_ && last_.sim_time() == p.t) {
      last_.state_seq(p.seq);
      writer_.write(last_);
    }
  }

  void publish(const NavState& e, const Pending& p) {
    if (p.running && !run_started_) {
      run_started_ = true;
      writer_.restart_sequence();
    }
    msg::NavState& out = last_;
    out.sim_time(p.t);
    out.state_seq(p.seq);
    for (int i = 0; i < kDof; ++i) {
      out.eta()[i] = e.eta[i];
      out.nu()[i] = e.nu[i];
    }
    for (int i = 0; i < 3; ++i) out.gyro_bias()[i] = e.gyro_bias[i];
    for (int i = 0; i < 12; ++i) {
      for (int j = 0; j < 12; ++j) out.covariance()[12 * i + j] = e.covariance(i, j);
      out.sigma()[i] = std::sqrt(std::max(e.covariance(i, i), 0.0));
    }
    const NavigationStats& stats = navigator_.filter().stats();
    out.last_fused_time(navigator_.filter().time());
    out.fused(stats.fused);
    out.late(stats.late);
    out.too_late(stats.too_late);
    out.invalid(stats.invalid);
    out.command_scale(p.command_scale);
    out.running(p.running);
    out.initialized(navigator_.initialized());
    const std::optional<double> altitude = navigator_.altitude(p.t);
    out.altitude_m(altitude.value_or(0.0));
    out.altitude_valid(altitude.has_value());
    writer_.write(out);
    answered_ = true;
    ++answers_;
  }

  Navigator navigator_;
  SimSchedule schedule_;
  bool lockstep_;
  std::deque<Pending> pending_;
  msg::NavState last_;
  bool answered_ = false;
  bool run_started_ = false;
  std::uint64_t answers_ = 0;
  std::function<bool()> sensors_matched_;
  TopicWriter<msg::NavStatePubSubType> writer_;
  mutable std::mutex mutex_;
  std::mutex inbox_mutex_;
  std::vector<Thrust> inbox_;  // thrust commands not yet given the filter
  std::atomic<std::thread::id> draining_thread_{std::thread::id()};  // the one in drain(), if any
};

int run(NodeContext& node) {
  const NavigatorConfig config = NavigatorConfig::from_config(node.config);
  node.config.reject_unknown_keys();

  DdsParticipant participant(node.dds, node.name);
  NavigatorNode navigator(config, node.clock == ClockMode::kLockstep, participant);
  // KEEP_ALL everywhere: every state and every sample, in each writer's order.
  TopicReader<msg::DvlSamplePubSubType> dvl_reader(
      participant, topics::kDvl, TopicQos::kRecord,
      [&](const msg::DvlSample& s) { navigator.on(s); });
  TopicReader<msg::DepthSamplePubSubType> depth_reader(
      participant, topics::kDepth, TopicQos::kRecord,
      [&](const msg::DepthSample& s) { navigator.on(s); });
  TopicReader<msg::AhrsSamplePubSubType> ahrs_reader(
      participant, topics::kAhrs, TopicQos::kRecord,
      [&](const msg::AhrsSample& s) { navigator.on(s); });
  TopicReader<msg::UsblSamplePubSubType> usbl_reader(
      participant, topics::kUsbl, TopicQos::kRecord,
      [&](const msg::UsblSample& s) { navigator.on(s); });
  // The altimeter, when it is the altitude's source (navigator.yaml altitude_source).
  std::unique_ptr<TopicReader<msg::AltimeterSamplePubSubType>> altimeter_reader;
  if (config.altitude_source == NavigatorConfig::AltitudeSource::kAltimeter) {
    altimeter_reader = std::make_unique<TopicReader<msg::AltimeterSamplePubSubType>>(
        participant, topics::kAltimeter, TopicQos::kRecord,
        [&](const msg::AltimeterSample& s) { navigator.on(s); });
  }
  navigator.set_sensors_matched([&] {
    return dvl_reader.matched() > 0 && depth_reader.matched() > 0 && ahrs_reader.matched() > 0 &&
           usbl_reader.matched() > 0 && (!altimeter_reader || altimeter_reader->matched() > 0);
  });
  // The vehicle model's input: what the allocator commanded (KEEP_ALL: every one, in order).
  std::unique_ptr<TopicReader<msg::ThrusterCommandPubSubType>> thrust_reader;
  if (config.filter.use_vehicle_model) {
    thrust_reader = std::make_unique<TopicReader<msg::ThrusterCommandPubSubType>>(
        participant, topics::kThrustCommand, TopicQos::kRecord,
        [&](const msg::ThrusterCommand& s) { navigator.on(s); });
  }
  TopicReader<msg::VehicleStatePubSubType> state_reader(
      participant, topics::kState, TopicQos::kRecord,
      [&](const msg::VehicleState& s) { navigator.on_state(s); });
  log_line("domain %d, vehicle %u: EKF, %.0f Hz, sensors from %s, prediction %s, %s clock%s",
           node.dds.domain_id, node.dds.vehicle_id, config.rate_hz, config.sensors_file.c_str(),
           config.filter.use_vehicle_model
               ? ("by the vehicle model of " + config.vehicle_file + " and thrust_cmd").c_str()
               : "at constant velocity",
           to_string(node.clock), altimeter_reader ? "; altitude from the altimeter" : "");

  auto next_wait_message = std::chrono::steady_clock::now();
  PeriodicLoop loop(10.0, node.shutdown, node.timer);
  loop.run([&] {
    if (state_reader.accepted() == 0 && std::chrono::steady_clock::now() >= next_wait_message) {
      log_line("waiting for %s", topics::kState);
      next_wait_message += std::chrono::seconds(5);
    }
    return true;
  });
  const NavigationStats stats = navigator.stats();
  log_line(
      "stopped: %llu estimates, %zu states unanswered; fused %llu samples (%llu late, %llu "
      "re-fused), %llu too late, %llu lost; dropped samples: state %llu, dvl %llu, depth %llu, "
      "ahrs %llu, usbl %llu",
      static_cast<unsigned long long>(navigator.answers()), navigator.waiting(),
      static_cast<unsigned long long>(stats.fused), static_cast<unsigned long long>(stats.late),
      static_cast<unsigned long long>(stats.reprocessed),
      static_cast<unsigned long long>(stats.too_late),
      static_cast<unsigned long long>(stats.invalid),
      static_cast<unsigned long long>(state_reader.rejected()),
      static_cast<unsigned long long>(dvl_reader.rejected()),
      static_cast<unsigned long long>(depth_reader.rejected()),
      static_cast<unsigned long long>(ahrs_reader.rejected()),
      static_cast<unsigned long long>(usbl_reader.rejected()));
  return 0;
}

}  // namespace

NodeSpec navigator_node() {
  return {"rov_navigator",
          "navigation filter (EKF) fusing DVL, depth, AHRS and USBL",
          {},
          run,
          {topics::kNavState}};
}

}  // namespace rovsim
