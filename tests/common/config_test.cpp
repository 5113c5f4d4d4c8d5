// Tests of common/config.h: typed reads with defaults, and error messages that name file and key.
#include "common/config.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace rovsim {
namespace {

constexpr const char* kFile = "/configs/vehicle.yaml";  // label only, never opened

// Runs `body`, expects a ConfigError and returns its message ("" if nothing was thrown).
template <typename Body>
std::string config_error(Body body) {
  try {
    body();
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ConfigError";
  return "";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Proves an absent key (or an explicit null) gives the default for every typed read.
TEST(ConfigNodeTest, AbsentKeysGiveDefaults) {
  const ConfigNode config = ConfigNode::from_string("present: 4.5\nempty: ~\n", kFile);
  EXPECT_DOUBLE_EQ(config.get("missing", 1.25), 1.25);
  EXPECT_EQ(config.get("missing", 7), 7);
  EXPECT_TRUE(config.get("missing", true));
  EXPECT_EQ(config.get("missing", "text"), "text");
  EXPECT_TRUE(config.get("missing", Vector3d(1, 2, 3)).isApprox(Vector3d(1, 2, 3)));
  EXPECT_DOUBLE_EQ(config.get("empty", 2.0), 2.0);
  EXPECT_DOUBLE_EQ(config.get("present", 0.0), 4.5);
  EXPECT_FALSE(config.has("missing"));
  EXPECT_FALSE(config.has("empty"));
  EXPECT_TRUE(config.has("present"));
  // Sections and lists that are absent are empty, and their keys give defaults too.
  EXPECT_DOUBLE_EQ(config.section("nothing").get("rate_hz", 200.0), 200.0);
  EXPECT_TRUE(config.list("nothing").empty());
}

// Proves the typed reads return what the file holds (numbers, integers, booleans, vectors).
TEST(ConfigNodeTest, ReadsPresentValues) {
  const ConfigNode config = ConfigNode::from_string(
      "mass: 2500\ncount: 8\nenabled: false\nname: paper\nr_b: [0, 0, -0.5]\n"
      "six: [1, 2, 3, 4, 5, 6]\nplant: {rate_hz: 1000}\n",
      kFile);
  EXPECT_DOUBLE_EQ(config.get("mass", 0.0), 2500.0);
  EXPECT_EQ(config.get("count", 0), 8);
  EXPECT_FALSE(config.get("enabled", true));
  EXPECT_EQ(config.get("name", "x"), "paper");
  EXPECT_TRUE(config.get("r_b", Vector3d(Vector3d::Zero())).isApprox(Vector3d(0, 0, -0.5)));
  EXPECT_DOUBLE_EQ(config.get("six", Vector6d(Vector6d::Zero()))[5], 6.0);
  EXPECT_DOUBLE_EQ(config.section("plant").get("rate_hz", 0.0), 1000.0);
}

// Proves a value of the wrong type is an error whose message names the file, the key and the value.
TEST(ConfigNodeTest, WrongTypeNamesFileAndKey) {
  const ConfigNode config =
      ConfigNode::from_string("mass_kg: heavy\nplant: {rate_hz: [1, 2]}\nr_b: [0, 0]\n", kFile);
  const std::string scalar = config_error([&] { config.get("mass_kg", 1.0); });
  EXPECT_TRUE(contains(scalar, kFile)) << scalar;
  EXPECT_TRUE(contains(scalar, "mass_kg")) << scalar;
  EXPECT_TRUE(contains(scalar, "heavy")) << scalar;

  const std::string nested = config_error([&] { config.section("plant").get("rate_hz", 1.0); });
  EXPECT_TRUE(contains(nested, kFile)) << nested;
  EXPECT_TRUE(contains(nested, "plant.rate_hz")) << nested;

  const std::string vector = config_error([&] { config.get("r_b", Vector3d(Vector3d::Zero())); });
  EXPECT_TRUE(contains(vector, "r_b")) << vector;
  EXPECT_TRUE(contains(vector, "3 numbers")) << vector;

  const std::string integer = config_error([&] { config.get("mass_kg", 1); });
  EXPECT_TRUE(contains(integer, "mass_kg")) << integer;
}

// Proves a key nothing read is rejected by name, nested ones with their full path, and that a
// file whose keys were all read passes.
TEST(ConfigNodeTest, UnknownKeyRejectedWithItsName) {
  const ConfigNode config = ConfigNode::from_string(
      "mass_kg: 2500\nmas_kg: 2400\nplant: {rate_hz: 1, rat_hz: 2}\n", kFile);
  config.get("mass_kg", 0.0);
  config.section("plant").get("rate_hz", 0.0);
  const std::string message = config_error([&] { config.reject_unknown_keys(); });
  EXPECT_TRUE(contains(message, kFile)) << message;
  EXPECT_TRUE(contains(message, "'mas_kg'")) << message;
  EXPECT_TRUE(contains(message, "'plant.rat_hz'")) << message;
  EXPECT_FALSE(contains(message, "'mass_kg'")) << message;

  const ConfigNode clean = ConfigNode::from_string("mass_kg: 2500\n", kFile);
  clean.get("mass_kg", 0.0);
  EXPECT_NO_THROW(clean.reject_unknown_keys());
}

// Proves get_positive rejects negative and zero values with the key and value in the message,
// and that get_non_negative / get_in_range / get_choice check their ranges too.
TEST(ConfigNodeTest, RangeChecksRejectBadValues) {
  const ConfigNode config =
      ConfigNode::from_string("mass_kg: -3\nzero: 0\nratio: 1.5\nmode: fast\n", kFile);
  const std::string negative = config_error([&] { config.get_positive("mass_kg", 1.0); });
  EXPECT_TRUE(contains(negative, "mass_kg")) << negative;
  EXPECT_TRUE(contains(negative, "-3")) << negative;
  EXPECT_TRUE(contains(negative, "> 0")) << negative;
  config_error([&] { config.get_positive("zero", 1.0); });
  EXPECT_DOUBLE_EQ(config.get_non_negative("zero", 1.0), 0.0);
  config_error([&] { config.get_non_negative("mass_kg", 1.0); });
  const std::string range = config_error([&] { config.get_in_range("ratio", 0.5, 0.0, 1.0); });
  EXPECT_TRUE(contains(range, "ratio")) << range;
  const std::string choice = config_error([&] {
    config.get_choice("mode", "slow", {"slow", "medium"});
  });
  EXPECT_TRUE(contains(choice, "fast")) << choice;
  EXPECT_TRUE(contains(choice, "slow, medium")) << choice;
}

// Proves entries of a list carry paths like `thrusters[1].position` into error messages and into
// the unknown-key check.
TEST(ConfigNodeTest, ListPathsAppearInMessages) {
  const ConfigNode config = ConfigNode::from_string(
      "thrusters:\n"
      "  - {position: [1, 0, 0]}\n"
      "  - {position: [1, 0], directoin: [1, 0, 0]}\n",
      kFile);
  const std::vector<ConfigNode> entries = config.list("thrusters");
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_NO_THROW(entries[0].get("position", Vector3d(Vector3d::Zero())));
  const std::string message =
      config_error([&] { entries[1].get("position", Vector3d(Vector3d::Zero())); });
  EXPECT_TRUE(contains(message, "thrusters[1].position")) << message;
  EXPECT_TRUE(contains(message, kFile)) << message;

  const std::string unknown = config_error([&] { config.reject_unknown_keys(); });
  EXPECT_TRUE(contains(unknown, "thrusters[1].directoin")) << unknown;

  const ConfigNode not_maps = ConfigNode::from_string("thrusters: [1, 2]\n", kFile);
  const std::string element = config_error([&] { not_maps.list("thrusters"); });
  EXPECT_TRUE(contains(element, "thrusters[0]")) << element;
}

// Proves resolve_path is relative to the folder of the file that names the path, and leaves an
// absolute path alone.
TEST(ConfigNodeTest, ResolvePathIsRelativeToFileFolder) {
  const ConfigNode config = ConfigNode::from_string(
      "vehicle: ../vehicles/paper.yaml\nlog: /var/log/run.csv\n", "/opt/rovsim/config/plant.yaml");
  EXPECT_EQ(config.resolve_path("vehicle", "x.yaml"), "/opt/rovsim/vehicles/paper.yaml");
  EXPECT_EQ(config.resolve_path("log", "x.csv"), "/var/log/run.csv");
  EXPECT_EQ(config.resolve_path("absent", "default.yaml"), "/opt/rovsim/config/default.yaml");
}

// Proves load_file reads a real file (and resolves paths beside it) and reports a missing file.
TEST(ConfigNodeTest, LoadFileReadsAndReportsMissingFile) {
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / "rovsim_config_test";
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "plant.yaml";
  {
    std::ofstream out(file);
    out << "rate_hz: 1000\nvehicle: vehicle.yaml\n";
  }
  const ConfigNode config = ConfigNode::load_file(file.string());
  EXPECT_DOUBLE_EQ(config.get("rate_hz", 0.0), 1000.0);
  EXPECT_EQ(config.resolve_path("vehicle", ""), (dir / "vehicle.yaml").lexically_normal().string());

  const std::string missing = (dir / "absent.yaml").string();
  const std::string message = config_error([&] { ConfigNode::load_file(missing); });
  EXPECT_TRUE(contains(message, missing)) << message;

  const std::string bad = config_error([&] { ConfigNode::from_string("a: [1, 2", kFile); });
  EXPECT_TRUE(contains(bad, kFile)) << bad;
  std::filesystem::remove_all(dir);
}

// Proves a directory given as a config file is refused as a directory, not as a missing file.
TEST(ConfigNodeTest, LoadFileRefusesADirectory) {
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / "rovsim_config_dir_test";
  std::filesystem::create_directories(dir);
  const std::string message = config_error([&] { ConfigNode::load_file(dir.string()); });
  EXPECT_EQ(message, dir.string() + ": is a directory, not a YAML file");
  std::filesystem::remove_all(dir);
}

// Proves get_rate_hz accepts (0, max], and names the key with the bound or the sign otherwise.
TEST(ConfigNodeTest, RateHasAnUpperBound) {
  const ConfigNode config =
      ConfigNode::from_string("ok: 1000\nfast: 1e9\nzero: 0\nrates: {state_hz: 1001}\n", kFile);
  EXPECT_DOUBLE_EQ(config.get_rate_hz("ok", 1.0, kMaxStateHz), 1000.0);
  EXPECT_DOUBLE_EQ(config.get_rate_hz("absent", 200.0, kMaxStateHz), 200.0);
  EXPECT_EQ(config_error([&] { config.get_rate_hz("fast", 1.0, kMaxPhysicsHz); }),
            std::string(kFile) +
                ": key 'fast': must be <= 10000 Hz (what this process can honour), got 1e+09");
  EXPECT_TRUE(contains(config_error([&] { config.get_rate_hz("zero", 1.0, 10.0); }),
                       "key 'zero': must be > 0, got 0"));
  const ConfigNode rates = config.section("rates");
  EXPECT_TRUE(contains(config_error([&] { rates.get_rate_hz("state_hz", 1.0, kMaxStateHz); }),
                       "key 'rates.state_hz': must be <= 1000 Hz"));
}

}  // namespace
}  // namespace rovsim
