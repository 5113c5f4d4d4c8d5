// The `dds:` section every process file has (kept free of Fast DDS so config tests need none).
#pragma once

#include <cstdint>

#include "common/config.h"

namespace rovsim {

struct DdsSettings {
  int domain_id = 0;             // DDS domain; --domain overrides
  std::uint32_t vehicle_id = 1;  // key of every sample this process writes and reads; --vehicle
  // true: UDP on 127.0.0.1, nothing leaves the machine (the simulation's default); false: UDP
  // on every interface (several hosts). Never shared memory: see dds_participant.cpp.
  bool loopback_only = true;

  static DdsSettings from_config(const ConfigNode& config);
};

}  // namespace rovsim
