#include "idl/DdsQos.h"

#include <stdexcept>

#include "idl/DdsError.h"

namespace rmpd::dds {

namespace {

dds_qos_t* created(dds_qos_t* qos) {
  // dds_create_qos only fails when memory runs out; say so rather than dereference null later.
  if (qos == nullptr) throw std::runtime_error("dds_create_qos: out of memory");
  return qos;
}

}  // namespace

Qos::Qos() : qos_(created(dds_create_qos())) {}

Qos::Qos(const Qos& other) : qos_(created(dds_create_qos())) {
  check(dds_copy_qos(qos_.get(), other.qos_.get()), "dds_copy_qos");
}

Qos& Qos::operator=(const Qos& other) {
  if (this != &other) check(dds_copy_qos(qos_.get(), other.qos_.get()), "dds_copy_qos");
  return *this;
}

// The dds_qset_* functions return void: they cannot fail on a valid qos.
Qos& Qos::reliable(dds_duration_t maxBlocking) {
  dds_qset_reliability(qos_.get(), DDS_RELIABILITY_RELIABLE, maxBlocking);
  return *this;
}

Qos& Qos::bestEffort() {
  dds_qset_reliability(qos_.get(), DDS_RELIABILITY_BEST_EFFORT, 0);
  return *this;
}

Qos& Qos::volatileDurability() {
  dds_qset_durability(qos_.get(), DDS_DURABILITY_VOLATILE);
  return *this;
}

Qos& Qos::transientLocal() {
  dds_qset_durability(qos_.get(), DDS_DURABILITY_TRANSIENT_LOCAL);
  return *this;
}

Qos& Qos::keepLast(int depth) {
  dds_qset_history(qos_.get(), DDS_HISTORY_KEEP_LAST, depth);
  return *this;
}

Qos& Qos::keepAll() {
  dds_qset_history(qos_.get(), DDS_HISTORY_KEEP_ALL, DDS_LENGTH_UNLIMITED);
  return *this;
}

Qos& Qos::manualByTopicLiveliness(dds_duration_t lease) {
  dds_qset_liveliness(qos_.get(), DDS_LIVELINESS_MANUAL_BY_TOPIC, lease);
  return *this;
}

Qos& Qos::partition(const std::string& name) {
  dds_qset_partition1(qos_.get(), name.c_str());
  return *this;
}

Qos& Qos::partitions(const std::vector<std::string>& names) {
  std::vector<const char*> pointers;
  for (const auto& name : names) pointers.push_back(name.c_str());
  dds_qset_partition(qos_.get(), static_cast<std::uint32_t>(pointers.size()), pointers.data());
  return *this;
}

Qos& Qos::ignoreLocalParticipant() {
  dds_qset_ignorelocal(qos_.get(), DDS_IGNORELOCAL_PARTICIPANT);
  return *this;
}

Qos& Qos::property(const std::string& name, const std::string& value) {
  dds_qset_prop(qos_.get(), name.c_str(), value.c_str());
  return *this;
}

Qos& Qos::xcdr2() {
  const dds_data_representation_id_t representation[] = {DDS_DATA_REPRESENTATION_XCDR2};
  dds_qset_data_representation(qos_.get(), 1, representation);
  return *this;
}

Qos& Qos::noAutoDispose() {
  dds_qset_writer_data_lifecycle(qos_.get(), false);
  return *this;
}

}  // namespace rmpd::dds
