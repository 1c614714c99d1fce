#include "idl/DdsParticipant.h"

#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>

#include "idl/DdsError.h"
#include "idl/DdsSecurity.h"

namespace rmpd::dds {

Participant::Participant(dds_domainid_t domain, const std::string& configFile, const std::string& securityDir)
    : domainId_(domain) {
  if (domain > 232)  // the RTPS port mapping of the DDS spec leaves room for domains 0..232 only
    throw std::invalid_argument("DDS domain id " + std::to_string(domain) + " is out of range 0..232");
  if (!configFile.empty()) {
    std::error_code ec;
    const auto path = std::filesystem::absolute(configFile, ec);
    if (ec || !std::filesystem::is_regular_file(path))
      throw std::invalid_argument("Cyclone DDS configuration file '" + configFile + "' does not exist");
    domain_ = explicitDomain(domain, "file://" + path.string());
  }
  if (securityDir.empty()) {
    participant_ = DdsEntity(dds_create_participant(domain, nullptr, nullptr), "dds_create_participant");
  } else {
    const Qos secured = securedParticipantQos(securityDir);
    const dds_entity_t handle = dds_create_participant(domain, secured.get(), nullptr);
    if (handle < 0)
      throw std::invalid_argument("DDS Security: the identity in " + securityDir +
                                  " was refused (a certificate, governance or permissions document that is invalid, "
                                  "not signed by its CA, or tampered with; Cyclone's log says which): " +
                                  dds_strretcode(handle));
    participant_ = DdsEntity(handle, "dds_create_participant");
  }
}

std::shared_ptr<Participant::ExplicitDomain> Participant::explicitDomain(dds_domainid_t domain, const std::string& uri) {
  static std::mutex mutex;
  static std::map<dds_domainid_t, std::weak_ptr<ExplicitDomain>> domains;
  const std::lock_guard lock(mutex);
  if (auto existing = domains[domain].lock()) {
    if (existing->uri != uri)
      throw std::invalid_argument("DDS domain " + std::to_string(domain) + " is already configured in this process from " +
                                  existing->uri + ", not " + uri);
    return existing;
  }
  auto created = std::make_shared<ExplicitDomain>(
      ExplicitDomain{DdsEntity(dds_create_domain(domain, uri.c_str()), ("dds_create_domain from " + uri).c_str()), uri});
  domains[domain] = created;
  return created;
}

}  // namespace rmpd::dds
