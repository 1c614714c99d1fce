#include "idl/DdsSecurity.h"

#include <filesystem>
#include <stdexcept>

namespace rmpd::dds {

namespace fs = std::filesystem;

namespace {

std::string fileUri(const fs::path& dir, const char* name) {
  const fs::path path = fs::absolute(dir / name);
  if (!fs::is_regular_file(path))
    throw std::invalid_argument("DDS Security: " + path.string() +
                                " is missing (deploy/security/make-pki.sh writes every file of an identity)");
  return "file:" + path.string();
}

std::string plugin(const char* name) {
  const fs::path path = fs::path(RMPD_DDS_SECURITY_DIR) / (std::string("lib") + name + ".so");
  if (!fs::is_regular_file(path))
    throw std::invalid_argument("DDS Security: Cyclone's plugin " + path.string() +
                                " is not installed (Debian's libddsc0debian ships it)");
  return path.string();
}

}  // namespace

Qos securedParticipantQos(const std::string& identityDir) {
  const fs::path dir(identityDir);
  if (!fs::is_directory(dir)) throw std::invalid_argument("DDS Security: no identity directory " + identityDir);
  Qos qos;
  qos.property("dds.sec.auth.library.path", plugin("dds_security_auth"))
      .property("dds.sec.auth.library.init", "init_authentication")
      .property("dds.sec.auth.library.finalize", "finalize_authentication")
      .property("dds.sec.crypto.library.path", plugin("dds_security_crypto"))
      .property("dds.sec.crypto.library.init", "init_crypto")
      .property("dds.sec.crypto.library.finalize", "finalize_crypto")
      .property("dds.sec.access.library.path", plugin("dds_security_ac"))
      .property("dds.sec.access.library.init", "init_access_control")
      .property("dds.sec.access.library.finalize", "finalize_access_control")
      .property("dds.sec.auth.identity_ca", fileUri(dir, "identity_ca.pem"))
      .property("dds.sec.auth.identity_certificate", fileUri(dir, "identity.pem"))
      .property("dds.sec.auth.private_key", fileUri(dir, "identity_key.pem"))
      .property("dds.sec.access.permissions_ca", fileUri(dir, "permissions_ca.pem"))
      .property("dds.sec.access.governance", fileUri(dir, "governance.p7s"))
      .property("dds.sec.access.permissions", fileUri(dir, "permissions.p7s"));
  return qos;
}

std::string identityName(const std::string& identityDir) {
  fs::path dir(identityDir);
  if (!dir.has_filename()) dir = dir.parent_path();  // "client-1/"
  return dir.filename().string();
}

}  // namespace rmpd::dds
