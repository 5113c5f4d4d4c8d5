#include "inject/inject_settings.h"

#include <string>

#include <gtest/gtest.h>

namespace rovsim {
namespace {

// The shipped config/paper/inject.yaml loads and holds the defaults; unknown keys are refused.
TEST(InjectSettingsTest, SettingsFile) {
  const InjectSettings shipped = InjectSettings::from_config(
      ConfigNode::load_file(std::string(ROVSIM_SOURCE_DIR) + "/config/paper/inject.yaml"));
  const InjectSettings defaults;
  EXPECT_EQ(shipped.match_timeout_s, defaults.match_timeout_s);
  EXPECT_EQ(shipped.confirm_timeout_s, defaults.confirm_timeout_s);
  EXPECT_EQ(shipped.dds.domain_id, 0);
  EXPECT_THROW(InjectSettings::from_config(ConfigNode::from_string("wait_s: 3\n", "inject.yaml")),
               ConfigError);
  EXPECT_THROW(
      InjectSettings::from_config(ConfigNode::from_string("confirm_timeout_s: 0\n", "inject.yaml")),
      ConfigError);
}

}  // namespace
}  // namespace rovsim
