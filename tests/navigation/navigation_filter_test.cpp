#include "navigation/navigation_filter.h"

#include <cmath>
#include <cstdio>
#include <deque>
#include <functional>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "common/frames.h"

namespace rovsim {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
constexpr double kTruthStepS = 0.001;  // truth integration and sensor scheduling step [s]
using Vector12d = Eigen::Matrix<double, 12, 1>;

// Wilson–Hilferty: χ²_ν(p) ≈ ν (1 − 2/(9ν) + z_p √(2/(9ν)))³, within 0.1 % for ν ≥ 100.
double chi_square_quantile(double dof, double z) {
  const double a = 2.0 / (9.0 * dof);
  return dof * std::pow(1.0 - a + z * std::sqrt(a), 3);
}
constexpr double kZ975 = 1.959964;  // standard normal 97.5 % quantile

// The truth: a constant-turn spiral (u = 0.5 m/s, w = 0.05 m/s, r = 0.05 rad/s, radius 10 m)
// plus the filter's own process noise (white body accelerations with the spectral densities of
// NavigationConfig), so that the filter's model is the truth's model and NEES must be χ².
class Truth {
 public:
  Truth(const NavigationConfig& nav, std::uint64_t seed) : nav_(nav), rng_(seed) {
    state_.eta << 10.0, 0.0, 10.0, 0.0, 0.0, 0.0;
    state_.nu << 0.5, 0.0, 0.05, 0.0, 0.0, 0.05;
  }
  void step(double dt) {
    const double sq = std::sqrt(dt);
    Vector6d nu_dot;
    for (int i = 0; i < 3; ++i) {
      nu_dot[i] = nav_.accel_noise[i] * sq * normal_(rng_) / dt;
      nu_dot[3 + i] = nav_.angular_accel_noise[i] * sq * normal_(rng_) / dt;
    }
    const Vector6d nu_mid = state_.nu + 0.5 * dt * nu_dot;
    const Vector6d eta_mid = state_.eta + 0.5 * dt * kinematic_jacobian(state_.eta) * state_.nu;
    state_.eta += dt * kinematic_jacobian(eta_mid) * nu_mid;
    state_.nu += dt * nu_dot;
    state_.nu_dot = nu_dot;
    state_.eta[3] = wrap_angle(state_.eta[3]);
    state_.eta[5] = wrap_angle(state_.eta[5]);
    state_.t += dt;
  }
  const TrueState& state() const { return state_; }

