#include "navigation/navigation_filter.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/frames.h"

namespace rovsim {

namespace {

constexpr int kP = 0;                      // position
constexpr int kTh = 3;                     // Euler angles
constexpr int kV = 6;                      // body velocity
constexpr int kW = 9;                      // body rates
constexpr int kB = 12;                     // gyro bias
constexpr int kC = 15;                     // current north, east
constexpr double kJacobianStepRad = 1e-6;  // central differences of R(Θ)v, T(Θ)ω in Θ
constexpr double kVelocityStep = 1e-6;     // [m/s, rad/s] (relative above 1) for ∂ν̇/∂ν

double effective_sigma(const NoiseParams& p) {
  return std::sqrt(p.sigma * p.sigma + p.quantization * p.quantization / 12.0);
}

// The kinematic part of ẋ = f(x): ṗ = R(Θ) v, Θ̇ = T(Θ) ω, everything else constant.
NavVector kinematics(const NavVector& x) {
  NavVector dx = NavVector::Zero();
  const Vector3d euler = x.segment<3>(kTh);
  dx.segment<3>(kP) = rotation_from_euler(euler) * x.segment<3>(kV);
  dx.segment<3>(kTh) = euler_rate_transform(euler) * x.segment<3>(kW);
  return dx;
}

void wrap_angles(NavVector& x) {
  x[kTh] = wrap_angle(x[kTh]);
  x[kTh + 2] = wrap_angle(x[kTh + 2]);
}

// Joseph-form update for M rows of H.
template <int M>
void kalman_update(const Eigen::Matrix<double, M, kNavStates>& h,
                   const Eigen::Matrix<double, M, 1>& innovation,
                   const Eigen::Matrix<double, M, 1>& variance, NavVector& x, NavMatrix& p) {
  using MatrixM = Eigen::Matrix<double, M, M>;
  const MatrixM r = variance.asDiagonal();
  const MatrixM s = h * p * h.transpose() + r;
  const Eigen::Matrix<double, kNavStates, M> k = p * h.transpose() * s.inverse();
  x += k * innovation;
  const NavMatrix i_kh = NavMatrix::Identity() - k * h;
  p = i_kh * p * i_kh.transpose() + k * r * k.transpose();
  p = 0.5 * (p + p.transpose());
  wrap_angles(x);
}

}  // namespace

NavigationConfig NavigationConfig::matched_to(const SensorsConfig& sensors) {
  NavigationConfig c;
  c.gyro_bias_walk = sensors.ahrs.gyro.bias_walk;
  c.dvl_sigma_m_s = effective_sigma(sensors.dvl.velocity);
  c.depth_sigma_m = sensors.depth.depth.sigma;
  c.depth_quantization_m = sensors.depth.depth.quantization;
  c.attitude_sigma_rad = effective_sigma(sensors.ahrs.attitude);
  c.heading_sigma_rad = effective_sigma(sensors.ahrs.heading);
  c.gyro_sigma_rad_s = effective_sigma(sensors.ahrs.gyro);
  c.usbl_sigma_floor_m = sensors.usbl.sigma_floor_m;
  c.usbl_range_fraction = sensors.usbl.range_fraction;
  c.usbl_transceiver_ned_m = sensors.usbl.transceiver_ned_m;
  c.usbl_quantization_m = sensors.usbl.quantization_m;
  return c;
}

NavigationFilter::NavigationFilter(const NavigationConfig& config)
    : config_(config), model_(config.vehicle), capacity_(std::max(config.history_capacity, 1)) {
  history_.resize(capacity_);
  inputs_.resize(std::max(config.input_capacity, 1));
}

void NavigationFilter::set_input(double t, const Vector6d& tau) {
  if (!config_.use_vehicle_model) return;
  const int capacity = static_cast<int>(inputs_.size());
  if (input_size_ > 0) {
    Input& newest = inputs_[(input_head_ + input_size_ - 1) % capacity];
    if (t < newest.time) {
      ++stats_.inputs_out_of_order;
      return;
    }
    if (t == newest.time) {  // a repeat answers the same state: the newer one counts
      newest.tau = tau;
      return;
    }
  }
  if (input_size_ == capacity) {
    input_head_ = (input_head_ + 1) % capacity;
    --input_size_;
  }
  inputs_[(input_head_ + input_size_) % capacity] = {t, tau};
  ++input_size_;
  ++stats_.inputs;
}

const Vector6d& NavigationFilter::input_at(double t, double& next_time) const {
  static const Vector6d kNone = Vector6d::Zero();
  next_time = std::numeric_limits<double>::infinity();
  const int capacity = static_cast<int>(inputs_.size());
  const auto at = [&](int i) -> const Input& { return inputs_[(input_head_ + i) % capacity]; };
  // The last input with time <= t (binary search: times increase).
  int lo = 0;
  int hi = input_size_;
  while (lo < hi) {
    const int mid = (lo + hi) / 2;
    if (at(mid).time <= t) {
      lo = mid + 1;
    } else {
      hi = mid;
    }
  }
  if (lo < input_size_) next_time = at(lo).time;
  if (lo == 0) return input_size_ > 0 ? at(0).tau : kNone;  // before the oldest kept: the oldest
  return at(lo - 1).tau;
}

namespace {

// ν_r = ν − [Rᵀ (c_N, c_E, 0); 0].
Vector6d relative_velocity(const Vector6d& nu, const Matrix3d& rotation, const Eigen::Vector2d& c) {
  Vector6d nu_r = nu;
  nu_r.head<3>() -= rotation.transpose() * Vector3d(c[0], c[1], 0.0);
  return nu_r;
}

}  // namespace

Vector6d NavigationFilter::model_acceleration(const Vector6d& nu, const Vector3d& euler,
                                              const Eigen::Vector2d& current,
                                              const Vector6d& tau) const {
  const Matrix3d rotation = rotation_from_euler(euler);
  return model_.acceleration(nu, relative_velocity(nu, rotation, current), rotation, tau);
}

NavVector NavigationFilter::derivative(const NavVector& x, const Vector6d& tau) const {
  NavVector dx = kinematics(x);
  if (config_.use_vehicle_model) {
    dx.segment<6>(kV) =
        model_acceleration(x.segment<6>(kV), x.segment<3>(kTh), x.segment<2>(kC), tau);
  }
  return dx;
}

NavMatrix NavigationFilter::jacobian(const NavVector& x, const Vector6d& tau) const {
  NavMatrix a = NavMatrix::Zero();
  const Vector3d euler = x.segment<3>(kTh);
  const Vector3d v = x.segment<3>(kV);
  const Vector3d w = x.segment<3>(kW);
  for (int j = 0; j < 3; ++j) {
    Vector3d plus = euler;
    Vector3d minus = euler;
    plus[j] += kJacobianStepRad;
    minus[j] -= kJacobianStepRad;
    a.block<3, 1>(kP, kTh + j) =
        (rotation_from_euler(plus) * v - rotation_from_euler(minus) * v) / (2 * kJacobianStepRad);
    a.block<3, 1>(kTh, kTh + j) =
        (euler_rate_transform(plus) * w - euler_rate_transform(minus) * w) / (2 * kJacobianStepRad);
  }
  a.block<3, 3>(kP, kV) = rotation_from_euler(euler);
  a.block<3, 3>(kTh, kW) = euler_rate_transform(euler);
  if (config_.use_vehicle_model) {
    // ∂ν̇/∂Θ (restoring forces, ν_r), ∂ν̇/∂ν (Coriolis, damping) and ∂ν̇/∂c by central
    // differences, one state at a time.
    const auto acceleration_at = [&](const NavVector& y) {
      return model_acceleration(y.segment<6>(kV), y.segment<3>(kTh), y.segment<2>(kC), tau);
    };
    const auto column = [&](int i, double step) {
      NavVector plus = x;
      NavVector minus = x;
      plus[i] += step;
      minus[i] -= step;
      a.block<6, 1>(kV, i) = (acceleration_at(plus) - acceleration_at(minus)) / (2 * step);
    };
    const auto velocity_step = [&](int i) { return kVelocityStep * std::max(1.0, std::abs(x[i])); };
    for (int j = 0; j < 3; ++j) column(kTh + j, kJacobianStepRad);
    for (int j = 0; j < 6; ++j) column(kV + j, velocity_step(kV + j));
    for (int j = 0; j < 2; ++j) column(kC + j, velocity_step(kC + j));
  }
  return a;
}

void NavigationFilter::initialize(double t, const Vector6d& eta, const Vector6d& nu,
                                  const Vector3d& gyro_bias, const NavMatrix& covariance) {
  time_ = t;
  x_.segment<6>(kP) = eta;
  x_.segment<6>(kV) = nu;
  x_.segment<3>(kB) = gyro_bias;
  x_.segment<2>(kC).setZero();
  wrap_angles(x_);
  p_ = covariance;
  head_ = 0;
  size_ = 0;
  stats_ = NavigationStats{};
  initialized_ = true;
}

FuseResult NavigationFilter::add(const DvlMeasurement& m) {
  if (!m.valid) {
    ++stats_.invalid;
    return FuseResult::kInvalid;
  }
  Observation obs;
  obs.kind = Kind::kDvl;
  obs.time = m.measurement_time;
  obs.z = m.velocity_body;
  obs.variance = Vector3d::Constant(config_.dvl_sigma_m_s * config_.dvl_sigma_m_s);
  return add_observation(obs);
}

FuseResult NavigationFilter::add(const DepthMeasurement& m) {
  if (!m.valid) {
    ++stats_.invalid;
    return FuseResult::kInvalid;
  }
  Observation obs;
  obs.kind = Kind::kDepth;
  obs.time = m.measurement_time;
  obs.z[0] = m.depth_m;
  const double q = config_.depth_quantization_m;
  obs.variance[0] = config_.depth_sigma_m * config_.depth_sigma_m + q * q / 12.0;
  return add_observation(obs);
}

FuseResult NavigationFilter::add(const AhrsMeasurement& m) {
  if (!m.valid) {
    ++stats_.invalid;
    return FuseResult::kInvalid;
  }
  Observation attitude;
  attitude.kind = Kind::kAttitude;
  attitude.time = m.measurement_time;
  attitude.z = m.euler;
  const double a2 = config_.attitude_sigma_rad * config_.attitude_sigma_rad;
  const double h2 = config_.heading_sigma_rad * config_.heading_sigma_rad;
  attitude.variance = Vector3d(a2, a2, h2);
  const FuseResult result = add_observation(attitude);
  if (result != FuseResult::kFused) return result;
  Observation gyro;
  gyro.kind = Kind::kGyro;
  gyro.time = m.measurement_time;
  gyro.z = m.angular_rate;
  gyro.variance = Vector3d::Constant(config_.gyro_sigma_rad_s * config_.gyro_sigma_rad_s);
  return add_observation(gyro);
}

FuseResult NavigationFilter::add(const UsblMeasurement& m) {
  if (!m.valid) {
    ++stats_.invalid;
    return FuseResult::kInvalid;
  }
  Observation obs;
  obs.kind = Kind::kUsbl;
  obs.time = m.measurement_time;
  obs.z = m.position_ned;
  // σ from the fix's own range (the filter does not know the true one).
  const double range = (m.position_ned - config_.usbl_transceiver_ned_m).norm();
  const double k_range = config_.usbl_range_fraction * range;
  const double q = config_.usbl_quantization_m;
  obs.variance = Vector3d::Constant(config_.usbl_sigma_floor_m * config_.usbl_sigma_floor_m +
                                    k_range * k_range + q * q / 12.0);
  return add_observation(obs);
}

void NavigationFilter::propagate(double t_to, double& t, NavVector& x, NavMatrix& p) const {
  NavMatrix qc = NavMatrix::Zero();
  for (int i = 0; i < 3; ++i) {
    qc(kV + i, kV + i) = config_.accel_noise[i] * config_.accel_noise[i];
    qc(kW + i, kW + i) = config_.angular_accel_noise[i] * config_.angular_accel_noise[i];
    qc(kB + i, kB + i) = config_.gyro_bias_walk * config_.gyro_bias_walk;
  }
  if (config_.use_vehicle_model) {
    for (int i = 0; i < 2; ++i) qc(kC + i, kC + i) = config_.current_walk * config_.current_walk;
  }
  while (t < t_to) {
    double next_input = 0.0;
    const Vector6d tau = input_at(t, next_input);
    // A step never crosses an input change: τ is constant over it.
    const double h =
        std::min({config_.max_step_s, t_to - t, next_input > t ? next_input - t : t_to - t});
    const NavMatrix a = jacobian(x, tau);
    // Midpoint (RK2) step of the state.
    const NavVector mid = x + 0.5 * h * derivative(x, tau);
    x += h * derivative(mid, tau);
    wrap_angles(x);
    // F = e^(A h) to second order; Q = ∫ e^(A s) Qc e^(Aᵀ s) ds to third order (Van Loan).
    const NavMatrix ah = a * h;
    const NavMatrix f = NavMatrix::Identity() + ah + 0.5 * ah * ah;
    const NavMatrix aq = a * qc;
    const NavMatrix q =
        qc * h + (aq + aq.transpose()) * (h * h / 2.0) + a * qc * a.transpose() * (h * h * h / 3.0);
    p = f * p * f.transpose() + q;
    p = 0.5 * (p + p.transpose());
    t += h;
  }
  t = std::max(t, t_to);
}

void NavigationFilter::fuse(const Observation& obs, NavVector& x, NavMatrix& p) const {
  switch (obs.kind) {
    case Kind::kDepth: {
      Eigen::Matrix<double, 1, kNavStates> h = Eigen::Matrix<double, 1, kNavStates>::Zero();
      h(0, kP + 2) = 1.0;
      Eigen::Matrix<double, 1, 1> y;
      y[0] = obs.z[0] - x[kP + 2];
      Eigen::Matrix<double, 1, 1> r;
      r[0] = obs.variance[0];
      kalman_update<1>(h, y, r, x, p);
      return;
    }
    case Kind::kDvl:
    case Kind::kAttitude:
    case Kind::kGyro:
    case Kind::kUsbl: {
      Eigen::Matrix<double, 3, kNavStates> h = Eigen::Matrix<double, 3, kNavStates>::Zero();
      int block = kP;
      if (obs.kind == Kind::kDvl) block = kV;
      if (obs.kind == Kind::kAttitude) block = kTh;
      if (obs.kind == Kind::kGyro) block = kW;
      h.block<3, 3>(0, block) = Matrix3d::Identity();
      if (obs.kind == Kind::kGyro) h.block<3, 3>(0, kB) = Matrix3d::Identity();
      Vector3d y = obs.z - h * x;
      if (obs.kind == Kind::kAttitude) {
        for (int i = 0; i < 3; ++i) y[i] = wrap_angle(y[i]);
      }
      kalman_update<3>(h, y, obs.variance, x, p);
      return;
    }
  }
}

void NavigationFilter::push_back(const Entry& e) {
  if (size_ == capacity_) {
    head_ = (head_ + 1) % capacity_;
    --size_;
  }
  history_[(head_ + size_) % capacity_] = e;
  ++size_;
}

FuseResult NavigationFilter::add_observation(const Observation& obs) {
  if (!initialized_) return FuseResult::kNotInitialized;
  if (obs.time >= time_) {
    Entry e;
    e.obs = obs;
    e.prior_time = time_;
    e.prior_x = x_;
    e.prior_p = p_;
    propagate(obs.time, time_, x_, p_);
    fuse(obs, x_, p_);
    push_back(e);
    ++stats_.fused;
    return FuseResult::kFused;
  }
  // Late: insert in time order and re-fuse everything after it.
  if (obs.time < time_ - config_.max_delay_s || size_ == 0) {
    ++stats_.too_late;
    return FuseResult::kTooLate;
  }
  if (size_ == capacity_) {  // make room: the oldest entry goes
    head_ = (head_ + 1) % capacity_;
    --size_;
  }
  if (size_ == 0 || obs.time < entry(0).prior_time) {
    ++stats_.too_late;
    return FuseResult::kTooLate;
  }
  int j = size_;
  while (j > 0 && entry(j - 1).obs.time > obs.time) --j;  // first entry measured after obs
  // j < size_: obs.time < time_ = the newest entry's time.
  double t = entry(j).prior_time;
  NavVector x = entry(j).prior_x;
  NavMatrix p = entry(j).prior_p;
  for (int i = size_; i > j; --i) entry(i) = entry(i - 1);
  ++size_;
  entry(j).obs = obs;
  for (int i = j; i < size_; ++i) {
    Entry& e = entry(i);
    e.prior_time = t;
    e.prior_x = x;
    e.prior_p = p;
    propagate(e.obs.time, t, x, p);
    fuse(e.obs, x, p);
  }
  stats_.reprocessed += static_cast<std::uint64_t>(size_ - j - 1);
  ++stats_.late;
  ++stats_.fused;
  x_ = x;
  p_ = p;
  time_ = t;
  return FuseResult::kFused;
}

NavState NavigationFilter::estimate(double t) const {
  double from_t = time_;
  NavVector x = x_;
  NavMatrix p = p_;
  if (t < time_ && size_ > 0) {
    int i = size_ - 1;
    while (i >= 0 && entry(i).obs.time > t) --i;
    // Posterior after entry i = prior of entry i + 1 (i + 1 < size_ since entry(size_-1) is
    // measured at time_ > t); none measured by t: the oldest prior.
    const Entry& source = entry(i + 1);
    from_t = source.prior_time;
    x = source.prior_x;
    p = source.prior_p;
  }
  if (t > from_t) propagate(t, from_t, x, p);
  NavState out;
  out.t = from_t;
  out.eta = x.segment<6>(kP);
  out.nu = x.segment<6>(kV);
  out.gyro_bias = x.segment<3>(kB);
  out.current = x.segment<2>(kC);
  out.covariance = p.topLeftCorner<12, 12>();
  out.full_covariance = p;
  return out;
}

}  // namespace rovsim
