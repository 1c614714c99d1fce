#pragma once

#include <dds/dds.h>

#include <memory>
#include <string>

#include "idl/DdsEntity.h"

namespace rmpd::dds {

/** A domain participant: the root of every other entity of one process on one domain.
 *
 * Configuration: with `configFile` empty, Cyclone reads CYCLONEDDS_URI as usual; otherwise the domain
 * is created explicitly from that Cyclone XML file (deploy/cyclonedds-*.xml), whatever CYCLONEDDS_URI
 * says. Several participants of one process on one domain share that domain (Cyclone has one per
 * id and process): the first creates it, the last one deleted deletes it; asking for the same
 * domain from another file is std::invalid_argument. Throws DdsError (and std::invalid_argument for
 * a missing file) naming the problem. */
class Participant {
 public:
  /** With `securityDir`, the participant is secured with that identity (DdsSecurity.h). */
  explicit Participant(dds_domainid_t domain, const std::string& configFile = "", const std::string& securityDir = "");

  dds_entity_t handle() const { return participant_.handle(); }
  dds_domainid_t domainId() const { return domainId_; }

 private:
  struct ExplicitDomain {
    DdsEntity entity;
    std::string uri;
  };
  static std::shared_ptr<ExplicitDomain> explicitDomain(dds_domainid_t domain, const std::string& uri);

  dds_domainid_t domainId_;
  std::shared_ptr<ExplicitDomain> domain_;  // only when created from a file; outlives the participant
  DdsEntity participant_;
};

}  // namespace rmpd::dds
