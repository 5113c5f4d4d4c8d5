#include "inject/inject_settings.h"

namespace rovsim {

InjectSettings InjectSettings::from_config(const ConfigNode& config) {
  InjectSettings s;
  s.dds = DdsSettings::from_config(config.section("dds"));
  s.match_timeout_s = config.get_positive("match_timeout_s", s.match_timeout_s);
  s.confirm_timeout_s = config.get_positive("confirm_timeout_s", s.confirm_timeout_s);
  config.reject_unknown_keys();
  return s;
}

}  // namespace rovsim
