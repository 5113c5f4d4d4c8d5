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
// Start (start: measurements, the default): the filter is initialised at the first running
// state from a launch guess (initial_guess: where the pilot says the vehicle is, and level, its
// heading unknown) with initial_sigma wide enough to say how little that is known (default
// σ 10 m horizontally, 2 m in depth, 10° in roll and pitch, 180° in heading, 0.5 m/s, 0.05
// rad/s); with a prior that wide the first samples decide (Kalman gain ≈ 1): the first AHRS
// sample (t + 5 ms) sets the attitude and rates, the first depth sample (+ 20 ms) the depth, the
// first USBL fix (measured at the start, in 1 s later) x and y, the DVL (when locked) the
// velocity. start: truth instead starts from the first running state's true η and ν (a
// surveyed launch, as before). Before the first running state (the plant holding t = 0, the
// vehicle on deck) each answer is that true state, initialized = false.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "common/config.h"
#include "navigation/navigation_filter.h"
#include "sensors/altimeter_model.h"
#include "sensors/noise.h"
#include "sensors/sensor_sampler.h"
#include "vehicle/thruster_dynamics.h"

namespace rovsim {

struct NavigatorConfig {
  double rate_hz = 200.0;    // [Hz] sim-time rate at which states are answered (= the paper's
                             //      state rate, config/paper/plant.yaml rates.state_hz)
  std::string sensors_file;  // the rov_sensors YAML it fuses (σ, rates, latencies)
  SensorsConfig sensors;
  NavigationConfig filter;  // σ matched to `sensors`; process noise and buffering from YAML
  // prediction: vehicle_model → filter.use_vehicle_model with vehicle_file's body; the inputs
  // are the allocator's achieved wrenches (rovsim/thrust_cmd).
  std::string vehicle_file;
  // With the vehicle model: the layout's B and each thruster's dynamics (vehicle_file), so that
  // the input is what the thrusters deliver for the commands (empty dynamics: all ideal, and the
  // input is the allocator's achieved wrench itself).
  ConfigurationMatrix configuration;
  std::vector<ThrusterDynamicsParams> thruster_dynamics;
  // Start (see the top): from the measurements (a guess and a wide σ) or from the true state.
  bool start_from_truth = false;
  Vector3d initial_guess_position_m = Vector3d::Zero();  // [m] NED launch point
  Vector3d initial_guess_euler_rad = Vector3d::Zero();   // [rad] level, heading 0
  // Initial 1σ at the first running state: of the guess, or of the true state.
  Vector3d initial_position_sigma_m{10.0, 10.0, 2.0};  // [m] launch point within 10 m: assumption
  Vector3d initial_attitude_sigma_rad{10.0 * M_PI / 180.0, 10.0 * M_PI / 180.0,
                                      M_PI};  // [rad] level within 10°, heading unknown
  double initial_velocity_sigma_m_s = 0.5;    // [m/s] a ROV's cruise speed: assumption
  double initial_rate_sigma_rad_s = 0.05;     // [rad/s] ≈ 3 °/s: assumption
  double initial_current_sigma_m_s = 0.3;     // [m/s] north, east: a ROV's site current: assumption
  double initial_gyro_bias_sigma_rad_s = 10.0 / 3600.0 * M_PI / 180.0;  // [rad/s] = the AHRS
                                                                        // in-run stability 10 °/h
  // Altitude (issue 29): a DVL altitude older than this (by measurement time) is no estimate.
  // Two DVL periods at 8 Hz plus its latency would be 0.35 s; 1 s rides out a short dropout.
  double altitude_max_age_s = 1.0;
  // Where the altitude comes from: the DVL's beams (their mean vertical range), or the
  // altimeter's range (sensors.yaml altimeter, which must be enabled), made vertical by the
  // estimated attitude (altimeter_altitude()). With the altimeter, a lockstep answer waits for
  // its samples too.
  enum class AltitudeSource { kDvl, kAltimeter };
  AltitudeSource altitude_source = AltitudeSource::kDvl;

