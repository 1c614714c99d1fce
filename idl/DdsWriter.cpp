#include "idl/DdsWriter.h"

#include <algorithm>

#include "idl/DdsError.h"
#include "idl/DdsWaitSet.h"
#include "idl/WireConversions.h"

namespace rmpd::dds {

template <class M>
Writer<M>::Writer(const Participant& participant, const Topic<M>& topic, const WriterOptions& options) {
  Qos publisherQos;
  if (!options.partition.empty()) publisherQos.partition(options.partition);
  publisher_ = DdsEntity(dds_create_publisher(participant.handle(), publisherQos.get(), nullptr), "dds_create_publisher");
  Qos writerQos = topicQos<M>();
  if (!options.autoDispose) writerQos.noAutoDispose();
  writer_ = DdsEntity(dds_create_writer(publisher_.handle(), topic.handle(), writerQos.get(), nullptr), "dds_create_writer");
}

template <class M>
void Writer<M>::write(const M& message) {
  const typename wire::Traits<M>::OwnedWire wire(message);
  check(dds_write(writer_.handle(), wire.get()), "dds_write");
}

template <class M>
void Writer<M>::dispose(const M& message) {
  const typename wire::Traits<M>::OwnedWire wire(message);
  check(dds_dispose(writer_.handle(), wire.get()), "dds_dispose");
}

template <class M>
void Writer<M>::assertLiveliness() {
  check(dds_assert_liveliness(writer_.handle()), "dds_assert_liveliness");
}

template <class M>
int Writer<M>::matchedReaders() const {
  dds_publication_matched_status_t status;
  check(dds_get_publication_matched_status(writer_.handle(), &status), "dds_get_publication_matched_status");
  return static_cast<int>(status.current_count);
}

template <class M>
void Writer<M>::notifyMatches() const {
  check(dds_set_status_mask(writer_.handle(), DDS_PUBLICATION_MATCHED_STATUS), "dds_set_status_mask");
}

template <class M>
bool Writer<M>::waitForReaders(int count, std::chrono::nanoseconds timeout) const {
  const dds_time_t deadline = dds_time() + static_cast<dds_duration_t>(timeout.count());
  notifyMatches();
  WaitSet waitSet(dds_get_participant(writer_.handle()));
  waitSet.attach(writer_.handle(), 0);
  while (matchedReaders() < count) {
    const dds_time_t now = dds_time();
    if (now >= deadline) return false;
    // Reading the status above reset its trigger; the wait wakes on the next match. Short slices
    // all the same: another thread reading the status may have reset the trigger first.
    waitSet.wait(std::min(std::chrono::nanoseconds(deadline - now), std::chrono::nanoseconds(std::chrono::milliseconds(50))));
  }
  return true;
}

template class Writer<msg::Scene>;
template class Writer<msg::PlanRequest>;
template class Writer<msg::PlanResult>;
template class Writer<msg::PlanFeedback>;
template class Writer<msg::Cancel>;
template class Writer<msg::Claim>;
template class Writer<msg::ServerStatus>;

}  // namespace rmpd::dds
