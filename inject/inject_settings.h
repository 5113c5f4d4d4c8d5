// rov_inject's own file (config/paper/inject.yaml), optional: without one the defaults apply.
// No DDS.
#pragma once

#include "common/config.h"
#include "common/dds_settings.h"

namespace rovsim {

struct InjectSettings {
  DdsSettings dds;                 // dds: section; --domain / --vehicle override
  double match_timeout_s = 10.0;   // [s] wall time to find the receiving node on DDS
  double confirm_timeout_s = 5.0;  // [s] wall time to wait for the command's echo

  // Reads dds.*, match_timeout_s, confirm_timeout_s (both > 0) and rejects unknown keys.
  static InjectSettings from_config(const ConfigNode& config);
};

}  // namespace rovsim
