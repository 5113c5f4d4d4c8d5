#include "common/dds_settings.h"

namespace rovsim {

DdsSettings DdsSettings::from_config(const ConfigNode& config) {
  DdsSettings s;
  s.domain_id = config.get("domain_id", s.domain_id);
  if (s.domain_id < 0 || s.domain_id > 232) config.fail("domain_id", "must be in [0, 232]");
  const int vehicle = config.get("vehicle_id", static_cast<int>(s.vehicle_id));
  if (vehicle < 0) config.fail("vehicle_id", "must be >= 0");
  s.vehicle_id = static_cast<std::uint32_t>(vehicle);
  s.loopback_only = config.get("loopback_only", s.loopback_only);
  s.accept_any_writer = config.get("accept_any_writer", s.accept_any_writer);
  const ConfigNode security = config.section("security");
  s.security.dir = security.get("dir", std::string());
  if (!s.security.dir.empty()) s.security.dir = security.resolve_path("dir", "");
  s.security.identity = security.get("identity", std::string());
  if (s.security.identity.find('/') != std::string::npos) {
    security.fail("identity", "must be a name in the security folder, not a path");
  }
  return s;
}

}  // namespace rovsim
