#include "sensors/sensor_models.h"

#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "common/frames.h"

namespace rovsim {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
// Issue 21: "σ within 10 % over enough samples". With N = 20000 samples the sample σ has a
// relative standard error of 1/√(2N) = 0.5 %, so 10 % is 20 standard errors: never flaky.
constexpr double kSigmaTolerance = 0.10;
constexpr int kSamples = 20000;
// Fractions and means of counts over ~10⁴ events: a few % standard error; 10 % tolerance.
constexpr double kStatTolerance = 0.10;

TrueState still_at(double t, double depth_m = 20.0) {
  TrueState s;
  s.t = t;
  s.eta << 3.0, -4.0, depth_m, 0.05, -0.02, 1.0;
  s.nu << 0.5, -0.1, 0.05, 0.01, -0.02, 0.03;
  return s;
}

double sample_sigma(const std::vector<double>& errors) {
  double mean = 0.0;
  for (double e : errors) mean += e;
  mean /= errors.size();
  double var = 0.0;
  for (double e : errors) var += (e - mean) * (e - mean);
  return std::sqrt(var / (errors.size() - 1));
}

DvlConfig quiet_dvl() {
  DvlConfig c;
  c.dropout = DropoutParams{};
  c.bottom_lock.enabled = false;
  return c;
}

// DVL velocity noise per axis has the configured σ (5 mm/s), and no bias without a bias walk.
TEST(DvlModelTest, VelocityNoiseSigmaMatchesConfig) {
  DvlConfig config = quiet_dvl();
  DvlModel dvl(config, 7);
  std::vector<double> errors[3];
  for (int k = 0; k < kSamples; ++k) {
    const TrueState truth = still_at(k / config.rate_hz);
    const DvlMeasurement m = dvl.sample(truth);
    ASSERT_TRUE(m.valid);
    for (int i = 0; i < 3; ++i) errors[i].push_back(m.velocity_body[i] - truth.nu[i]);
  }
  for (int i = 0; i < 3; ++i) {
    const double ratio = sample_sigma(errors[i]) / config.velocity.sigma;
    std::printf("DVL axis %d sigma ratio %.4f\n", i, ratio);
    EXPECT_NEAR(ratio, 1.0, kSigmaTolerance) << "axis " << i;
  }
}

// Depth noise has the configured σ; quantisation (2 mm) adds q²/12, which is 0.1 % of σ² here.
TEST(DepthModelTest, NoiseSigmaMatchesConfig) {
  DepthConfig config;
  config.depth.bias_walk = 0.0;
  DepthModel depth(config, 7);
  std::vector<double> errors;
  for (int k = 0; k < kSamples; ++k) {
    const TrueState truth = still_at(k / config.rate_hz);
    errors.push_back(depth.sample(truth).depth_m - truth.eta[2]);
  }
  const double ratio = sample_sigma(errors) / config.depth.sigma;
  std::printf("depth sigma ratio %.4f\n", ratio);
  EXPECT_NEAR(ratio, 1.0, kSigmaTolerance);
}

// AHRS roll/pitch (0.1°), heading (1°) and gyro (0.05 °/s) noises have their configured σ.
TEST(AhrsModelTest, NoiseSigmasMatchConfig) {
  AhrsConfig config;
  config.gyro.bias_walk = 0.0;
  AhrsModel ahrs(config, 7);
  std::vector<double> att[3];
  std::vector<double> gyro[3];
  for (int k = 0; k < kSamples; ++k) {
    const TrueState truth = still_at(k / config.rate_hz);
    const AhrsMeasurement m = ahrs.sample(truth);
    for (int i = 0; i < 3; ++i) {
      att[i].push_back(wrap_angle(m.euler[i] - truth.eta[3 + i]));
      gyro[i].push_back(m.angular_rate[i] - truth.nu[3 + i]);
    }
  }
  const double att_sigma[3] = {config.attitude.sigma, config.attitude.sigma, config.heading.sigma};
  for (int i = 0; i < 3; ++i) {
    const double a = sample_sigma(att[i]) / att_sigma[i];
    const double g = sample_sigma(gyro[i]) / config.gyro.sigma;
    std::printf("AHRS axis %d attitude sigma ratio %.4f gyro sigma ratio %.4f\n", i, a, g);
    EXPECT_NEAR(a, 1.0, kSigmaTolerance) << "attitude axis " << i;
    EXPECT_NEAR(g, 1.0, kSigmaTolerance) << "gyro axis " << i;
  }
}

// USBL error per axis is σ = √(floor² + (k ρ)²): at ρ = 50 m, √(0.1² + 0.5²) = 0.5099 m.
TEST(UsblModelTest, ErrorProportionalToSlantRange) {
  UsblConfig config;
  config.dropout = DropoutParams{};
  config.transceiver_ned_m = Vector3d(0.0, 0.0, 0.0);
  UsblModel usbl(config, 7);
  const double ranges[2] = {20.0, 50.0};
  for (double range : ranges) {
    std::vector<double> errors[3];
    for (int k = 0; k < kSamples; ++k) {
      TrueState truth = still_at(k);
      truth.eta.head<3>() = Vector3d(0.6, 0.0, 0.8) * range;  // |(0.6, 0, 0.8)| = 1
      const UsblMeasurement m = usbl.sample(truth);
      ASSERT_NEAR(m.slant_range_m, range, 1e-9);
      for (int i = 0; i < 3; ++i) errors[i].push_back(m.position_ned[i] - truth.eta[i]);
    }
    const double expected = std::sqrt(0.1 * 0.1 + std::pow(0.01 * range, 2));
    EXPECT_NEAR(usbl.sigma_at(range), expected, 1e-12);
    for (int i = 0; i < 3; ++i) {
      // The 0.1 m quantisation adds q²/12 = 8.3e-4 m²: ≤ 5 % of σ² at 20 m; fold it in.
      const double with_q = std::sqrt(expected * expected + 0.01 / 12.0);
      const double ratio = sample_sigma(errors[i]) / with_q;
      std::printf("USBL range %.0f m axis %d sigma ratio %.4f\n", range, i, ratio);
      EXPECT_NEAR(ratio, 1.0, kSigmaTolerance);
    }
  }
}

// Bias random walk: Var(b(t+Δ) − b(t)) = σ_b² Δ, so the variance of increments grows ∝ Δ
// (checked for Δ = 1 s and 10 s over 20000 s of depth samples at 10 Hz).
TEST(DepthModelTest, BiasWalkVarianceGrowsWithTime) {
  DepthConfig config;
  config.depth.sigma = 0.0;
  config.depth.quantization = 0.0;
  config.depth.bias_walk = 0.01;  // [m/√s]
  DepthModel depth(config, 11);
  std::vector<double> bias;
  const int total = static_cast<int>(20000 * config.rate_hz);
  for (int k = 0; k <= total; ++k) {
    depth.sample(still_at(k / config.rate_hz));
    bias.push_back(depth.bias());
  }
  const double windows_s[2] = {1.0, 10.0};
  for (double window : windows_s) {
    const int stride = static_cast<int>(window * config.rate_hz);
    std::vector<double> increments;
    for (int k = stride; k <= total; k += stride) increments.push_back(bias[k] - bias[k - stride]);
    const double var = std::pow(sample_sigma(increments), 2);
    const double expected = config.depth.bias_walk * config.depth.bias_walk * window;
    std::printf("bias walk over %.0f s: variance ratio %.4f\n", window, var / expected);
    EXPECT_NEAR(var / expected, 1.0, kSigmaTolerance * 2.0);  // on variance: 2 × the σ tolerance
  }
}

// The gyro bias walks (default 2.8e-4 °/s/√s): over 100 s, E[b²] = σ_b² · 100 s; across 2000
// seeds the mean square is within 10 %.
TEST(AhrsModelTest, GyroBiasWalkGrowth) {
  AhrsConfig config;
  const double duration_s = 100.0;
  const int seeds = 2000;
  double sum_sq = 0.0;
  for (int s = 0; s < seeds; ++s) {
    AhrsModel ahrs(config, 1000 + s);
    ahrs.sample(still_at(0.0));
    ahrs.sample(still_at(duration_s));  // one step of Δ = 100 s: the walk is exact in Δ
    sum_sq += ahrs.gyro_bias().squaredNorm();
  }
  const double expected = 3.0 * config.gyro.bias_walk * config.gyro.bias_walk * duration_s;
  const double ratio = (sum_sq / seeds) / expected;
  std::printf("gyro bias walk mean-square ratio %.4f\n", ratio);
  EXPECT_NEAR(ratio, 1.0, kStatTolerance);
}

// Dropouts: p = 0.02 per sample, μ = 0.5 s at 8 Hz (T = 0.125 s). An outage loses
// 1/(1 − e^(−T/μ)) = 1/(1 − e^(−0.25)) = 4.521 samples; the lost fraction is
// 4.521 / ((1 − p)/p + 4.521) = 4.521 / (49 + 4.521) = 0.0845.
TEST(DvlModelTest, DropoutFractionAndMeanLength) {
  DvlConfig config = quiet_dvl();
  config.dropout = DropoutParams{0.02, 0.5};
  DvlModel dvl(config, 3);
  const int n = 400000;
  int lost = 0;
  int outages = 0;
  bool previous_valid = true;
  for (int k = 0; k < n; ++k) {
    const bool valid = dvl.sample(still_at(k / config.rate_hz)).valid;
    if (!valid) ++lost;
    if (!valid && previous_valid) ++outages;
    previous_valid = valid;
  }
  const double period = 1.0 / config.rate_hz;
  const double per_outage = 1.0 / (1.0 - std::exp(-period / config.dropout.mean_length_s));
  const double fraction = per_outage / ((1.0 - 0.02) / 0.02 + per_outage);
  const double measured_fraction = static_cast<double>(lost) / n;
  // Back-to-back outages merge into one run; that shortens the count of runs by the chance p
  // that the sample right after an outage starts another: runs = outages × (1 − p).
  const double measured_length = static_cast<double>(lost) / outages;
  const double expected_length = per_outage / (1.0 - 0.02);
  std::printf("dropout fraction %.4f (expected %.4f), mean run %.3f samples (expected %.3f)\n",
              measured_fraction, fraction, measured_length, expected_length);
  EXPECT_NEAR(measured_fraction / fraction, 1.0, kStatTolerance);
  EXPECT_NEAR(measured_length / expected_length, 1.0, kStatTolerance);
}

// Quantisation: with no noise every output is the truth rounded to the step (2 mm).
TEST(DepthModelTest, QuantisesToStep) {
  DepthConfig config;
  config.depth = NoiseParams{0.0, 0.0, 0.002};
  DepthModel depth(config, 1);
  for (int k = 0; k < 1000; ++k) {
    const double z = 10.0 + 0.000137 * k;
    const double m = depth.sample(still_at(0.1 * k, z)).depth_m;
    EXPECT_NEAR(m, 0.002 * std::round(z / 0.002), 1e-12);
    EXPECT_NEAR(std::remainder(m, 0.002), 0.0, 1e-12);
  }
}

// Latency: every sample is stamped with its measurement time (the truth's) and published
// latency_s later (DVL 0.1 s, depth 0.02 s, AHRS 0.005 s, USBL 1 s).
TEST(SensorSuiteTest, StampsMeasurementAndPublishTimes) {
  SensorsConfig config;
  SensorSuite suite(config);
  const TrueState truth = still_at(12.5);
  const DvlMeasurement dvl = suite.dvl.sample(truth);
  const DepthMeasurement depth = suite.depth.sample(truth);
  const AhrsMeasurement ahrs = suite.ahrs.sample(truth);
  const UsblMeasurement usbl = suite.usbl.sample(truth);
  EXPECT_EQ(dvl.measurement_time, 12.5);
  EXPECT_EQ(depth.measurement_time, 12.5);
  EXPECT_EQ(ahrs.measurement_time, 12.5);
  EXPECT_EQ(usbl.measurement_time, 12.5);
  EXPECT_DOUBLE_EQ(dvl.publish_time, 12.5 + config.dvl.latency_s);
  EXPECT_DOUBLE_EQ(depth.publish_time, 12.5 + config.depth.latency_s);
  EXPECT_DOUBLE_EQ(ahrs.publish_time, 12.5 + config.ahrs.latency_s);
  EXPECT_DOUBLE_EQ(usbl.publish_time, 12.5 + config.usbl.latency_s);
}

// Same seed, same samples; another seed, other samples.
TEST(SensorSuiteTest, DeterministicForSeed) {
  SensorsConfig config;
  config.dvl.bottom_lock.seabed_depth_m = 100.0;  // the altitudes below are against 100 m
  SensorSuite a(config);
  SensorSuite b(config);
  config.seed = 2;
  SensorSuite c(config);
  bool differs = false;
  for (int k = 0; k < 500; ++k) {
    const TrueState truth = still_at(0.1 * k, 30.0);  // altitude 70 m: bottom-locked
    const DvlMeasurement da = a.dvl.sample(truth);
    const DvlMeasurement db = b.dvl.sample(truth);
    const UsblMeasurement ua = a.usbl.sample(truth);
    const UsblMeasurement ub = b.usbl.sample(truth);
    const AhrsMeasurement aa = a.ahrs.sample(truth);
    const AhrsMeasurement ab = b.ahrs.sample(truth);
    EXPECT_EQ(da.valid, db.valid);
    EXPECT_EQ(da.velocity_body, db.velocity_body);
    EXPECT_EQ(ua.position_ned, ub.position_ned);
    EXPECT_EQ(aa.euler, ab.euler);
    EXPECT_EQ(a.depth.sample(truth).depth_m, b.depth.sample(truth).depth_m);
    differs = differs || c.dvl.sample(truth).velocity_body != da.velocity_body;
  }
  EXPECT_TRUE(differs);
}

// One stream per sensor: the DVL's samples do not change when the AHRS is sampled 10× as
// often, or has another σ, or when dropouts are switched on for the DVL (separate stream).
TEST(SensorSuiteTest, StreamsAreIndependentPerSensor) {
  SensorsConfig config;
  config.dvl.bottom_lock.enabled = false;
  config.dvl.dropout = DropoutParams{};
  SensorsConfig other = config;
  other.ahrs.heading.sigma *= 3.0;
  other.dvl.dropout = DropoutParams{0.3, 0.2};
  SensorSuite a(config);
  SensorSuite b(other);
  for (int k = 0; k < 300; ++k) {
    const TrueState truth = still_at(0.125 * k);
    for (int j = 0; j < 10; ++j) b.ahrs.sample(truth);
    a.ahrs.sample(truth);
    const DvlMeasurement da = a.dvl.sample(truth);
    const DvlMeasurement db = b.dvl.sample(truth);
    if (db.valid) {
      EXPECT_EQ(da.velocity_body, db.velocity_body) << "k = " << k;
    }
  }
}

// Bottom lock: no DVL velocity above max altitude (100 − 20 = 80 m > 75 m), below min altitude,
// or shallower than min_depth; valid in between.
TEST(DvlModelTest, BottomLockLimits) {
  DvlConfig config;
  config.bottom_lock.seabed_depth_m = 100.0;  // the altitudes below are against 100 m
  config.dropout = DropoutParams{};
  DvlModel dvl(config, 1);
  EXPECT_FALSE(dvl.sample(still_at(0.0, 20.0)).valid);  // altitude 80 m
  EXPECT_TRUE(dvl.sample(still_at(0.1, 30.0)).valid);   // altitude 70 m
  EXPECT_FALSE(dvl.sample(still_at(0.2, 99.9)).valid);  // altitude 0.1 m < 0.3 m
  EXPECT_TRUE(dvl.sample(still_at(0.3, 99.0)).valid);   // altitude 1 m
  config.bottom_lock.seabed_depth_m = 10.0;
  DvlModel shallow(config, 1);
  EXPECT_FALSE(shallow.sample(still_at(0.0, 1.0)).valid);  // depth 1 m < min_depth 2 m
  EXPECT_TRUE(shallow.sample(still_at(0.1, 3.0)).valid);
  EXPECT_DOUBLE_EQ(shallow.sample(still_at(0.2, 3.0)).altitude_m, 7.0);
}

// Fault: a DVL dropout started at t = 10 s for 2 s loses exactly the samples in [10, 12).
TEST(DvlModelTest, ForcedDropoutLastsItsDuration) {
  DvlConfig config = quiet_dvl();
  DvlModel dvl(config, 1);
  const double period = 1.0 / config.rate_hz;
  for (int k = 0; k < 200; ++k) {
    const double t = k * period;
    if (k == 80) dvl.start_dropout(t, 2.0);  // t = 10 s
    const bool expected_valid = !(t >= 10.0 && t < 12.0);
    EXPECT_EQ(dvl.sample(still_at(t)).valid, expected_valid) << "t = " << t;
  }
}

// Fault: a depth bias step of 0.5 m shifts every later sample by exactly 0.5 m (same noise).
TEST(DepthModelTest, BiasStepShiftsLaterSamples) {
  DepthConfig config;
  config.depth.quantization = 0.0;
  DepthModel a(config, 5);
  DepthModel b(config, 5);
  b.add_bias_step(0.5);
  for (int k = 0; k < 100; ++k) {
    const TrueState truth = still_at(0.1 * k);
    EXPECT_NEAR(b.sample(truth).depth_m - a.sample(truth).depth_m, 0.5, 1e-12);
  }
}

// Fault: a heading jump of 30° near ψ = 170° wraps: 170° + 30° reads as −160° (± noise).
TEST(AhrsModelTest, HeadingJumpWraps) {
  AhrsConfig config;
  config.heading.sigma = 0.0;
  AhrsModel ahrs(config, 5);
  TrueState truth = still_at(0.0);
  truth.eta[5] = 170.0 * kDegToRad;
  ahrs.add_heading_jump(30.0 * kDegToRad);
  EXPECT_NEAR(ahrs.sample(truth).euler[2], -160.0 * kDegToRad, 1e-12);
  ahrs.clear_faults();
  truth.t = 0.02;
  EXPECT_NEAR(ahrs.sample(truth).euler[2], 170.0 * kDegToRad, 1e-12);
}

// The schedule asks for a sample every 1/rate: at 8 Hz from 200 Hz plant steps, 8 per second.
TEST(SampleScheduleTest, SamplesAtItsRate) {
  SampleSchedule schedule(8.0);
  int count = 0;
  for (int k = 0; k < 2000; ++k) {  // 10 s of 200 Hz steps
    const double t = k * 0.005;
    if (schedule.due(t)) {
      ++count;
      schedule.consume(t);
    }
  }
  EXPECT_EQ(count, 80);
}

}  // namespace
}  // namespace rovsim