  // Reads navigator.yaml: rate_hz, sensors_file, prediction, vehicle_file, process_noise.*,
  // start, initial_guess.*,
  // max_step_s, max_delay_s, history_capacity, initial_sigma.*. Errors name the file, the key
  // and the value.
  static NavigatorConfig from_config(const ConfigNode& config);
  NavMatrix initial_covariance() const;
};

// Per sensor, how many samples (counted from the first) an answer fuses: the timeline's four
// (SensorId), then the altimeter's (0 unless altitude_source is the altimeter).
constexpr int kAltimeterCount = kSensorCount;
using SensorCounts = std::array<std::uint64_t, kSensorCount + 1>;

// The altitude an altimeter's range says (sensors/altimeter_model.h: the nearest echo within a
// cone of full width `beam_width_rad` about the body's z axis) with the body tilted by φ, θ: on a
// flat seabed the nearest point is straight below while the vertical is inside the cone (tilt
// ≤ half the width: the range is the altitude), and on the cone's edge beyond, at tilt − half
// the width from the vertical: altitude = range · cos(max(0, tilt − width/2)),
// cos tilt = cos φ cos θ.
double altimeter_altitude(double range_m, double roll, double pitch, double beam_width_rad);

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
  void add(const AltimeterMeasurement& m);  // taken with altitude_source: altimeter only

  // The allocator's command (vehicle model only), acting from sim_time until valid_until (the
  // controller's next command): ideal thrusters deliver `thrust` at once, and the input is its
  // achieved wrench B·f; with thruster dynamics each thruster's output is followed as the plant
  // does (vehicle/thruster_dynamics.h) and the input is B times its mean over the hold
  // (Simpson's rule on its start, middle and end, the plant's RK4 stages).
  void add_thrust(double sim_time, double valid_until, const ThrustVector& thrust,
                  const Vector6d& achieved_wrench);
  // The previous running state's sim time, as of the last on_state (−∞ before a second running
  // state): the answer to the last state needs the input acting from then on.
  double input_needed_for() const { return input_needed_for_; }
  // The input acting from sim time t on has arrived (always, without the vehicle model): the
  // newest thrust command is meant for t (sim_time <= t < valid_until) or newer.
  bool input_ready(double t) const;

  // All of `expected` has arrived.
  bool complete(const SensorCounts& expected) const;
  // Fuses the queued samples up to `expected` (or fewer, if not all arrived) and returns the
  // estimate at sim time t. Before the first running state: the true state it was given.
  NavState answer(double t, const SensorCounts& expected);
  const SensorCounts& received() const { return received_; }

  bool initialized() const { return filter_.initialized(); }
  const NavigationFilter& filter() const { return filter_; }
  const NavigatorConfig& config() const { return config_; }

  // The altitude above the seabed at sim time t [m], from the newest valid DVL sample fused by
  // answer() (its altitude_m: the beams' with a seabed, bottom_lock's plane without), carried to
  // t with the estimate's vertical speed: â(t) = a_k − ż̂ (t − t_k), ż̂ = (R(η̂) ν̂)_z. Nothing
  // when there is none, or it is older than altitude_max_age_s. Call after answer(t).
  std::optional<double> altitude(double t) const;

 private:
  bool have_altitude_ = false;
  double altitude_measured_m_ = 0.0;
  double altitude_time_ = 0.0;
  double vertical_speed_ = 0.0;      // [m/s] ż̂ of the last answer
  double roll_ = 0.0, pitch_ = 0.0;  // [rad] φ̂, θ̂ of the last answer
  // The altimeter's samples as rov_sensors publishes them (sensors/sensor_sampler.cpp: a
  // schedule of its own at altimeter.rate_hz, latency_s late, a repeated state not a new one).
  bool use_altimeter_ = false;
  SampleSchedule altimeter_schedule_;
  std::deque<double> altimeter_pending_;  // publish times
  std::uint64_t altimeter_published_ = 0;
  double last_altimeter_t_ = 0.0;
  bool altimeter_started_ = false;
  std::deque<AltimeterMeasurement> altimeter_;
  std::vector<AltimeterMeasurement> altimeter_batch_;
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
  double previous_running_t_ = -std::numeric_limits<double>::infinity();
  double input_needed_for_ = -std::numeric_limits<double>::infinity();
  std::vector<ThrusterDynamics> thrusters_;  // empty: ideal
  bool have_thrust_ = false;
  double thrust_time_ = 0.0;
  double thrust_valid_until_ = 0.0;
  Vector6d eta_ = Vector6d::Zero();  // the true state while not started
  Vector6d nu_ = Vector6d::Zero();
};

}  // namespace rovsim