 private:
  NavigationConfig nav_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  TrueState state_;
};

// The sensors the filter models exactly: no unmodelled bias walks (the filter estimates the
// gyro bias only), no bottom-lock limits (the spiral would leave the DVL's 75 m).
SensorsConfig modelled_sensors(std::uint64_t seed) {
  SensorsConfig s;
  s.seed = seed;
  s.depth.depth.bias_walk = 0.0;
  s.dvl.bottom_lock.enabled = false;
  return s;
}

struct Check {
  double t = 0.0;
  Vector12d error = Vector12d::Zero();  // truth − estimate, angles wrapped
  Matrix12d covariance = Matrix12d::Zero();
  double nees() const { return error.dot(covariance.ldlt().solve(error)); }
};

struct RunOptions {
  double duration_s = 300.0;
  double check_from_s = 20.0;
  double check_period_s = 1.0;
  std::uint64_t seed = 1;
  bool in_measurement_order = false;  // true: deliver at measurement time (no latency)
  std::function<void(double t, SensorSuite&)> faults;
};

struct RunResult {
  std::vector<Check> checks;
  NavState final_estimate;
  NavigationStats stats;
};

NavMatrix initial_covariance() {
  NavVector sigma;
  sigma << 1.0, 1.0, 0.2, Vector3d::Constant(1.0 * kDegToRad), Vector3d::Constant(0.05),
      Vector3d::Constant(0.005), Vector3d::Constant(0.001), Eigen::Vector2d::Constant(0.1);
  return sigma.cwiseProduct(sigma).asDiagonal();
}

// Truth, sensors (publish order, or measurement order), filter; checks at check times.
RunResult run(const RunOptions& options) {
  const SensorsConfig sensors = modelled_sensors(options.seed);
  const NavigationConfig nav = NavigationConfig::matched_to(sensors);
  Truth truth(nav, options.seed + 1000);
  SensorSuite suite(sensors);
  NavigationFilter filter(nav);

  // Initial estimate = truth + an error drawn from the initial covariance (a consistent start).
  std::mt19937_64 init_rng(options.seed + 2000);
  std::normal_distribution<double> normal(0.0, 1.0);
  const NavMatrix p0 = initial_covariance();
  NavVector x0;
  x0 << truth.state().eta, truth.state().nu, Vector3d::Zero(), Eigen::Vector2d::Zero();
  for (int i = 0; i < kNavStates; ++i) x0[i] += std::sqrt(p0(i, i)) * normal(init_rng);
  filter.initialize(0.0, x0.head<6>(), x0.segment<6>(6), x0.segment<3>(12), p0);

  SampleSchedule dvl_clock(sensors.dvl.rate_hz), depth_clock(sensors.depth.rate_hz),
      ahrs_clock(sensors.ahrs.rate_hz), usbl_clock(sensors.usbl.rate_hz);
  std::deque<DvlMeasurement> dvl_q;
  std::deque<DepthMeasurement> depth_q;
  std::deque<AhrsMeasurement> ahrs_q;
  std::deque<UsblMeasurement> usbl_q;
  const auto due_time = [&](const MeasurementStamp& m) {
    return options.in_measurement_order ? m.measurement_time : m.publish_time;
  };
  // Delivers everything due by t in delivery-time order; ties (same measurement time) go
  // shortest latency first, which is the order in which late samples are re-inserted.
  const auto deliver = [&](double t) {
    for (;;) {
      int which = -1;
      double best_due = 0.0;
      double best_publish = 0.0;
      const auto consider = [&](const MeasurementStamp* m, int id) {
        if (m == nullptr || due_time(*m) > t) return;
        const double due = due_time(*m);
        if (which < 0 || due < best_due || (due == best_due && m->publish_time < best_publish)) {
          which = id;
          best_due = due;
          best_publish = m->publish_time;
        }
      };
      consider(dvl_q.empty() ? nullptr : &dvl_q.front(), 0);
      consider(depth_q.empty() ? nullptr : &depth_q.front(), 1);
      consider(ahrs_q.empty() ? nullptr : &ahrs_q.front(), 2);
      consider(usbl_q.empty() ? nullptr : &usbl_q.front(), 3);
      if (which < 0) return;
      if (which == 0) {
        filter.add(dvl_q.front());
        dvl_q.pop_front();
      } else if (which == 1) {
        filter.add(depth_q.front());
        depth_q.pop_front();
      } else if (which == 2) {
        filter.add(ahrs_q.front());
        ahrs_q.pop_front();
      } else {
        filter.add(usbl_q.front());
        usbl_q.pop_front();
      }
    }
  };

  RunResult result;
  double next_check = options.check_from_s;
  const long steps = std::lround(options.duration_s / kTruthStepS);
  for (long k = 0; k <= steps; ++k) {
    const double t = k * kTruthStepS;
    TrueState now = truth.state();
    now.t = t;
    if (options.faults) options.faults(t, suite);
    if (ahrs_clock.due(t)) {
      ahrs_q.push_back(suite.ahrs.sample(now));
      ahrs_clock.consume(t);
    }
    if (depth_clock.due(t)) {
      depth_q.push_back(suite.depth.sample(now));
      depth_clock.consume(t);
    }
    if (dvl_clock.due(t)) {
      dvl_q.push_back(suite.dvl.sample(now));
      dvl_clock.consume(t);
    }
    if (usbl_clock.due(t)) {
      usbl_q.push_back(suite.usbl.sample(now));
      usbl_clock.consume(t);
    }
    deliver(t);
    if (t + 1e-9 >= next_check) {
      const NavState est = filter.estimate(t);
      Check c;
      c.t = t;
      c.error.head<6>() = now.eta - est.eta;
      c.error.segment<6>(6) = now.nu - est.nu;
      for (int i = 3; i < 6; ++i) c.error[i] = wrap_angle(c.error[i]);
      c.covariance = est.covariance;
      result.checks.push_back(c);
      next_check += options.check_period_s;
    }
    truth.step(kTruthStepS);
  }
  deliver(1e300);  // whatever is still in flight
  result.final_estimate = filter.estimate(options.duration_s);
  result.stats = filter.stats();
  return result;
}

// From a start drawn from the initial covariance (σ 1 m in x, y), the estimate converges: from
// 60 s to 120 s on the spiral the position error is below 0.5 m and the heading error below
// 0.5°, the velocity σ has settled below 1 cm/s (DVL σ 5 mm/s at 8 Hz) and every velocity error
// is inside 4σ (over 180 checks a 4σ excursion has a chance of 1 %).
TEST(NavigationFilterTest, ConvergesOnSpiral) {
  constexpr double kPositionTolM = 0.5;               // USBL σ ≈ 0.2 m at 20 m, DVL-aided
  constexpr double kHeadingTolRad = 0.5 * kDegToRad;  // AHRS 1° at 50 Hz, smoothed by the gyro
  constexpr double kVelocitySigmaTolMs = 0.01;
  constexpr double kSigmaBound = 4.0;
  RunOptions options;
  options.duration_s = 120.0;
  options.check_from_s = 60.0;
  const RunResult r = run(options);
  for (const Check& c : r.checks) {
    EXPECT_LT(c.error.head<3>().norm(), kPositionTolM) << "t = " << c.t;
    EXPECT_LT(std::abs(c.error[5]), kHeadingTolRad) << "t = " << c.t;
    for (int i = 6; i < 9; ++i) {
      const double sigma = std::sqrt(c.covariance(i, i));
      EXPECT_LT(std::abs(c.error[i]), kSigmaBound * sigma) << "t = " << c.t << " state " << i;
    }
  }
  const Check& last = r.checks.back();
  for (int i = 6; i < 9; ++i) EXPECT_LT(std::sqrt(last.covariance(i, i)), kVelocitySigmaTolMs);
  std::printf(
      "after 120 s: |e_p| %.3f m (sigma_x %.3f m), |e_v| %.4f m/s (sigma_u %.4f), "
      "e_psi %.3f deg\n",
      last.error.head<3>().norm(), std::sqrt(last.covariance(0, 0)),
      last.error.segment<3>(6).norm(), std::sqrt(last.covariance(6, 6)), last.error[5] / kDegToRad);
}

// Consistency (Bar-Shalom's NEES test): over N = 10 Monte-Carlo runs of 60 s, the run-averaged
// NEES of the 12 states [η, ν] lies in its two-sided 95 % interval
// [χ²_{12N}(0.025), χ²_{12N}(0.975)] / N = [9.11, 15.26] at ≥ 85 % of the 21 check times (every
// 2 s from 20 s; 95 % expected, and 85 % is 2 binomial standard deviations below that), and its
// overall mean is within 10 % of 12.
TEST(NavigationFilterTest, NeesInsideChiSquareBounds) {
  constexpr int kRuns = 10;
  constexpr int kStates = 12;
  constexpr double kMinFractionInside = 0.85;
  constexpr double kMeanNeesTolerance = 0.10;  // overall mean within 10 % of 12
  std::vector<double> sum;
  for (int run_index = 0; run_index < kRuns; ++run_index) {
    RunOptions options;
    options.seed = 100 + run_index;
    options.duration_s = 60.0;
    options.check_period_s = 2.0;
    const RunResult r = run(options);
    if (sum.empty()) sum.assign(r.checks.size(), 0.0);
    for (size_t k = 0; k < r.checks.size(); ++k) sum[k] += r.checks[k].nees();
  }
  const double dof = kStates * kRuns;
  const double lo = chi_square_quantile(dof, -kZ975) / kRuns;
  const double hi = chi_square_quantile(dof, kZ975) / kRuns;
  int inside = 0;
  double total = 0.0;
  for (double s : sum) {
    const double mean = s / kRuns;
    total += mean;
    if (mean >= lo && mean <= hi) ++inside;
  }
  const double fraction = static_cast<double>(inside) / sum.size();
  const double mean_nees = total / sum.size();
  std::printf("NEES: bounds [%.2f, %.2f], %d/%zu inside (%.2f), mean %.3f (expected 12)\n", lo, hi,
              inside, sum.size(), fraction, mean_nees);
  EXPECT_GE(fraction, kMinFractionInside);
  EXPECT_NEAR(mean_nees / kStates, 1.0, kMeanNeesTolerance);
}

// Late samples (published latency_s after their measurement: USBL 1 s, DVL 0.1 s) are
// re-processed in time order: the final estimate equals that of the same samples delivered
// without latency, to round-off.
TEST(NavigationFilterTest, LateMeasurementsEqualInOrderProcessing) {
  constexpr double kRoundOff = 1e-9;
  RunOptions options;
  options.duration_s = 60.0;
  const RunResult late = run(options);
  options.in_measurement_order = true;
  const RunResult in_order = run(options);
  EXPECT_GT(late.stats.late, 0u);
  EXPECT_EQ(in_order.stats.late, 0u);
  EXPECT_EQ(late.stats.fused, in_order.stats.fused);
  EXPECT_EQ(late.stats.too_late, 0u);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(late.final_estimate.eta[i], in_order.final_estimate.eta[i], kRoundOff);
    EXPECT_NEAR(late.final_estimate.nu[i], in_order.final_estimate.nu[i], kRoundOff);
  }
  EXPECT_NEAR((late.final_estimate.covariance - in_order.final_estimate.covariance).norm(), 0.0,
              kRoundOff);
  std::printf("fused %llu, invalid %llu, late samples %llu, re-processed %llu\n",
              static_cast<unsigned long long>(late.stats.fused),
              static_cast<unsigned long long>(late.stats.invalid),
              static_cast<unsigned long long>(late.stats.late),
              static_cast<unsigned long long>(late.stats.reprocessed));
}

