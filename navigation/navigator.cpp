#include "navigation/navigator.h"

#include <algorithm>
#include <cmath>

#include "common/frames.h"
#include "vehicle/vehicle_file.h"

namespace rovsim {

namespace {

constexpr double kDegToRad = M_PI / 180.0;

Vector3d read_vector(const ConfigNode& c, const std::string& key, const Vector3d& d, double scale) {
  const Vector3d v = c.get(key, Vector3d(d / scale)) * scale;
  for (int i = 0; i < 3; ++i) {
    if (!(v[i] >= 0.0) || !std::isfinite(v[i])) {
      c.fail(key, "every component must be a finite number >= 0");
    }
  }
  return v;
}

}  // namespace

NavigatorConfig NavigatorConfig::from_config(const ConfigNode& config) {
  NavigatorConfig c;
  c.rate_hz = config.get_rate_hz("rate_hz", c.rate_hz, kMaxStateHz);
  c.sensors_file = config.resolve_path("sensors_file", "sensors.yaml");
  const ConfigNode sensors = ConfigNode::load_file(c.sensors_file);
  c.sensors = SensorsConfig::from_config(sensors);
  // sensors.yaml is rov_sensors's file: the navigator reads what it needs and leaves the rest.
  const NavigationConfig defaults;
  c.filter = NavigationConfig::matched_to(c.sensors);
  c.filter.use_vehicle_model =
      config.get_choice("prediction", "constant_velocity",
                        {"constant_velocity", "vehicle_model"}) == "vehicle_model";
  if (c.filter.use_vehicle_model) {
    c.vehicle_file = config.resolve_path("vehicle_file", "vehicle.yaml");
    const VehicleDescription vehicle = VehicleDescription::load(c.vehicle_file);
    c.filter.vehicle = vehicle.body;
    c.configuration = vehicle.layout.configuration_matrix();
    c.thruster_dynamics = vehicle.thruster_dynamics;
  } else if (config.has("vehicle_file")) {
    config.fail("vehicle_file", "is read only with prediction: vehicle_model");
  }
  const ConfigNode noise = config.section("process_noise");
  c.filter.accel_noise = read_vector(noise, "accel_m_s2_per_sqrt_hz", defaults.accel_noise, 1.0);
  c.filter.angular_accel_noise =
      read_vector(noise, "angular_accel_rad_s2_per_sqrt_hz", defaults.angular_accel_noise, 1.0);
  c.filter.current_walk = noise.get_non_negative("current_m_s_per_sqrt_s", defaults.current_walk);
  c.filter.max_step_s = config.get_in_range("max_step_s", defaults.max_step_s, 1e-4, 0.1);
  c.filter.max_delay_s = config.get_in_range("max_delay_s", defaults.max_delay_s, 0.0, 60.0);
  c.filter.history_capacity = config.get("history_capacity", defaults.history_capacity);
  if (c.filter.history_capacity < 16 || c.filter.history_capacity > 100000) {
    config.fail("history_capacity",
                "must be in [16, 100000], got " + std::to_string(c.filter.history_capacity));
  }
  c.start_from_truth =
      config.get_choice("start", "measurements", {"measurements", "truth"}) == "truth";
  const ConfigNode guess = config.section("initial_guess");
  c.initial_guess_position_m = guess.get("position_m", c.initial_guess_position_m);
  c.initial_guess_euler_rad =
      guess.get("euler_deg", Vector3d(c.initial_guess_euler_rad / kDegToRad)) * kDegToRad;
  if (!c.initial_guess_position_m.allFinite() || !c.initial_guess_euler_rad.allFinite()) {
    guess.fail("position_m", "position_m and euler_deg must be finite numbers");
  }
  const ConfigNode init = config.section("initial_sigma");
  c.initial_position_sigma_m = read_vector(init, "position_m", c.initial_position_sigma_m, 1.0);
  c.initial_attitude_sigma_rad =
      read_vector(init, "attitude_deg", c.initial_attitude_sigma_rad, kDegToRad);
  c.initial_velocity_sigma_m_s =
      init.get_non_negative("velocity_m_s", c.initial_velocity_sigma_m_s);
  c.initial_rate_sigma_rad_s = init.get_non_negative("rate_rad_s", c.initial_rate_sigma_rad_s);
  c.initial_current_sigma_m_s = init.get_non_negative("current_m_s", c.initial_current_sigma_m_s);
  c.initial_gyro_bias_sigma_rad_s =
      init.get_non_negative("gyro_bias_deg_s", c.initial_gyro_bias_sigma_rad_s / kDegToRad) *
      kDegToRad;
  c.altitude_max_age_s = config.get_positive("altitude_max_age_s", c.altitude_max_age_s);
  if (config.get_choice("altitude_source", "dvl", {"dvl", "altimeter"}) == "altimeter") {
    if (!c.sensors.altimeter.enabled || !c.sensors.seabed) {
      config.fail("altitude_source", "altimeter needs the altimeter on in " + c.sensors_file +
                                         " (altimeter.enabled: true, with a seabed_file)");
    }
    c.altitude_source = NavigatorConfig::AltitudeSource::kAltimeter;
  }
  return c;
}

NavMatrix NavigatorConfig::initial_covariance() const {
  NavVector sigma;
  sigma << initial_position_sigma_m, initial_attitude_sigma_rad,
      Vector3d::Constant(initial_velocity_sigma_m_s), Vector3d::Constant(initial_rate_sigma_rad_s),
      Vector3d::Constant(initial_gyro_bias_sigma_rad_s),
      Eigen::Vector2d::Constant(initial_current_sigma_m_s);
  // A variance of exactly 0 would make the filter ignore a sensor for ever: floor at 1e-12.
  NavVector variance = sigma.cwiseProduct(sigma).cwiseMax(1e-12);
  return variance.asDiagonal();
}

double altimeter_altitude(double range_m, double roll, double pitch, double beam_width_rad) {
  const double tilt = std::acos(std::clamp(std::cos(roll) * std::cos(pitch), -1.0, 1.0));
  return range_m * std::cos(std::max(0.0, tilt - 0.5 * beam_width_rad));
}

Navigator::Navigator(const NavigatorConfig& config)
    : use_altimeter_(config.altitude_source == NavigatorConfig::AltitudeSource::kAltimeter),
      altimeter_schedule_(config.sensors.altimeter.rate_hz),
      config_(config),
      filter_(config.filter),
      timeline_(config.sensors) {
  bool ideal = true;
  for (const ThrusterDynamicsParams& p : config.thruster_dynamics) ideal = ideal && p.ideal();
  if (!ideal) {
    for (const ThrusterDynamicsParams& p : config.thruster_dynamics) thrusters_.emplace_back(p);
  }
}

SensorCounts Navigator::on_state(double t, bool running, const Vector6d& eta, const Vector6d& nu) {
  if (!running) {
    if (!filter_.initialized()) {
      eta_ = eta;
      nu_ = nu;
    }
  } else {
    if (!filter_.initialized()) {
      if (config_.start_from_truth) {
        filter_.initialize(t, eta, nu, Vector3d::Zero(), config_.initial_covariance());
      } else {
        Vector6d guess;
        guess << config_.initial_guess_position_m, config_.initial_guess_euler_rad;
        filter_.initialize(t, guess, Vector6d::Zero(), Vector3d::Zero(),
                           config_.initial_covariance());
      }
    }
    timeline_.advance(t);
    constexpr double kSlackS = 1e-9;  // as the sampler's
    if (use_altimeter_ && !(altimeter_started_ && t <= last_altimeter_t_ + kSlackS)) {
      altimeter_started_ = true;
      last_altimeter_t_ = t;
      if (altimeter_schedule_.due(t)) {
        altimeter_schedule_.consume(t);
        altimeter_pending_.push_back(t + config_.sensors.altimeter.latency_s);
      }
      while (!altimeter_pending_.empty() && altimeter_pending_.front() <= t + kSlackS) {
        altimeter_pending_.pop_front();
        ++altimeter_published_;
      }
    }
    if (t != previous_running_t_) {  // not a repeat of the same state
      input_needed_for_ = previous_running_t_;
      previous_running_t_ = t;
    }
  }
  SensorCounts out;
  for (int s = 0; s < kSensorCount; ++s) out[s] = timeline_.published(static_cast<SensorId>(s));
  out[kAltimeterCount] = altimeter_published_;
  return out;
}

void Navigator::add(const DvlMeasurement& m) {
  ++received_[static_cast<int>(SensorId::kDvl)];
  dvl_.push_back(m);
}
void Navigator::add(const DepthMeasurement& m) {
  ++received_[static_cast<int>(SensorId::kDepth)];
  depth_.push_back(m);
}
void Navigator::add(const AhrsMeasurement& m) {
  ++received_[static_cast<int>(SensorId::kAhrs)];
  ahrs_.push_back(m);
}
void Navigator::add(const UsblMeasurement& m) {
  ++received_[static_cast<int>(SensorId::kUsbl)];
  usbl_.push_back(m);
}
void Navigator::add(const AltimeterMeasurement& m) {
  if (!use_altimeter_) return;
  ++received_[kAltimeterCount];
  altimeter_.push_back(m);
}

void Navigator::add_thrust(double sim_time, double valid_until, const ThrustVector& thrust,
                           const Vector6d& achieved_wrench) {
  const bool repeat = have_thrust_ && sim_time == thrust_time_;
  have_thrust_ = true;
  thrust_time_ = sim_time;
  thrust_valid_until_ = valid_until;
  const int n = static_cast<int>(thrusters_.size());
  if (n == 0 || n != thrust.size() || config_.configuration.cols() != n) {
    filter_.set_input(sim_time, achieved_wrench);
    return;
  }
  if (repeat) return;  // the same command again: its input is set, the outputs advanced
  const double h = std::max(valid_until - sim_time, 0.0);
  ThrustVector mean(n);
  for (int i = 0; i < n; ++i) {
    const double c = thrust[i];
    mean[i] = (thrusters_[i].output_at(c, 0.0) + 4.0 * thrusters_[i].output_at(c, 0.5 * h) +
               thrusters_[i].output_at(c, h)) /
              6.0;
    thrusters_[i].advance(c, h);
  }
  filter_.set_input(sim_time, config_.configuration * mean);
}

bool Navigator::input_ready(double t) const {
  if (!config_.filter.use_vehicle_model || !std::isfinite(t)) return true;
  constexpr double kTimeEps = 1e-9;  // [s] (the plant's loop_timeliness uses the same test)
  return have_thrust_ && (thrust_time_ > t + kTimeEps || thrust_valid_until_ > t + kTimeEps);
}

bool Navigator::complete(const SensorCounts& expected) const {
  for (int s = 0; s <= kAltimeterCount; ++s) {
    if (received_[s] < expected[s]) return false;
  }
  return true;
}

namespace {

// Moves samples from `queue` into `batch` until `fused` reaches `expected`.
template <typename M>
void take_batch(std::deque<M>& queue, std::uint64_t expected, std::uint64_t& fused,
                std::vector<M>& batch) {
  batch.clear();
  while (fused < expected && !queue.empty()) {
    batch.push_back(queue.front());
    queue.pop_front();
    ++fused;
  }
}

}  // namespace

NavState Navigator::answer(double t, const SensorCounts& expected) {
  const auto index = [](SensorId s) { return static_cast<int>(s); };
  take_batch(dvl_, expected[index(SensorId::kDvl)], fused_[index(SensorId::kDvl)], dvl_batch_);
  take_batch(depth_, expected[index(SensorId::kDepth)], fused_[index(SensorId::kDepth)],
             depth_batch_);
  take_batch(ahrs_, expected[index(SensorId::kAhrs)], fused_[index(SensorId::kAhrs)], ahrs_batch_);
  take_batch(usbl_, expected[index(SensorId::kUsbl)], fused_[index(SensorId::kUsbl)], usbl_batch_);
  take_batch(altimeter_, expected[kAltimeterCount], fused_[kAltimeterCount], altimeter_batch_);
  if (!filter_.initialized()) {
    NavState s;
    s.t = t;
    s.eta = eta_;
    s.nu = nu_;
    s.full_covariance = config_.initial_covariance();
    s.covariance = s.full_covariance.topLeftCorner<12, 12>();
    return s;
  }
  order_.clear();
  for (std::size_t i = 0; i < dvl_batch_.size(); ++i) {
    order_.push_back({dvl_batch_[i].measurement_time, index(SensorId::kDvl), static_cast<int>(i)});
  }
  for (std::size_t i = 0; i < depth_batch_.size(); ++i) {
    order_.push_back(
        {depth_batch_[i].measurement_time, index(SensorId::kDepth), static_cast<int>(i)});
  }
  for (std::size_t i = 0; i < ahrs_batch_.size(); ++i) {
    order_.push_back(
        {ahrs_batch_[i].measurement_time, index(SensorId::kAhrs), static_cast<int>(i)});
  }
  for (std::size_t i = 0; i < usbl_batch_.size(); ++i) {
    order_.push_back(
        {usbl_batch_[i].measurement_time, index(SensorId::kUsbl), static_cast<int>(i)});
  }
  for (std::size_t i = 0; i < altimeter_batch_.size(); ++i) {
    order_.push_back({altimeter_batch_[i].measurement_time, kAltimeterCount, static_cast<int>(i)});
  }
  std::stable_sort(order_.begin(), order_.end(), [](const Queued& a, const Queued& b) {
    if (a.time != b.time) return a.time < b.time;
    return a.sensor < b.sensor;
  });
  for (const Queued& q : order_) {
    if (q.sensor == kAltimeterCount) {  // the altitude's source, not the filter's
      const AltimeterMeasurement& m = altimeter_batch_[q.index];
      if (m.valid && m.range_m > 0.0 && std::isfinite(m.range_m) &&
          (!have_altitude_ || m.measurement_time >= altitude_time_)) {
        have_altitude_ = true;
        altitude_measured_m_ = m.range_m;  // made vertical by altitude()
        altitude_time_ = m.measurement_time;
      }
      continue;
    }
    switch (static_cast<SensorId>(q.sensor)) {
      case SensorId::kDvl:
        filter_.add(dvl_batch_[q.index]);
        if (!use_altimeter_ && dvl_batch_[q.index].valid && dvl_batch_[q.index].altitude_m > 0.0 &&
            (!have_altitude_ || dvl_batch_[q.index].measurement_time >= altitude_time_)) {
          have_altitude_ = true;
          altitude_measured_m_ = dvl_batch_[q.index].altitude_m;
          altitude_time_ = dvl_batch_[q.index].measurement_time;
        }
        break;
      case SensorId::kDepth:
        filter_.add(depth_batch_[q.index]);
        break;
      case SensorId::kAhrs:
        filter_.add(ahrs_batch_[q.index]);
        break;
      case SensorId::kUsbl:
        filter_.add(usbl_batch_[q.index]);
        break;
    }
  }
  const NavState estimate = filter_.estimate(std::max(t, filter_.time()));
  vertical_speed_ = (rotation_from_euler(estimate.eta.segment<3>(3)) * estimate.nu.head<3>()).z();
  roll_ = estimate.eta[3];
  pitch_ = estimate.eta[4];
  return estimate;
}

std::optional<double> Navigator::altitude(double t) const {
  if (!have_altitude_ || t - altitude_time_ > config_.altitude_max_age_s) return std::nullopt;
  const double measured =
      use_altimeter_ ? altimeter_altitude(altitude_measured_m_, roll_, pitch_,
                                          config_.sensors.altimeter.beam_width_deg * M_PI / 180.0)
                     : altitude_measured_m_;
  return measured - vertical_speed_ * (t - altitude_time_);
}

}  // namespace rovsim
