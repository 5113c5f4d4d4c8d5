#include "common/dds_security.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include <openssl/bio.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>

namespace rovsim {

namespace {

namespace fs = std::filesystem;

template <typename T, void (*Free)(T*)>
struct Deleter {
  void operator()(T* p) const { Free(p); }
};
using X509Ptr = std::unique_ptr<X509, Deleter<X509, X509_free>>;
using KeyPtr = std::unique_ptr<EVP_PKEY, Deleter<EVP_PKEY, EVP_PKEY_free>>;
using BioPtr = std::unique_ptr<BIO, Deleter<BIO, BIO_free_all>>;
using Pkcs7Ptr = std::unique_ptr<PKCS7, Deleter<PKCS7, PKCS7_free>>;
using StorePtr = std::unique_ptr<X509_STORE, Deleter<X509_STORE, X509_STORE_free>>;

[[noreturn]] void fail(const std::string& file, const std::string& what) {
  throw ConfigError("security: " + file + ": " + what + " (scripts/secure-setup DIR writes it)");
}

void check_readable(const std::string& file) {
  if (!fs::exists(file)) fail(file, "missing");
  std::ifstream in(file);
  if (!in) fail(file, "not readable");
}

BioPtr open_file(const std::string& file) {
  check_readable(file);
  BioPtr bio(BIO_new_file(file.c_str(), "r"));
  if (!bio) fail(file, "not readable");
  return bio;
}

X509Ptr read_certificate(const std::string& file) {
  BioPtr bio = open_file(file);
  X509Ptr cert(PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr));
  if (!cert) fail(file, "not a PEM certificate");
  if (X509_cmp_current_time(X509_get0_notBefore(cert.get())) >= 0) fail(file, "not yet valid");
  if (X509_cmp_current_time(X509_get0_notAfter(cert.get())) <= 0) fail(file, "expired");
  return cert;
}

// `openssl smime -verify -CAfile CA` of a signed document.
void check_signed_by(const std::string& file, X509* ca, const std::string& ca_file) {
  BioPtr bio = open_file(file);
  BIO* content = nullptr;
  Pkcs7Ptr p7(SMIME_read_PKCS7(bio.get(), &content));
  BioPtr content_owner(content);
  if (!p7) fail(file, "not signed (no S/MIME signature)");
  StorePtr store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca);
  BioPtr out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content, out.get(), PKCS7_TEXT) != 1) {
    fail(file, "its signature does not verify against " + ca_file);
  }
}

}  // namespace

SecurityFiles security_files(const DdsSecurity& security) {
  const fs::path dir = fs::absolute(security.dir).lexically_normal();
  const fs::path id = dir / security.identity;
  return {(dir / "ca" / "cert.pem").string(), (dir / "governance.p7s").string(),
          (id / "cert.pem").string(), (id / "key.pem").string(), (id / "permissions.p7s").string()};
}

std::string default_identity(const std::string& process_name) {
  std::string name = process_name.substr(0, process_name.find(' '));
  if (name.rfind("rov_", 0) == 0) name = name.substr(4);
  return name;
}

void check_security_files(const DdsSecurity& security) {
  if (!fs::is_directory(security.dir)) {
    throw ConfigError("security: " + security.dir +
                      ": no such folder (scripts/secure-setup DIR writes it)");
  }
  const SecurityFiles files = security_files(security);
  const X509Ptr ca = read_certificate(files.ca_certificate);
  const X509Ptr cert = read_certificate(files.identity_certificate);
  KeyPtr ca_key(X509_get_pubkey(ca.get()));
  if (!ca_key || X509_verify(cert.get(), ca_key.get()) != 1) {
    fail(files.identity_certificate, "not signed by " + files.ca_certificate);
  }
  BioPtr key_bio = open_file(files.private_key);
  KeyPtr key(PEM_read_bio_PrivateKey(key_bio.get(), nullptr, nullptr, nullptr));
  if (!key) fail(files.private_key, "not a PEM private key (or it has a pass phrase)");
  if (X509_check_private_key(cert.get(), key.get()) != 1) {
    fail(files.private_key, "does not belong to " + files.identity_certificate);
  }
  check_signed_by(files.governance, ca.get(), files.ca_certificate);
  check_signed_by(files.permissions, ca.get(), files.ca_certificate);
}

void apply_secure_option(DdsSettings& dds, const std::optional<std::string>& secure_dir,
                         const std::string& process_name) {
  if (secure_dir) dds.security.dir = fs::absolute(*secure_dir).lexically_normal().string();
  if (!dds.security.enabled()) return;
  if (dds.security.identity.empty()) dds.security.identity = default_identity(process_name);
  check_security_files(dds.security);
}

}  // namespace rovsim
