#include "controller/controller_config.h"

#include "common/dds_settings.h"

#include <gtest/gtest.h>

namespace rovsim {
namespace {

const std::string kShipped = std::string(ROVSIM_SOURCE_DIR) + "/config/paper/controller.yaml";

// The shipped file loads, names no unknown key, and selects the tuned ASM preset.
TEST(ControllerConfigTest, ShippedFileLoads) {
  const ConfigNode file = ConfigNode::load_file(kShipped);
  const ControllerConfig config = ControllerConfig::from_config(file);
  DdsSettings::from_config(file.section("dds"));      // read by every node's main
  EXPECT_EQ(file.get("cpus", std::string("?")), "");  // so is cpus (any CPU, as shipped)
  // Read by controller/main.cpp itself (the failsafe is the node's, not the law's).
  EXPECT_DOUBLE_EQ(file.section("failsafe").get("timeout_s", 0.0), 0.2);
  EXPECT_NO_THROW(file.reject_unknown_keys());
  EXPECT_EQ(config.law, ControlLaw::kAsm);
  EXPECT_EQ(config.gains_preset, "tuned");
  EXPECT_EQ(config.reference, ReferenceKind::kSpiral);
  EXPECT_DOUBLE_EQ(config.rate_hz, 200.0);
  EXPECT_TRUE(config.schedule.empty());  // the paper's run has no scheduled event
}

// `schedule:` is read with the rest: sorted, and a bad entry names the file and the key.
TEST(ControllerConfigTest, ScheduleLoadsAndIsChecked) {
  const std::string base =
      "model_file: " + std::string(ROVSIM_SOURCE_DIR) + "/config/paper/vehicle.yaml\n";
  const ControllerConfig config = ControllerConfig::from_config(ConfigNode::from_string(
      base + "schedule: [{at_s: 20, command: spiral}, {at_s: 12, command: hold}]\n",
      "controller.yaml"));
  ASSERT_EQ(config.schedule.size(), 2u);
  EXPECT_EQ(config.schedule.events()[0].text, "hold");
  try {
    ControllerConfig::from_config(ConfigNode::from_string(
        base + "schedule: [{at_s: 1, command: \"law pid\"}]\n", "controller.yaml"));
    FAIL() << "law pid loaded";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("controller.yaml: key 'schedule[0].command'"),
              std::string::npos)
        << e.what();
  }
}

// The paper preset carries Table 3 literally and inherits ε and σ from the tuned preset.
TEST(ControllerConfigTest, PaperPresetIsTable3) {
  const std::string yaml =
      "model_file: " + std::string(ROVSIM_SOURCE_DIR) + "/config/paper/vehicle.yaml\n" +
      "gains: paper_table3\n"
      "presets:\n"
      "  tuned: {epsilon: [0.2, 0.2, 0.2, 0.2, 0.2, 0.2]}\n"
      "  paper_table3: {lambda: [250, 250, 275, 0, 0, 200], g: [1350, 1300, 2400, 10, 10, 135],"
      " r: [2, 2, 2, 1, 1, 2], alpha: 2, gamma0: 0.1}\n";
  const ControllerConfig config =
      ControllerConfig::from_config(ConfigNode::from_string(yaml, "controller.yaml"));
  EXPECT_DOUBLE_EQ(config.gains.lambda[2], 275.0);
  EXPECT_DOUBLE_EQ(config.gains.g[5], 135.0);
  EXPECT_DOUBLE_EQ(config.gains.epsilon[0], 0.2);
}

// The 20 % model error scales mass terms and damping terms of the nominal model.
TEST(ControllerConfigTest, ModelErrorScalesTheNominalModel) {
  const std::string yaml = "model_file: " + std::string(ROVSIM_SOURCE_DIR) +
                           "/config/paper/vehicle.yaml\n"
                           "model_error: {mass_scale: 1.2, damping_scale: 0.8}\n";
  const ControllerConfig config =
      ControllerConfig::from_config(ConfigNode::from_string(yaml, "controller.yaml"));
  EXPECT_DOUBLE_EQ(config.nominal_model.mass, 2500.0 * 1.2);
  EXPECT_DOUBLE_EQ(config.nominal_model.added_mass[0], -1636.0 * 1.2);
  EXPECT_DOUBLE_EQ(config.nominal_model.linear_damping[0], -3610.0 * 0.8);
}

// Bad values name the file and the key.
TEST(ControllerConfigTest, BadValuesNameFileAndKey) {
  const auto error_of = [](const std::string& yaml) -> std::string {
    try {
      ControllerConfig::from_config(ConfigNode::from_string(yaml, "ctl.yaml"));
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error_of("law: pid\n").find("ctl.yaml: key 'law'"), std::string::npos);
  EXPECT_NE(error_of("rate_hz: -5\n").find("key 'rate_hz': must be > 0"), std::string::npos);
  EXPECT_NE(error_of("presets: {tuned: {gamma0: 0}}\n").find("presets.tuned.gamma0"),
            std::string::npos);
  EXPECT_NE(error_of("presets: {tuned: {lambda: [1, 2]}}\n").find("a list of 6 numbers"),
            std::string::npos);
}

}  // namespace
}  // namespace rovsim

