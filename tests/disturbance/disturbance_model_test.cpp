#include "disturbance/disturbance_model.h"

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace rovsim {
namespace {

constexpr double kPi = M_PI;
constexpr double kDegToRad = M_PI / 180.0;
// sin/cos of multiples of π/2 are off by ~1e-16 (π is not exact): relative to the amplitude.
constexpr double kTrigRoundoff = 1e-12;
// Differences of two sums that share one noise term: a few ULP of ~1e3 N.
constexpr double kCancellationN = 1e-9;

DisturbanceConfig noiseless(DisturbancePreset preset) {
  DisturbanceConfig c;
  c.preset = preset;
  c.force_noise_n = 0.0;
  c.current_speed_noise_m_s = 0.0;
  c.current_direction_noise_deg = 0.0;
  return c;
}

// The standard normal stream the model should consume, drawn here independently.
std::vector<double> reference_normals(std::uint64_t seed, int count) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<double> out;
  for (int i = 0; i < count; ++i) out.push_back(normal(rng));
  return out;
}

ConfigNode model_section(const ConfigNode& root) {
  return root.section("model");
}

// Names and amplitudes are the paper's: 0 / 400 / 800 / 1200 N (eq. 24–26).
TEST(DisturbanceModelTest, PresetNamesAndAmplitudes) {
  EXPECT_EQ(to_string(DisturbancePreset::kNone), "none");
  EXPECT_EQ(to_string(DisturbancePreset::kSmall), "small");
  EXPECT_EQ(to_string(DisturbancePreset::kMedium), "medium");
  EXPECT_EQ(to_string(DisturbancePreset::kLarge), "large");
  EXPECT_EQ(preset_amplitude_n(DisturbancePreset::kNone), 0.0);
  EXPECT_EQ(preset_amplitude_n(DisturbancePreset::kSmall), 400.0);
  EXPECT_EQ(preset_amplitude_n(DisturbancePreset::kMedium), 800.0);
  EXPECT_EQ(preset_amplitude_n(DisturbancePreset::kLarge), 1200.0);
}

// Same seed and same times give bit-identical samples; another seed gives other samples.
TEST(DisturbanceModelTest, ReproducibleFromSeed) {
  DisturbanceConfig config;
  config.seed = 42;
  DisturbanceModel a(config);
  DisturbanceModel b(config);
  config.seed = 43;
  DisturbanceModel c(config);
  bool any_differs = false;
  for (int k = 0; k < 200; ++k) {
    const double t = 0.05 * k;
    const DisturbanceSample sa = a.sample(t);
    const DisturbanceSample sb = b.sample(t);
    const DisturbanceSample sc = c.sample(t);
    EXPECT_EQ(sa.current_speed_m_s, sb.current_speed_m_s);
    EXPECT_EQ(sa.current_direction_deg, sb.current_direction_deg);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(sa.current_ned[i], sb.current_ned[i]);
    for (int i = 0; i < 6; ++i) EXPECT_EQ(sa.wrench_body[i], sb.wrench_body[i]);
    any_differs = any_differs || sa.wrench_body != sc.wrench_body ||
                  sa.current_speed_m_s != sc.current_speed_m_s;
  }
  EXPECT_TRUE(any_differs);
}

// Successive calls at the same t draw fresh noise, so they differ.
TEST(DisturbanceModelTest, FreshNoiseEveryCall) {
  DisturbanceModel model{DisturbanceConfig{}};
  const DisturbanceSample first = model.sample(1.0);
  const DisturbanceSample second = model.sample(1.0);
  EXPECT_NE(first.wrench_body[0], second.wrench_body[0]);
  EXPECT_NE(first.current_speed_m_s, second.current_speed_m_s);
}

// With zero noise the force is exactly eq. 24–26 for every preset amplitude.
TEST(DisturbanceModelTest, NoiselessForceMatchesPaperFormulas) {
  const DisturbancePreset presets[] = {DisturbancePreset::kNone, DisturbancePreset::kSmall,
                                       DisturbancePreset::kMedium, DisturbancePreset::kLarge};
  // ω_f t = 0.1π t: t = 0 → (sin, cos) = (0, 1); t = 5 → (1, 0); t = 10 → (0, −1);
  // t = 15 → (−1, 0); t = 20 → (0, 1).
  struct Point {
    double t, sin_value, cos_value;
  };
  const Point points[] = {
      {0.0, 0.0, 1.0}, {5.0, 1.0, 0.0}, {10.0, 0.0, -1.0}, {15.0, -1.0, 0.0}, {20.0, 0.0, 1.0}};
  for (const auto preset : presets) {
    const double a = preset_amplitude_n(preset);
    DisturbanceModel model(noiseless(preset));
    for (const auto& p : points) {
      const DisturbanceSample s = model.sample(p.t);
      SCOPED_TRACE(to_string(preset) + " at t = " + std::to_string(p.t));
      const double tol = kTrigRoundoff * std::max(a, 1.0);
      EXPECT_NEAR(s.wrench_body[0], a * p.sin_value, tol);  // Δf_x = A sin(0.1πt)
      EXPECT_NEAR(s.wrench_body[1], a * p.cos_value, tol);  // Δf_y = A cos(0.1πt)
      EXPECT_NEAR(s.wrench_body[2], a * p.sin_value, tol);  // Δf_z = A sin(0.1πt)
      // Same expression as eq. 24–26, evaluated the same way: equal to the last bit.
      EXPECT_EQ(s.wrench_body[0], a * std::sin(0.1 * kPi * p.t));
      EXPECT_EQ(s.wrench_body[1], a * std::cos(0.1 * kPi * p.t));
      EXPECT_EQ(s.wrench_body[2], a * std::sin(0.1 * kPi * p.t));
      for (int i = 3; i < 6; ++i) EXPECT_EQ(s.wrench_body[i], 0.0);  // no moments
    }
  }
}

// At an arbitrary t (not a multiple of π/2) the noiseless force is A sin / A cos of 0.1πt.
TEST(DisturbanceModelTest, NoiselessForceAtGenericTime) {
  DisturbanceModel model(noiseless(DisturbancePreset::kLarge));
  // t = 7/3 s: 0.1π·7/3 = 7π/30 = 42°; Δf_x = 1200 sin 42° = 802.96 N, Δf_y = 1200 cos 42°.
  const double t = 7.0 / 3.0;
  const DisturbanceSample s = model.sample(t);
  EXPECT_NEAR(s.wrench_body[0], 1200.0 * std::sin(42.0 * kDegToRad), kCancellationN);
  EXPECT_NEAR(s.wrench_body[1], 1200.0 * std::cos(42.0 * kDegToRad), kCancellationN);
  EXPECT_NEAR(s.wrench_body[2], 1200.0 * std::sin(42.0 * kDegToRad), kCancellationN);
}

// Preset none means no force at all, even with the default σ_f = 20 N.
TEST(DisturbanceModelTest, PresetNoneHasNoForceNoise) {
  DisturbanceConfig config;
  config.preset = DisturbancePreset::kNone;
  ASSERT_EQ(config.force_noise_n, 20.0);
  DisturbanceModel model(config);
  for (int k = 0; k < 100; ++k) {
    EXPECT_EQ(model.sample(0.1 * k).wrench_body, Vector6d::Zero());
  }
}

// The noise has mean 0 and the paper's σ (20 N, 0.05 m/s, 2°), and each term has its own draw.
TEST(DisturbanceModelTest, NoiseStatistics) {
  constexpr int kSamples = 20000;
  // Standard error of the mean σ/√N and of the std σ/√(2N); allow 5 of them. The correlation of
  // two independent series has standard error 1/√N.
  const double mean_tol = 5.0 / std::sqrt(kSamples);         // × σ
  const double std_tol = 5.0 / std::sqrt(2.0 * kSamples);    // × σ
  const double correlation_tol = 5.0 / std::sqrt(kSamples);  // dimensionless

  DisturbanceConfig config;
  config.preset = DisturbancePreset::kMedium;
  config.seed = 7;
  DisturbanceModel model(config);
  // Columns: U_c, γ, Δf_x, Δf_y, Δf_z with the deterministic part subtracted.
  const double sigma[5] = {0.05, 2.0, 20.0, 20.0, 20.0};
  double sum[5] = {}, sum_sq[5] = {}, sum_xy = 0.0;
  for (int k = 0; k < kSamples; ++k) {
    const double t = 0.01 * k;
    const DisturbanceSample s = model.sample(t);
    const double phase_c = std::sin(0.2 * kPi * t);
    const double noise[5] = {
        s.current_speed_m_s - 0.15 * phase_c,
        s.current_direction_deg - 10.0 * phase_c,
        s.wrench_body[0] - 800.0 * std::sin(0.1 * kPi * t),
        s.wrench_body[1] - 800.0 * std::cos(0.1 * kPi * t),
        s.wrench_body[2] - 800.0 * std::sin(0.1 * kPi * t),
    };
    for (int j = 0; j < 5; ++j) {
      sum[j] += noise[j];
      sum_sq[j] += noise[j] * noise[j];
    }
    sum_xy += noise[2] * noise[3];
  }
  double mean[5];
  for (int j = 0; j < 5; ++j) {
    SCOPED_TRACE("term " + std::to_string(j));
    mean[j] = sum[j] / kSamples;
    const double std_dev = std::sqrt(sum_sq[j] / kSamples - mean[j] * mean[j]);
    EXPECT_NEAR(mean[j], 0.0, mean_tol * sigma[j]);
    EXPECT_NEAR(std_dev, sigma[j], std_tol * sigma[j]);
  }
  // Δf_x and Δf_y noises are separate draws: uncorrelated.
  const double covariance = sum_xy / kSamples - mean[2] * mean[3];
  EXPECT_NEAR(covariance / (20.0 * 20.0), 0.0, correlation_tol);
}

// Each call draws n in the fixed order U_c, γ, Δf_x, Δf_y, Δf_z from the seeded stream.
TEST(DisturbanceModelTest, DrawOrderIsSpeedDirectionForce) {
  DisturbanceConfig config;
  config.preset = DisturbancePreset::kSmall;
  config.seed = 123;
  DisturbanceModel model(config);
  const std::vector<double> n = reference_normals(config.seed, 10);
  for (int call = 0; call < 2; ++call) {
    const double t = 1.0 + call;
    const DisturbanceSample s = model.sample(t);
    const double* d = &n[5 * call];
    const double phase_c = std::sin(0.2 * kPi * t);
    EXPECT_DOUBLE_EQ(s.current_speed_m_s, 0.15 * phase_c + 0.05 * d[0]);
    EXPECT_DOUBLE_EQ(s.current_direction_deg, 10.0 * phase_c + 2.0 * d[1]);
    EXPECT_DOUBLE_EQ(s.wrench_body[0], 400.0 * std::sin(0.1 * kPi * t) + 20.0 * d[2]);
    EXPECT_DOUBLE_EQ(s.wrench_body[1], 400.0 * std::cos(0.1 * kPi * t) + 20.0 * d[3]);
    EXPECT_DOUBLE_EQ(s.wrench_body[2], 400.0 * std::sin(0.1 * kPi * t) + 20.0 * d[4]);
  }
}

// A switched-off term draws nothing: without current the force uses n[0..2]; with preset none
// the second call's current uses n[2], n[3].
TEST(DisturbanceModelTest, DisabledTermsDrawNothing) {
  DisturbanceConfig config;
  config.preset = DisturbancePreset::kSmall;
  config.current_enabled = false;
  config.seed = 9;
  const std::vector<double> n = reference_normals(config.seed, 4);
  DisturbanceModel no_current(config);
  const double t = 3.0;
  const DisturbanceSample s = no_current.sample(t);
  EXPECT_EQ(s.current_speed_m_s, 0.0);
  EXPECT_EQ(s.current_direction_deg, 0.0);
  EXPECT_EQ(s.current_ned, Vector3d::Zero());
  EXPECT_DOUBLE_EQ(s.wrench_body[0], 400.0 * std::sin(0.1 * kPi * t) + 20.0 * n[0]);
  EXPECT_DOUBLE_EQ(s.wrench_body[1], 400.0 * std::cos(0.1 * kPi * t) + 20.0 * n[1]);
  EXPECT_DOUBLE_EQ(s.wrench_body[2], 400.0 * std::sin(0.1 * kPi * t) + 20.0 * n[2]);

  config.preset = DisturbancePreset::kNone;
  config.current_enabled = true;
  DisturbanceModel no_force(config);
  no_force.sample(0.0);
  const DisturbanceSample second = no_force.sample(t);
  const double phase_c = std::sin(0.2 * kPi * t);
  EXPECT_DOUBLE_EQ(second.current_speed_m_s, 0.15 * phase_c + 0.05 * n[2]);
  EXPECT_DOUBLE_EQ(second.current_direction_deg, 10.0 * phase_c + 2.0 * n[3]);
}

// Small, medium and large share one noise realization for a seed: only A differs.
TEST(DisturbanceModelTest, PresetsShareNoiseRealization) {
  DisturbanceConfig config;
  config.preset = DisturbancePreset::kSmall;
  DisturbanceModel small(config);
  config.preset = DisturbancePreset::kLarge;
  DisturbanceModel large(config);
  for (int k = 0; k < 50; ++k) {
    const double t = 0.37 * k;
    const DisturbanceSample s = small.sample(t);
    const DisturbanceSample l = large.sample(t);
    // (1200 − 400) sin(0.1πt) = 800 sin(0.1πt); the 20 n terms cancel.
    EXPECT_NEAR(l.wrench_body[0] - s.wrench_body[0], 800.0 * std::sin(0.1 * kPi * t),
                kCancellationN);
    EXPECT_NEAR(l.wrench_body[1] - s.wrench_body[1], 800.0 * std::cos(0.1 * kPi * t),
                kCancellationN);
    EXPECT_EQ(l.current_speed_m_s, s.current_speed_m_s);
  }
}

// γ is in degrees: at t = 2.5 s, γ = 10 sin(0.5π) = 10° and U_c = 0.15 m/s along (cos10°, sin10°).
TEST(DisturbanceModelTest, CurrentDirectionInDegrees) {
  DisturbanceModel model(noiseless(DisturbancePreset::kMedium));
  const DisturbanceSample s = model.sample(2.5);
  EXPECT_NEAR(s.current_speed_m_s, 0.15, kTrigRoundoff);
  EXPECT_NEAR(s.current_direction_deg, 10.0, kTrigRoundoff);
  // 0.15 (cos 10°, sin 10°, 0) = (0.147721, 0.026047, 0) m/s; 10 rad would give (−0.126, −0.082).
  EXPECT_NEAR(s.current_ned.x(), 0.15 * std::cos(10.0 * kDegToRad), kTrigRoundoff);
  EXPECT_NEAR(s.current_ned.y(), 0.15 * std::sin(10.0 * kDegToRad), kTrigRoundoff);
  EXPECT_EQ(s.current_ned.z(), 0.0);
}

// U_c keeps its sign: at t = 7.5 s, U_c = 0.15 sin(1.5π) = −0.15 m/s and γ = −10°.
TEST(DisturbanceModelTest, NegativeCurrentSpeedKeepsSign) {
  DisturbanceModel model(noiseless(DisturbancePreset::kMedium));
  const DisturbanceSample s = model.sample(7.5);
  EXPECT_NEAR(s.current_speed_m_s, -0.15, kTrigRoundoff);
  EXPECT_NEAR(s.current_direction_deg, -10.0, kTrigRoundoff);
  // −0.15 (cos(−10°), sin(−10°), 0) = (−0.147721, +0.026047, 0): flowing towards γ + 180°.
  EXPECT_NEAR(s.current_ned.x(), -0.15 * std::cos(10.0 * kDegToRad), kTrigRoundoff);
  EXPECT_NEAR(s.current_ned.y(), 0.15 * std::sin(10.0 * kDegToRad), kTrigRoundoff);
}

// An empty `model:` section gives the struct's paper defaults (eq. 23–26).
TEST(DisturbanceModelTest, ConfigDefaultsAreThePapers) {
  const ConfigNode root = ConfigNode::from_string("model: {}\n", "disturbance.yaml");
  const DisturbanceConfig c = DisturbanceConfig::from_config(model_section(root));
  const DisturbanceConfig d;
  EXPECT_EQ(c.preset, DisturbancePreset::kMedium);
  EXPECT_EQ(c.force_omega_rad_s, d.force_omega_rad_s);
  EXPECT_EQ(c.force_noise_n, 20.0);
  EXPECT_TRUE(c.current_enabled);
  EXPECT_EQ(c.current_speed_amplitude_m_s, 0.15);
  EXPECT_EQ(c.current_speed_noise_m_s, 0.05);
  EXPECT_EQ(c.current_direction_amplitude_deg, 10.0);
  EXPECT_EQ(c.current_direction_noise_deg, 2.0);
  EXPECT_EQ(c.current_omega_rad_s, d.current_omega_rad_s);
  EXPECT_EQ(c.seed, 1u);
}

// Every documented key is read (none is left for reject_unknown_keys) and lands in its member.
TEST(DisturbanceModelTest, ConfigReadsEveryKey) {
  const ConfigNode root = ConfigNode::from_string(
      "model:\n"
      "  preset: large\n"
      "  force_omega_rad_s: 0.5\n"
      "  force_noise_n: 3\n"
      "  current_enabled: false\n"
      "  current_speed_amplitude_m_s: 0.3\n"
      "  current_speed_noise_m_s: 0.01\n"
      "  current_direction_amplitude_deg: 45\n"
      "  current_direction_noise_deg: 1.5\n"
      "  current_omega_rad_s: 0.25\n"
      "  seed: 99\n",
      "disturbance.yaml");
  const DisturbanceConfig c = DisturbanceConfig::from_config(model_section(root));
  EXPECT_NO_THROW(root.reject_unknown_keys());
  EXPECT_EQ(c.preset, DisturbancePreset::kLarge);
  EXPECT_EQ(c.force_omega_rad_s, 0.5);
  EXPECT_EQ(c.force_noise_n, 3.0);
  EXPECT_FALSE(c.current_enabled);
  EXPECT_EQ(c.current_speed_amplitude_m_s, 0.3);
  EXPECT_EQ(c.current_speed_noise_m_s, 0.01);
  EXPECT_EQ(c.current_direction_amplitude_deg, 45.0);
  EXPECT_EQ(c.current_direction_noise_deg, 1.5);
  EXPECT_EQ(c.current_omega_rad_s, 0.25);
  EXPECT_EQ(c.seed, 99u);
}

// An unknown preset is rejected naming the file, the key and the accepted values.
TEST(DisturbanceModelTest, ConfigRejectsUnknownPreset) {
  const ConfigNode root = ConfigNode::from_string("model:\n  preset: huge\n", "disturbance.yaml");
  try {
    DisturbanceConfig::from_config(model_section(root));
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("disturbance.yaml"), std::string::npos) << msg;
    EXPECT_NE(msg.find("model.preset"), std::string::npos) << msg;
    EXPECT_NE(msg.find("huge"), std::string::npos) << msg;
    EXPECT_NE(msg.find("none, small, medium, large"), std::string::npos) << msg;
  }
}

