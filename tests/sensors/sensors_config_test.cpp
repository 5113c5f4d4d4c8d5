#include "sensors/sensors_config.h"

#include <string>

#include <gtest/gtest.h>

#include "common/dds_settings.h"

namespace rovsim {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
constexpr double kExact = 1e-15;

// The shipped file loads, every key in it is known (the model's, and rov_sensors' own dds and
// cpus), and its values are the code defaults.
TEST(SensorsConfigTest, ShippedFileMatchesDefaults) {
  const ConfigNode root =
      ConfigNode::load_file(std::string(ROVSIM_SOURCE_DIR) + "/config/paper-sensed/sensors.yaml");
  const SensorsConfig c = SensorsConfig::from_config(root);
  DdsSettings::from_config(root.section("dds"));
  root.get("cpus", std::string());
  root.reject_unknown_keys();
  const SensorsConfig d;
  EXPECT_EQ(c.seed, d.seed);
  EXPECT_EQ(c.dvl.rate_hz, d.dvl.rate_hz);
  EXPECT_EQ(c.dvl.velocity.sigma, d.dvl.velocity.sigma);
  EXPECT_EQ(c.dvl.dropout.probability, d.dvl.dropout.probability);
  EXPECT_EQ(c.dvl.bottom_lock.max_altitude_m, d.dvl.bottom_lock.max_altitude_m);
  EXPECT_EQ(c.depth.depth.quantization, d.depth.depth.quantization);
  EXPECT_EQ(c.depth.depth.bias_walk, d.depth.depth.bias_walk);
  EXPECT_NEAR(c.ahrs.attitude.sigma, d.ahrs.attitude.sigma, kExact);
  EXPECT_NEAR(c.ahrs.heading.sigma, d.ahrs.heading.sigma, kExact);
  EXPECT_NEAR(c.ahrs.gyro.sigma, d.ahrs.gyro.sigma, kExact);
  EXPECT_NEAR(c.ahrs.gyro.bias_walk, d.ahrs.gyro.bias_walk, kExact);
  EXPECT_EQ(c.usbl.range_fraction, d.usbl.range_fraction);
  EXPECT_EQ(c.usbl.quantization_m, d.usbl.quantization_m);
  EXPECT_EQ(c.usbl.latency_s, d.usbl.latency_s);
}

// Angles are degrees in the file: heading sigma 2 reads as 2° in radians.
TEST(SensorsConfigTest, ReadsDegreesAsRadians) {
  const ConfigNode root = ConfigNode::from_string(
      "ahrs: {heading_deg: {sigma: 2}, gyro_deg_s: {bias_walk_per_sqrt_s: 0.001}}\nseed: 42\n",
      "t.yaml");
  const SensorsConfig c = SensorsConfig::from_config(root);
  EXPECT_NEAR(c.ahrs.heading.sigma, 2.0 * kDegToRad, kExact);
  EXPECT_NEAR(c.ahrs.gyro.bias_walk, 0.001 * kDegToRad, kExact);
  EXPECT_EQ(c.seed, 42u);
}

// Bad values are refused with the file, the key and the value in the message.
TEST(SensorsConfigTest, RejectsBadValuesNamingFileKeyValue) {
  const auto message = [](const std::string& yaml) {
    try {
      SensorsConfig::from_config(ConfigNode::from_string(yaml, "s.yaml"));
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(
      message("dvl: {dropout: {probability: 1.5}}").find("s.yaml: key 'dvl.dropout.probability'"),
      std::string::npos);
  EXPECT_NE(
      message("depth: {depth_m: {sigma: -1}}").find("'depth.depth_m.sigma': must be >= 0, got -1"),
      std::string::npos);
  EXPECT_NE(message("usbl: {rate_hz: 0}").find("'usbl.rate_hz'"), std::string::npos);
  EXPECT_NE(
      message("dvl: {bottom_lock: {min_altitude_m: 80}}")
          .find("'dvl.bottom_lock.min_altitude_m': must be below max_altitude_m (75), got 80"),
      std::string::npos);
  EXPECT_NE(message("seed: -3").find("'seed'"), std::string::npos);
}

// A typo is an error, not a silently ignored setting.
TEST(SensorsConfigTest, UnknownKeyIsAnError) {
  const ConfigNode root = ConfigNode::from_string("dvl: {rate_hzz: 4}\n", "s.yaml");
  SensorsConfig::from_config(root);
  EXPECT_THROW(root.reject_unknown_keys(), ConfigError);
}

}  // namespace
}  // namespace rovsim
