// What rov_navigator does with its inputs, without DDS: the navigation filter
// (navigation/navigation_filter.h) fed by the sensor samples, answering the plant's states.
//
// Each plant state at sim time t is answered with the filter's estimate at t, after fusing every
// sensor sample that has arrived, in a fixed order: measurement time, then DVL, depth, AHRS,
// USBL (a sample measured before the newest fused one, such as a USBL fix 1 s late, is re-fused
// in time order by the filter). The same SensorTimeline as rov_sensors (sensors/sensor_sampler.h),
// advanced with the same running states, says how many samples of each sensor are out by t: in
// lockstep the navigator answers a state only when all of them are in (complete()), so the
// estimate does not depend on DDS timing. In real time it answers at once with what it has.
//
// Start: the filter is initialised at the first running state from that state's true η and ν
// with covariance diag(initial σ²) — a launch from a surveyed point, as a ROV's navigation is
// set up on deck; it then sees nothing but the sensors. Before that (the plant holding t = 0)
// each answer is that true state, initialized = false.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "common/config.h"
#include "navigation/navigation_filter.h"
#include "sensors/sensor_sampler.h"

namespace rovsim {

struct NavigatorConfig {
  double rate_hz = 200.0;    // [Hz] sim-time rate at which states are answered (= the paper's
                             //      state rate, config/paper/plant.yaml rates.state_hz)
  std::string sensors_file;  // the rov_sensors YAML it fuses (σ, rates, latencies)
  SensorsConfig sensors;
  NavigationConfig filter;  // σ matched to `sensors`; process noise and buffering from YAML
  // Initial 1σ at the first running state (see the top).
  Vector3d initial_position_sigma_m{0.1, 0.1, 0.05};  // [m] a surveyed launch: assumption
  Vector3d initial_attitude_sigma_rad{0.2 * M_PI / 180.0, 0.2 * M_PI / 180.0,
                                      2.0 * M_PI / 180.0};  // [rad] the AHRS's class: assumption
  double initial_velocity_sigma_m_s = 0.02;                 // [m/s] at rest or nearly: assumption
  double initial_rate_sigma_rad_s = 0.01;                   // [rad/s]: assumption
  double initial_gyro_bias_sigma_rad_s = 10.0 / 3600.0 * M_PI / 180.0;  // [rad/s] = the AHRS
                                                                        // in-run stability 10 °/h

  // Reads navigator.yaml: rate_hz, sensors_file, process_noise.*, max_step_s, max_delay_s,
  // history_capacity, initial_sigma.*. Errors name the file, the key and the value.
  static NavigatorConfig from_config(const ConfigNode& config);
  NavMatrix initial_covariance() const;
};

// Per sensor, how many samples (counted from the first) an answer fuses.
using SensorCounts = std::array<std::uint64_t, kSensorCount>;

class Navigator {
 public:
  explicit Navigator(const NavigatorConfig& config);

  // A plant state. Running states advance the sensor timeline (the first one starts the filter
  // from eta, nu); returns how many samples of each sensor are out by this state's time.
  SensorCounts on_state(double t, bool running, const Vector6d& eta, const Vector6d& nu);

  // Sensor samples as they arrive, in each sensor's order (queued; fused by answer()).
  void add(const DvlMeasurement& m);
  void add(const DepthMeasurement& m);
  void add(const AhrsMeasurement& m);
  void add(const UsblMeasurement& m);

  // All of `expected` has arrived.
  bool complete(const SensorCounts& expected) const;
  // Fuses the queued samples up to `expected` (or fewer, if not all arrived) and returns the
  // estimate at sim time t. Before the first running state: the true state it was given.
  NavState answer(double t, const SensorCounts& expected);
  const SensorCounts& received() const { return received_; }

  bool initialized() const { return filter_.initialized(); }
  const NavigationFilter& filter() const { return filter_; }
  const NavigatorConfig& config() const { return config_; }

 private:
  NavigatorConfig config_;
  NavigationFilter filter_;
  SensorTimeline timeline_;
  SensorCounts received_{};
  SensorCounts fused_{};  // taken out of the queues, fused or not
  std::deque<DvlMeasurement> dvl_;
  std::deque<DepthMeasurement> depth_;
  std::deque<AhrsMeasurement> ahrs_;
  std::deque<UsblMeasurement> usbl_;
  struct Queued {
    double time = 0.0;
    int sensor = 0;
    int index = 0;  // into its batch below
  };
  std::vector<Queued> order_;  // one answer's batch, reused
  std::vector<DvlMeasurement> dvl_batch_;
  std::vector<DepthMeasurement> depth_batch_;
  std::vector<AhrsMeasurement> ahrs_batch_;
  std::vector<UsblMeasurement> usbl_batch_;
  Vector6d eta_ = Vector6d::Zero();  // the true state while not started
  Vector6d nu_ = Vector6d::Zero();
};

}  // namespace rovsim