// A negative seed is rejected naming the file and the key.
TEST(DisturbanceModelTest, ConfigRejectsNegativeSeed) {
  const ConfigNode root = ConfigNode::from_string("model:\n  seed: -5\n", "disturbance.yaml");
  try {
    DisturbanceConfig::from_config(model_section(root));
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("disturbance.yaml"), std::string::npos) << msg;
    EXPECT_NE(msg.find("model.seed"), std::string::npos) << msg;
    EXPECT_NE(msg.find("non-negative"), std::string::npos) << msg;
  }
}

// The seed may be a number or a quoted string of digits, up to 2^64 − 1; anything else fails.
TEST(DisturbanceModelTest, ConfigSeedForms) {
  auto seed_of = [](const std::string& text) {
    const ConfigNode root =
        ConfigNode::from_string("model:\n  seed: " + text + "\n", "disturbance.yaml");
    return DisturbanceConfig::from_config(model_section(root)).seed;
  };
  EXPECT_EQ(seed_of("0"), 0u);
  EXPECT_EQ(seed_of("2024"), 2024u);
  EXPECT_EQ(seed_of("\"2024\""), 2024u);
  EXPECT_EQ(seed_of("\"18446744073709551615\""), 18446744073709551615u);  // 2^64 − 1
  EXPECT_THROW(seed_of("\"18446744073709551616\""), ConfigError);         // 2^64
  EXPECT_THROW(seed_of("1.5"), ConfigError);
  EXPECT_THROW(seed_of("\"12a\""), ConfigError);
  EXPECT_THROW(seed_of("\"\""), ConfigError);
  EXPECT_THROW(seed_of("[1, 2]"), ConfigError);
}