namespace rovsim {
namespace {

// law: open_loop selects the fixed wrench of section III.A unless the file gives another.
TEST(ControllerConfigTest, OpenLoopLawCarriesItsWrench) {
  const std::string model =
      "model_file: " + std::string(ROVSIM_SOURCE_DIR) + "/config/paper/vehicle.yaml\n";
  ControllerConfig config =
      ControllerConfig::from_config(ConfigNode::from_string(model + "law: open_loop\n", "c.yaml"));
  EXPECT_TRUE(config.open_loop);
  EXPECT_EQ(config.open_loop_wrench, (Vector6d() << 1000, 1000, 0, 0, 0, 100).finished());
  config = ControllerConfig::from_config(ConfigNode::from_string(
      model + "law: open_loop\nopen_loop_wrench: [1, 2, 3, 4, 5, 6]\n", "c.yaml"));
  EXPECT_EQ(config.open_loop_wrench[5], 6.0);
  config = ControllerConfig::from_config(ConfigNode::from_string(model + "law: smc\n", "c.yaml"));
  EXPECT_FALSE(config.open_loop);
  EXPECT_EQ(config.law, ControlLaw::kSmc);
}

// The shipped file's steering: section is read (live steering limits, bumpless transfer time).
TEST(ControllerConfigTest, SteeringKeysAreRead) {
  const ControllerConfig shipped = ControllerConfig::from_config(ConfigNode::load_file(kShipped));
  EXPECT_DOUBLE_EQ(shipped.law_transfer_s, 2.0);
  EXPECT_DOUBLE_EQ(shipped.steering.max_speed_m_s, 0.5);
  const std::string yaml = "model_file: " + std::string(ROVSIM_SOURCE_DIR) +
                           "/config/paper/vehicle.yaml\nsteering: {law_transfer_s: 0.5, "
                           "min_transition_s: 4}\n";
  const ControllerConfig config =
      ControllerConfig::from_config(ConfigNode::from_string(yaml, "controller.yaml"));
  EXPECT_DOUBLE_EQ(config.law_transfer_s, 0.5);
  EXPECT_DOUBLE_EQ(config.steering.min_transition_s, 4.0);
  const std::string bad = "model_file: " + std::string(ROVSIM_SOURCE_DIR) +
                          "/config/paper/vehicle.yaml\nsteering: {law_transfer_s: 0}\n";
  EXPECT_THROW(ControllerConfig::from_config(ConfigNode::from_string(bad, "controller.yaml")),
               ConfigError);
}

}  // namespace
}  // namespace rovsim