NavigationFilter started_filter() {
  NavigationFilter filter(NavigationConfig{});
  filter.initialize(10.0, Vector6d::Zero(), Vector6d::Zero(), Vector3d::Zero(),
                    initial_covariance());
  return filter;
}

// A sample older than max_delay_s (3 s) behind the newest is not fused and changes nothing.
TEST(NavigationFilterTest, TooLateMeasurementIsDropped) {
  NavigationFilter filter = started_filter();
  DepthMeasurement depth;
  depth.valid = true;
  depth.measurement_time = 20.0;
  depth.depth_m = 1.0;
  ASSERT_EQ(filter.add(depth), FuseResult::kFused);
  const NavState before = filter.estimate(20.0);
  depth.measurement_time = 16.5;  // 3.5 s behind
  depth.depth_m = 5.0;
  EXPECT_EQ(filter.add(depth), FuseResult::kTooLate);
  EXPECT_EQ(filter.estimate(20.0).eta, before.eta);
  EXPECT_EQ(filter.stats().too_late, 1u);
}

// A lost sample (valid = false) is not fused: the estimate and covariance are unchanged.
TEST(NavigationFilterTest, MissingMeasurementIsNotFused) {
  NavigationFilter filter = started_filter();
  UsblMeasurement usbl;
  usbl.valid = false;
  usbl.measurement_time = 10.5;
  const NavState before = filter.estimate(11.0);
  EXPECT_EQ(filter.add(usbl), FuseResult::kInvalid);
  const NavState after = filter.estimate(11.0);
  EXPECT_EQ(after.eta, before.eta);
  EXPECT_EQ(after.covariance, before.covariance);
}

