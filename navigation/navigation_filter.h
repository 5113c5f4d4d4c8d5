// Navigation filter: fuses DVL, depth, AHRS and USBL samples into η, ν and a covariance.
//
// Method: an extended Kalman filter on a 17-state model, with out-of-sequence measurements
// handled by buffering and re-processing.
//
//   x = [p (3), Θ (3), v (3), ω (3), b_g (3), c (2)]
//       p NED position [m], Θ = (φ, θ, ψ) [rad], v body velocity over ground [m/s], ω body rate
//       [rad/s], b_g gyro bias [rad/s], c the water current's north and east velocity [m/s];
//       η = [p, Θ], ν = [v, ω].
//   ṗ = R(Θ) v,  Θ̇ = T(Θ) ω,  ḃ_g = w_b,  ċ = w_c                 (DESIGN.md §2 kinematics)
//   ν̇ = [w_a; w_α]                          prediction: constant velocity (no vehicle model;
//                                            c is then unused and stays at its prior), or
//   ν̇ = M⁻¹ (τ(t) − n(ν, ν_r, Θ)) + [w_a; w_α],  ν_r = ν − [R(Θ)ᵀ (c_N, c_E, 0); 0]
//        prediction: vehicle model (Fossen's eq. 2, the vehicle file's M, C, D, g;
//        vehicle/vehicle_model.h), τ(t) the wrench the thrusters were commanded (set_input: the
//        allocator's achieved wrench B·f, held from its sim time to the next). The current is a
//        state because the model's damping acts on ν_r: a DVL measures ν over ground, so the
//        difference between the model's and the DVL's acceleration makes c observable.
//   w_a, w_α, w_b, w_c white with spectral densities accel_noise², angular_accel_noise²,
//   gyro_bias_walk², current_walk² (per axis): with the vehicle model, the acceleration the
//   model does not explain (the disturbance force, model error); without it, the vehicle's whole
//   acceleration.
//   Measurements, all linear in x:  DVL z = v;  depth z = p_z;  AHRS attitude z = Θ (angle
//   innovations wrapped);  AHRS gyro z = ω + b_g;  USBL z = p.  R = σ² + q²/12 (q: quantisation).
//
// Why this filter:
// - The only nonlinearity is the kinematics J(η) in the prediction; every measurement is linear,
//   so an EKF's linearisation error is confined to the propagation, which runs in steps of at
//   most max_step_s with F = I + A h + A² h²/2 and Q from Van Loan's second-order series. With
//   the AHRS measuring Θ at 50 Hz to 0.1–1°, the attitude is never uncertain enough for that
//   linearisation to matter: a UKF or particle filter would cost more and give nothing.
// - The state is η and ν themselves (what nav_state publishes), not an error state around an IMU
//   strap-down: the sensor set has no accelerometer. What predicts ν between DVL pings (and,
//   without bottom lock, between USBL fixes 1 s apart) is the vehicle's own model driven by the
//   thrust it commanded: on the paper's closed loop the thrust accelerates the vehicle at
//   1.6 m/s² RMS in surge, which a constant-velocity model can only call noise (docs/sensing.md).
//   The gyro bias is a state because the AHRS's rates have a bias walk and the attitude
//   measurements make it observable (gyro vs. Θ̇).
// - Euler angles are kept (as the rest of rovsim does): they are singular at θ = ±90°, far from
//   a ROV's attitude envelope.
//
// Late measurements: every fused measurement is kept in a history (fixed capacity) together with
// the state and covariance before it. A measurement older than the newest fused one is inserted
// in time order and everything after it is re-fused from the stored prior, so the result equals
// in-order processing exactly. A measurement older than max_delay_s behind the newest, or older
// than the history, is not fused (counted in stats().too_late). Missing (invalid) samples are
// not fused. The filter never reads a clock: every time is the sample's measurement_time or the
// caller's request.
#pragma once

#include <cstdint>
#include <vector>

#include "common/types.h"
#include "sensors/sensor_models.h"
#include "sensors/sensors_config.h"
#include "vehicle/vehicle_model.h"

namespace rovsim {

constexpr int kNavStates = 17;
using NavVector = Eigen::Matrix<double, kNavStates, 1>;
using NavMatrix = Eigen::Matrix<double, kNavStates, kNavStates>;
using Matrix12d = Eigen::Matrix<double, 12, 12>;

struct NavigationConfig {
  // Process noise (spectral densities, per axis).
  Vector3d accel_noise = Vector3d::Constant(0.01);  // [m/s²/√Hz] body acceleration: a slow ROV
  Vector3d angular_accel_noise{2e-5, 2e-5, 1e-3};   // [rad/s²/√Hz] roll/pitch are stiff
  double gyro_bias_walk = 2.8e-4 * M_PI / 180.0;    // [rad/s/√s] = the AHRS model's default
  double current_walk = 0.1;                        // [m/s/√s] the current's random walk
  // Measurement σ the filter assumes (match the sensors: matched_to()).
  double dvl_sigma_m_s = 0.005;
  double depth_sigma_m = 0.015;
  double attitude_sigma_rad = 0.1 * M_PI / 180.0;
  double heading_sigma_rad = 1.0 * M_PI / 180.0;
  double gyro_sigma_rad_s = 0.05 * M_PI / 180.0;
  double usbl_sigma_floor_m = 0.1;
  double usbl_range_fraction = 0.01;
  Vector3d usbl_transceiver_ned_m = Vector3d::Zero();
  // Quantisation steps of the sensors (their variance q²/12 is added to R).
  double depth_quantization_m = 0.002;
  double usbl_quantization_m = 0.1;
  // Prediction of ν: false = constant velocity; true = the vehicle model below driven by the
  // inputs given with set_input().
  bool use_vehicle_model = false;
  VehicleParams vehicle;
  // Propagation and buffering.
  double max_step_s = 0.01;     // [s] longest propagation step
  double max_delay_s = 3.0;     // [s] later than this behind the newest fused sample: dropped
  int history_capacity = 1024;  // fused samples kept for re-processing (≈ 8 s at ~120 /s)
  int input_capacity = 4096;    // inputs kept (≈ 20 s of the allocator's 200 Hz)

