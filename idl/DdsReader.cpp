#include "idl/DdsReader.h"

#include <stdexcept>

#include "idl/DdsError.h"
#include "idl/WireConversions.h"

namespace rmpd::dds {

namespace {

InstanceState instanceState(dds_instance_state_t state) {
  switch (state) {
    case DDS_IST_ALIVE:
      return InstanceState::ALIVE;
    case DDS_IST_NOT_ALIVE_DISPOSED:
      return InstanceState::DISPOSED;
    case DDS_IST_NOT_ALIVE_NO_WRITERS:
      break;
  }
  return InstanceState::NO_WRITERS;
}

}  // namespace

template <class M>
Reader<M>::Reader(const Participant& participant, const Topic<M>& topic, const ReaderOptions& options) {
  Qos subscriberQos;
  if (!options.partition.empty()) subscriberQos.partition(options.partition);
  subscriber_ = DdsEntity(dds_create_subscriber(participant.handle(), subscriberQos.get(), nullptr), "dds_create_subscriber");
  Qos readerQos = topicQos<M>();
  if (options.ignoreLocal) readerQos.ignoreLocalParticipant();
  reader_ = DdsEntity(dds_create_reader(subscriber_.handle(), topic.handle(), readerQos.get(), nullptr), "dds_create_reader");
}

template <class M>
std::vector<Sample<M>> Reader<M>::take(std::size_t maxSamples) {
  using Traits = wire::Traits<M>;
  std::vector<void*> buffers(maxSamples, nullptr);  // null buffers: Cyclone lends its own samples
  std::vector<dds_sample_info_t> infos(maxSamples);
  const dds_return_t n = check(dds_take(reader_.handle(), buffers.data(), infos.data(), maxSamples,
                                        static_cast<std::uint32_t>(maxSamples)),
                               "dds_take");
  // The loan goes back whatever happens below (a conversion can run out of memory on a huge scene).
  struct LoanReturn {
    dds_entity_t reader;
    std::vector<void*>& buffers;
    dds_return_t count;
    ~LoanReturn() {
      if (count > 0) (void)dds_return_loan(reader, buffers.data(), count);  // cannot throw from here
    }
  } loanReturn{reader_.handle(), buffers, n};
  std::vector<Sample<M>> samples;
  samples.reserve(static_cast<std::size_t>(n));
  for (dds_return_t i = 0; i < n; ++i) {
    const auto& wire = *static_cast<const typename Traits::Wire*>(buffers[static_cast<std::size_t>(i)]);
    const dds_sample_info_t& info = infos[static_cast<std::size_t>(i)];
    Sample<M> sample;
    sample.validData = info.valid_data;
    sample.instanceState = instanceState(info.instance_state);
    sample.sourceTimestamp = info.source_timestamp;
    if (info.valid_data) {
      try {
        sample.message = Traits::fromWire(wire);
      } catch (const std::exception& e) {
        sample.message = Traits::keyOf(wire);
        sample.error = e.what();
      }
    } else {
      sample.message = Traits::keyOf(wire);  // invalid samples carry the key fields only
    }
    samples.push_back(std::move(sample));
  }
  loanReturn.count = 0;
  if (n > 0) check(dds_return_loan(reader_.handle(), buffers.data(), n), "dds_return_loan");
  return samples;
}

template class Reader<msg::Scene>;
template class Reader<msg::PlanRequest>;
template class Reader<msg::PlanResult>;
template class Reader<msg::PlanFeedback>;
template class Reader<msg::Cancel>;
template class Reader<msg::Claim>;
template class Reader<msg::ServerStatus>;

}  // namespace rmpd::dds
