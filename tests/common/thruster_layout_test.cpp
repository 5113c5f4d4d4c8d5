// Tests of common/thruster_layout.h: the DESIGN.md §5 layout, its B matrix and YAML validation.
#include "common/thruster_layout.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

namespace rovsim {
namespace {

constexpr double kTol = 1e-12;
constexpr const char* kFile = "vehicle.yaml";

std::string layout_error(const std::string& yaml) {
  try {
    ThrusterLayout::from_config(ConfigNode::from_string(yaml, kFile));
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ConfigError for:\n" << yaml;
  return "";
}

// The default layout written out as YAML; `override_entry` replaces entry `index` if >= 0.
std::string layout_yaml(int index = -1, const std::string& override_entry = "") {
  const ThrusterLayout d = ThrusterLayout::paper_default();
  std::string yaml = "thrusters:\n";
  for (int i = 0; i < kThrusterCount; ++i) {
    if (i == index) {
      yaml += "  - " + override_entry + "\n";
      continue;
    }
    auto list = [](const Vector3d& v) {
      return "[" + std::to_string(v.x()) + ", " + std::to_string(v.y()) + ", " +
             std::to_string(v.z()) + "]";
    };
    yaml += "  - {position: " + list(d.position[i]) + ", direction: " + list(d.direction[i]) +
            ", max_thrust_n: 5000}\n";
  }
  return yaml;
}

// Proves B's columns are [d_i ; r_i × d_i]: thruster 1 at (1.2, 0.8, 0) pushing (c, −c, 0),
// c = √½, gives force (c, −c, 0) and moment r × d = (0, 0, 1.2·(−c) − 0.8·c) = (0, 0, −2c).
TEST(ThrusterLayoutTest, ConfigurationMatrixColumnsAreForceAndMoment) {
  const double c = std::sqrt(0.5);
  const ConfigurationMatrix b = ThrusterLayout::paper_default().configuration_matrix();
  Vector6d expected;
  expected << c, -c, 0.0, 0.0, 0.0, -2.0 * c;
  EXPECT_TRUE(b.col(0).isApprox(expected, kTol)) << b.col(0).transpose();
  // Thruster 5 at (1, 0.7, −0.3) pushing (0, 0, 1): moment (0.7, −1, 0).
  expected << 0.0, 0.0, 1.0, 0.7, -1.0, 0.0;
  EXPECT_TRUE(b.col(4).isApprox(expected, kTol)) << b.col(4).transpose();
  Eigen::FullPivLU<ConfigurationMatrix> lu(b);
  EXPECT_EQ(lu.rank(), kDof);
}

// Proves the default layout written out as YAML is accepted and reproduces the same matrix.
TEST(ThrusterLayoutTest, FromConfigAcceptsDefault) {
  const ConfigurationMatrix b = ThrusterLayout::paper_default().configuration_matrix();
  const ThrusterLayout read =
      ThrusterLayout::from_config(ConfigNode::from_string(layout_yaml(), kFile));
  EXPECT_TRUE(read.configuration_matrix().isApprox(b, 1e-6));  // YAML holds 6 decimals
  EXPECT_DOUBLE_EQ(read.max_thrust[7], 5000.0);
}

// Proves an empty file, an absent or null `thrusters` key and an empty list are refused
// instead of silently giving the built-in layout.
TEST(ThrusterLayoutTest, FromConfigRefusesAnEmptyLayout) {
  EXPECT_EQ(layout_error(""),
            std::string(kFile) + ": key 'thrusters': missing: a layout file lists its 8 thrusters");
  EXPECT_EQ(layout_error("{}"), layout_error(""));
  EXPECT_EQ(layout_error("thrusters:\n"), layout_error(""));
  EXPECT_EQ(layout_error("thrusters: []\n"),
            std::string(kFile) + ": key 'thrusters': expected 8 thrusters, got 0");
}

// Proves max_wrench is Σ_j |B_ij| f_max_j per axis, worked out by hand for DESIGN.md §5:
// surge and sway 4 · c · 5000 = 14142 N (c = √½), heave 4 · 5000 = 20000 N, roll 4 · 0.7 · 5000
// = 14000 N·m, pitch 4 · 1.0 · 5000 = 20000 N·m, yaw 4 · 2c · 5000 = 28284 N·m; and that it is
// reached: thrusts of ±f_max with the signs of row 0 give exactly the surge bound.
TEST(ThrusterLayoutTest, MaxWrenchIsTheMostEachAxisCanReach) {
  const ThrusterLayout layout = ThrusterLayout::paper_default();
  const double c = std::sqrt(0.5);
  Vector6d expected;
  expected << 4 * c * 5000, 4 * c * 5000, 20000, 14000, 20000, 4 * 2 * c * 5000;
  EXPECT_TRUE(layout.max_wrench().isApprox(expected, 1e-12)) << layout.max_wrench().transpose();
  const ConfigurationMatrix b = layout.configuration_matrix();
  ThrustVector f;
  for (int j = 0; j < kThrusterCount; ++j) f[j] = (b(0, j) >= 0 ? 1.0 : -1.0) * 5000.0;
  EXPECT_NEAR((b * f)[0], expected[0], 1e-9);
  ThrusterLayout weak = layout;
  weak.max_thrust.setConstant(1000.0);
  EXPECT_TRUE(weak.max_wrench().isApprox(expected / 5.0, 1e-12));
}

// Proves a direction is normalised on load: (0, 0, 2) becomes (0, 0, 1).
TEST(ThrusterLayoutTest, FromConfigNormalisesDirection) {
  const ThrusterLayout layout = ThrusterLayout::from_config(ConfigNode::from_string(
      layout_yaml(4, "{position: [1.0, 0.7, -0.3], direction: [0, 0, 2]}"), kFile));
  EXPECT_TRUE(layout.direction[4].isApprox(Vector3d::UnitZ(), kTol));
}

// Proves seven entries are rejected with a message that says how many were expected and given.
TEST(ThrusterLayoutTest, FromConfigRejectsSevenEntries) {
  std::string yaml = layout_yaml();
  yaml = yaml.substr(0, yaml.rfind("  - "));  // drop the eighth entry
  const std::string message = layout_error(yaml);
  EXPECT_NE(message.find("thrusters"), std::string::npos) << message;
  EXPECT_NE(message.find("expected 8"), std::string::npos) << message;
  EXPECT_NE(message.find("got 7"), std::string::npos) << message;
}

// Proves a zero direction is rejected and the message names the entry: thrusters[2].direction.
TEST(ThrusterLayoutTest, FromConfigRejectsZeroDirection) {
  const std::string message =
      layout_error(layout_yaml(2, "{position: [-1.2, 0.8, 0], direction: [0, 0, 0]}"));
  EXPECT_NE(message.find("thrusters[2].direction"), std::string::npos) << message;
}

// Proves a rank-deficient layout is rejected: every thruster pushing along body x gives forces
// (1, 0, 0) and moments r × x̂ = (0, z, −y), so B has rank ≤ 3 (no sway, heave or roll).
TEST(ThrusterLayoutTest, FromConfigRejectsRankDeficientLayout) {
  std::string yaml = "thrusters:\n";
  for (int i = 0; i < kThrusterCount; ++i) {
    yaml += "  - {position: [0, " + std::to_string(0.1 * i) + ", " + std::to_string(-0.05 * i) +
            "], direction: [1, 0, 0]}\n";
  }
  const std::string message = layout_error(yaml);
  EXPECT_NE(message.find("rank"), std::string::npos) << message;
}

// Proves a non-positive max_thrust_n is rejected with its path.
TEST(ThrusterLayoutTest, FromConfigRejectsNonPositiveMaxThrust) {
  const std::string message = layout_error(
      layout_yaml(0, "{position: [1.2, 0.8, 0], direction: [1, -1, 0], max_thrust_n: -5}"));
  EXPECT_NE(message.find("thrusters[0].max_thrust_n"), std::string::npos) << message;
}

}  // namespace
}  // namespace rovsim