// Fault: a 30 s DVL dropout (t = 100–130 s). Without the DVL only the 1 Hz USBL constrains
// the velocity, so its σ grows (at least 3× the DVL-aided σ), and the error stays inside 3σ
// on every state at ≥ 97 % of the checks (99.7 % expected per state).
TEST(NavigationFilterTest, DvlDropoutGrowsCovarianceErrorInside3Sigma) {
  constexpr double kMinGrowth = 3.0;
  constexpr double kMinFractionInside = 0.97;
  RunOptions options;
  options.duration_s = 140.0;
  options.check_from_s = 90.0;
  options.check_period_s = 0.5;
  options.faults = [](double t, SensorSuite& s) {
    if (std::abs(t - 100.0) < 0.5 * kTruthStepS) s.dvl.start_dropout(t, 30.0);
  };
  const RunResult r = run(options);
  double sigma_before = 0.0;
  double sigma_end = 0.0;
  int inside = 0;
  int total = 0;
  for (const Check& c : r.checks) {
    const double sigma_u = std::sqrt(c.covariance(6, 6));
    if (std::abs(c.t - 99.5) < 1e-6) sigma_before = sigma_u;
    if (std::abs(c.t - 129.5) < 1e-6) sigma_end = sigma_u;
    if (c.t >= 100.0 && c.t < 130.0) {
      for (int i = 0; i < 12; ++i) {
        ++total;
        if (std::abs(c.error[i]) <= 3.0 * std::sqrt(c.covariance(i, i))) ++inside;
      }
    }
  }
  std::printf("DVL dropout: sigma_u %.4f -> %.4f m/s, %d/%d inside 3 sigma\n", sigma_before,
              sigma_end, inside, total);
  EXPECT_GT(sigma_end, kMinGrowth * sigma_before);
  EXPECT_GE(static_cast<double>(inside) / total, kMinFractionInside);
}

