// The `dds:` section every process file has (kept free of Fast DDS so config tests need none).
#pragma once

#include <cstdint>

#include "common/config.h"

namespace rovsim {

struct DdsSettings {
  int domain_id = 0;             // DDS domain; --domain overrides
  std::uint32_t vehicle_id = 1;  // key of every sample this process writes and reads; --vehicle
  // true: UDP on 127.0.0.1 plus shared memory, nothing leaves the machine (the simulation's
  // default); false: Fast DDS's built-in transports on every interface (several hosts).
  bool loopback_only = true;

  static DdsSettings from_config(const ConfigNode& config);
};

}  // namespace rovsim
