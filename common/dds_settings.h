// The `dds:` section every process file has (kept free of Fast DDS so config tests need none).
#pragma once

#include <cstdint>
#include <string>

#include "common/config.h"

namespace rovsim {

// DDS Security (README "Security"): the folder scripts/secure-setup wrote, and which of its
// identities this process is. Without a folder the participant is open (no DDS Security).
struct DdsSecurity {
  std::string dir;       // "" = open; relative to the YAML file; --secure DIR overrides
  std::string identity;  // DIR/IDENTITY/{cert,key}.pem, permissions.p7s; "" = the process's
                         // own (rov_plant → plant, rov_inject → inject)
  bool enabled() const { return !dir.empty(); }
};

struct DdsSettings {
  int domain_id = 0;             // DDS domain; --domain overrides
  std::uint32_t vehicle_id = 1;  // key of every sample this process writes and reads; --vehicle
  // true: UDP on 127.0.0.1, nothing leaves the machine (the simulation's default); false: UDP
  // on every interface (several hosts). Never shared memory: see dds_participant.cpp.
  bool loopback_only = true;
  DdsSecurity security;
  // One writer per loop topic (common/writer_lock.h): false, the first writer a loop reader
  // hears steers and any other writer's samples are dropped, counted and logged; true, every
  // writer of this vehicle's loop topics is accepted (the explicit way to let a second one in).
  bool accept_any_writer = false;

  static DdsSettings from_config(const ConfigNode& config);
};

}  // namespace rovsim