// Fault: a 0.5 m depth bias step at t = 100 s. The depth sensor (σ 1.5 cm at 10 Hz) outweighs
// the USBL (σ ≈ 0.2 m at 1 Hz) by (1/0.015² · 10) / (1/0.2² · 1) ≈ 1800, so the estimate follows
// the biased depth: truth − estimate ≈ −0.5 m (within 10 %), far outside the filter's own 3σ.
TEST(NavigationFilterTest, DepthBiasStepShowsInError) {
  constexpr double kStepM = 0.5;
  constexpr double kTolerance = 0.10;
  RunOptions options;
  options.duration_s = 160.0;
  options.check_from_s = 120.0;
  options.faults = [](double t, SensorSuite& s) {
    if (std::abs(t - 100.0) < 0.5 * kTruthStepS) s.depth.add_bias_step(kStepM);
  };
  const RunResult r = run(options);
  double mean = 0.0;
  for (const Check& c : r.checks) {
    mean += c.error[2];
    EXPECT_GT(std::abs(c.error[2]), 3.0 * std::sqrt(c.covariance(2, 2))) << "t = " << c.t;
  }
  mean /= r.checks.size();
  std::printf("depth bias step %.2f m: mean z error %.4f m\n", kStepM, mean);
  EXPECT_NEAR(mean, -kStepM, kTolerance * kStepM);
}

// Fault: a 10° heading jump at t = 100 s. The AHRS is the only heading source, so the estimate
// follows it: truth − estimate ≈ −10° within 10 % after 20 s.
TEST(NavigationFilterTest, HeadingJumpShowsInError) {
  constexpr double kJumpRad = 10.0 * kDegToRad;
  constexpr double kTolerance = 0.10;
  RunOptions options;
  options.duration_s = 140.0;
  options.check_from_s = 120.0;
  options.faults = [](double t, SensorSuite& s) {
    if (std::abs(t - 100.0) < 0.5 * kTruthStepS) s.ahrs.add_heading_jump(kJumpRad);
  };
  const RunResult r = run(options);
  double mean = 0.0;
  for (const Check& c : r.checks) mean += c.error[5];
  mean /= r.checks.size();
  std::printf("heading jump 10 deg: mean heading error %.3f deg\n", mean / kDegToRad);
  EXPECT_NEAR(mean, -kJumpRad, kTolerance * kJumpRad);
}

}  // namespace
}  // namespace rovsim
