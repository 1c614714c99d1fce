#pragma once

#include <dds/dds.h>

#include <memory>
#include <string>
#include <vector>

namespace rmpd::dds {

/** An owned dds_qos_t. Only the policies the project sets deliberately have setters; everything else
 * comes from the Cyclone XML configuration (deploy/) and Cyclone's defaults. */
class Qos {
 public:
  Qos();
  Qos(const Qos& other);
  Qos& operator=(const Qos& other);
  Qos(Qos&&) noexcept = default;
  Qos& operator=(Qos&&) noexcept = default;

  Qos& reliable(dds_duration_t maxBlocking = DDS_MSECS(100));
  Qos& bestEffort();
  Qos& volatileDurability();
  Qos& transientLocal();
  Qos& keepLast(int depth);
  Qos& keepAll();
  /** Liveliness asserted by each write (or dds_assert_liveliness); lost after `lease` without. */
  Qos& manualByTopicLiveliness(dds_duration_t lease);
  Qos& partition(const std::string& name);
  Qos& partitions(const std::vector<std::string>& names);
  /** Readers ignore samples written by their own participant. */
  Qos& ignoreLocalParticipant();
  /** A property (participants: the DDS Security "dds.sec.*" settings, DdsSecurity.h). */
  Qos& property(const std::string& name, const std::string& value);
  /** Samples in XCDR2 (XTypes 1.3), the only representation reader and writer offer. */
  Qos& xcdr2();
  /** Unregistering does not dispose: a dying server's status instance becomes NOT_ALIVE_NO_WRITERS. */
  Qos& noAutoDispose();

  const dds_qos_t* get() const { return qos_.get(); }

 private:
  struct Deleter {
    void operator()(dds_qos_t* qos) const { dds_delete_qos(qos); }
  };
  std::unique_ptr<dds_qos_t, Deleter> qos_;
};

}  // namespace rmpd::dds