  // The σ, quantisation and transceiver of a sensors config, and its gyro bias walk: a filter
  // that knows its sensors. (Process noise keeps the values above.)
  static NavigationConfig matched_to(const SensorsConfig& sensors);
};

// What nav_state carries: the estimate at `t`.
struct NavState {
  double t = 0.0;                         // [s] the time the estimate is for
  Vector6d eta = Vector6d::Zero();        // [m, rad] NED position, Euler angles (ψ in (−π, π])
  Vector6d nu = Vector6d::Zero();         // [m/s, rad/s] body velocity over ground, body rates
  Vector3d gyro_bias = Vector3d::Zero();  // [rad/s]
  Eigen::Vector2d current = Eigen::Vector2d::Zero();  // [m/s] north, east (vehicle model only)
  Matrix12d covariance = Matrix12d::Zero();           // of [η, ν]
  NavMatrix full_covariance = NavMatrix::Zero();
};

enum class FuseResult {
  kFused,           // fused (in order, or late and re-processed)
  kInvalid,         // the sample was lost (valid = false): not fused
  kTooLate,         // older than max_delay_s or than the history: not fused
  kNotInitialized,  // initialize() first
};

struct NavigationStats {
  std::uint64_t fused = 0;
  std::uint64_t late = 0;         // fused out of order (re-processed)
  std::uint64_t reprocessed = 0;  // samples re-fused because of late ones
  std::uint64_t too_late = 0;
  std::uint64_t invalid = 0;
  std::uint64_t inputs = 0;
  std::uint64_t inputs_out_of_order = 0;
};

class NavigationFilter {
 public:
  explicit NavigationFilter(const NavigationConfig& config);

  // Starts the filter at time t from an estimate and its covariance (17×17, state order above);
  // the current starts at 0.
  void initialize(double t, const Vector6d& eta, const Vector6d& nu, const Vector3d& gyro_bias,
                  const NavMatrix& covariance);
  bool initialized() const { return initialized_; }

  FuseResult add(const DvlMeasurement& m);
  FuseResult add(const DepthMeasurement& m);
  FuseResult add(const AhrsMeasurement& m);  // attitude and rates, fused one after the other
  FuseResult add(const UsblMeasurement& m);

  // The body wrench τ [N, N·m] acting from sim time t until the next input (vehicle model only;
  // ignored otherwise). Inputs come in time order (an older one than the newest is dropped and
  // counted); before the first one τ = 0. Kept in a history of input_capacity, so that late
  // measurements are re-fused with the inputs they were first fused with.
  void set_input(double t, const Vector6d& tau);

  // The estimate at time t: the state after every fused sample measured at or before t,
  // propagated to t. Does not change the filter. Before the oldest history entry, that entry.
  NavState estimate(double t) const;

  double time() const { return time_; }  // [s] time of the newest fused sample
  const NavigationStats& stats() const { return stats_; }
  const NavigationConfig& config() const { return config_; }

 private:
  enum class Kind { kDvl, kDepth, kAttitude, kGyro, kUsbl };
  struct Observation {
    Kind kind = Kind::kDvl;
    double time = 0.0;
    Vector3d z = Vector3d::Zero();
    Vector3d variance = Vector3d::Zero();
  };
  struct Entry {
    Observation obs;
    double prior_time = 0.0;
    NavVector prior_x = NavVector::Zero();
    NavMatrix prior_p = NavMatrix::Zero();
  };

  FuseResult add_observation(const Observation& obs);
  struct Input {
    double time = 0.0;
    Vector6d tau = Vector6d::Zero();
  };
  void propagate(double t_to, double& t, NavVector& x, NavMatrix& p) const;
  NavVector derivative(const NavVector& x, const Vector6d& tau) const;
  Vector6d model_acceleration(const Vector6d& nu, const Vector3d& euler,
                              const Eigen::Vector2d& current, const Vector6d& tau) const;
  NavMatrix jacobian(const NavVector& x, const Vector6d& tau) const;
  // The input acting at t, and the time of the next one (+∞ if none).
  const Vector6d& input_at(double t, double& next_time) const;
  void fuse(const Observation& obs, NavVector& x, NavMatrix& p) const;
  Entry& entry(int i) { return history_[(head_ + i) % capacity_]; }
  const Entry& entry(int i) const { return history_[(head_ + i) % capacity_]; }
  void push_back(const Entry& e);

  NavigationConfig config_;
  VehicleModel model_;
  std::vector<Input> inputs_;  // ring buffer, allocated once
  int input_head_ = 0;
  int input_size_ = 0;
  bool initialized_ = false;
  double time_ = 0.0;
  NavVector x_ = NavVector::Zero();
  NavMatrix p_ = NavMatrix::Zero();
  std::vector<Entry> history_;  // ring buffer, allocated once
  int capacity_ = 0;
  int head_ = 0;
  int size_ = 0;
  NavigationStats stats_;
};

}  // namespace rovsim
