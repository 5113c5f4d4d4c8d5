// DDS Security credentials of one participant (docs/security.md): where they are in the
// folder scripts/secure-setup writes, and the checks that turn a bad file into one clear line
// before any participant exists.
#pragma once

#include <optional>
#include <string>

#include "common/dds_settings.h"

namespace rovsim {

// Absolute paths of what Fast DDS's builtin PKI-DH and Access-Permissions plugins read.
struct SecurityFiles {
  std::string ca_certificate;        // DIR/ca/cert.pem: identity CA and permissions CA
  std::string governance;            // DIR/governance.p7s
  std::string identity_certificate;  // DIR/IDENTITY/cert.pem
  std::string private_key;           // DIR/IDENTITY/key.pem
  std::string permissions;           // DIR/IDENTITY/permissions.p7s
};

SecurityFiles security_files(const DdsSecurity& security);

// The identity a process uses unless its YAML names one: "rov_plant" → "plant",
// "rov_monitor echo" → "monitor".
std::string default_identity(const std::string& process_name);

// Throws ConfigError naming the file and the problem unless every file exists and is readable,
// both certificates are within their dates, the identity certificate is signed by the CA and
// matches the private key, and both documents carry a valid S/MIME signature of the CA.
void check_security_files(const DdsSecurity& security);

// --secure DIR (relative to the working directory) over the YAML's dds.security.dir, the
// default identity when none is named, and, when security is on, check_security_files.
void apply_secure_option(DdsSettings& dds, const std::optional<std::string>& secure_dir,
                         const std::string& process_name);

}  // namespace rovsim
