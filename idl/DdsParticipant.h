#pragma once

#include <dds/dds.h>

#include <string>

#include "idl/DdsEntity.h"

namespace rmpd::dds {

/** A domain participant: the root of every other entity of one process on one domain.
 *
 * Configuration: with `configFile` empty, Cyclone reads CYCLONEDDS_URI as usual; otherwise the domain
 * is created explicitly from that Cyclone XML file (deploy/cyclonedds-*.xml), whatever CYCLONEDDS_URI
 * says. Throws DdsError (and std::invalid_argument for a missing file) naming the problem. */
class Participant {
 public:
  explicit Participant(dds_domainid_t domain, const std::string& configFile = "");

  dds_entity_t handle() const { return participant_.handle(); }
  dds_domainid_t domainId() const { return domainId_; }

 private:
  dds_domainid_t domainId_;
  DdsEntity domain_;       // only when created explicitly from a file; deleted after the participant
  DdsEntity participant_;
};

}  // namespace rmpd::dds