// Noise levels and rates must be >= 0; the message names the key.
TEST(DisturbanceModelTest, ConfigRejectsNegativeNoise) {
  const ConfigNode root =
      ConfigNode::from_string("model:\n  force_noise_n: -1\n", "disturbance.yaml");
  try {
    DisturbanceConfig::from_config(model_section(root));
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("model.force_noise_n"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rovsim

namespace rovsim {
namespace {

// preset custom takes its amplitude from force_amplitude_n (section III.A's 100 N), which the
// fixed presets refuse.
TEST(DisturbanceConfigTest, CustomPresetTakesItsAmplitude) {
  const DisturbanceConfig custom = DisturbanceConfig::from_config(ConfigNode::from_string(
      "preset: custom\nforce_amplitude_n: 100\nforce_noise_n: 0\n", "d.yaml"));
  EXPECT_EQ(custom.preset, DisturbancePreset::kCustom);
  EXPECT_DOUBLE_EQ(custom.force_amplitude_n(), 100.0);
  DisturbanceModel model(custom);
  // t = 5 s: Δf_x = A sin(0.1π·5) = A, Δf_y = A cos(0.5π) = 0.
  const DisturbanceSample s = model.sample(5.0);
  EXPECT_NEAR(s.wrench_body[0], 100.0, 1e-9);
  EXPECT_NEAR(s.wrench_body[1], 0.0, 1e-9);
  EXPECT_THROW(
      DisturbanceConfig::from_config(ConfigNode::from_string("preset: custom\n", "d.yaml")),
      ConfigError);
  EXPECT_THROW(DisturbanceConfig::from_config(
                   ConfigNode::from_string("preset: small\nforce_amplitude_n: 100\n", "d.yaml")),
               ConfigError);
  EXPECT_DOUBLE_EQ(
      DisturbanceConfig::from_config(ConfigNode::from_string("preset: large\n", "d.yaml"))
          .force_amplitude_n(),
      1200.0);
}

}  // namespace
}  // namespace rovsim
