#include "idl/DdsParticipant.h"

#include <filesystem>
#include <stdexcept>

#include "idl/DdsError.h"

namespace rmpd::dds {

Participant::Participant(dds_domainid_t domain, const std::string& configFile) : domainId_(domain) {
  if (domain > 232)  // the RTPS port mapping of the DDS spec leaves room for domains 0..232 only
    throw std::invalid_argument("DDS domain id " + std::to_string(domain) + " is out of range 0..232");
  if (!configFile.empty()) {
    std::error_code ec;
    const auto path = std::filesystem::absolute(configFile, ec);
    if (ec || !std::filesystem::is_regular_file(path))
      throw std::invalid_argument("Cyclone DDS configuration file '" + configFile + "' does not exist");
    const std::string uri = "file://" + path.string();
    domain_ = DdsEntity(dds_create_domain(domain, uri.c_str()), ("dds_create_domain from " + configFile).c_str());
  }
  participant_ = DdsEntity(dds_create_participant(domain, nullptr, nullptr), "dds_create_participant");
}

}  // namespace rmpd::dds
