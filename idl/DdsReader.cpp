#include "idl/DdsReader.h"

#include <dds/ddsi/ddsi_serdata.h>

#include <cstdint>
#include <cstdlib>
#include <new>
#include <stdexcept>

#include "idl/CdrBounds.h"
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
  if (!options.partitions.empty()) subscriberQos.partitions(options.partitions);
  subscriber_ = DdsEntity(dds_create_subscriber(participant.handle(), subscriberQos.get(), nullptr), "dds_create_subscriber");
  Qos readerQos = topicQos<M>();
  if (options.ignoreLocal) readerQos.ignoreLocalParticipant();
  reader_ = DdsEntity(dds_create_reader(subscriber_.handle(), topic.handle(), readerQos.get(), nullptr), "dds_create_reader");
}

namespace {

/** The sample's serialised form: the 4-byte encapsulation header, then the XCDR body. */
std::vector<unsigned char> serialisedForm(const ddsi_serdata* data) {
  std::vector<unsigned char> bytes(ddsi_serdata_size(data));
  if (!bytes.empty()) ddsi_serdata_to_ser(data, 0, bytes.size(), bytes.data());
  return bytes;
}

/** The encapsulation identifier's second byte: its low bit is set for little endian (DDSI-RTPS 10.2,
 * XTypes 7.6.3.1.2). `bytes` holds at least the 4-byte header. */
bool isBigEndian(const std::vector<unsigned char>& bytes) { return (bytes[1] & 1u) == 0; }

/** "" when the body is within its bytes (CdrBounds.h: why Cyclone 0.10.2 is not trusted with it). */
std::string boundsViolation(const std::vector<unsigned char>& bytes, const std::uint32_t* ops) {
  if (bytes.size() < 4) return "a sample without its encapsulation header";
  return wire::cdrBoundsViolation(bytes.data() + 4, bytes.size() - 4, isBigEndian(bytes), ops);
}

/** A C sample of the topic's type, freed with everything it holds. */
class OwnedSample {
 public:
  explicit OwnedSample(const dds_topic_descriptor_t* descriptor)
      : descriptor_(descriptor), sample_(std::calloc(1, descriptor->m_size)) {
    if (sample_ == nullptr) throw std::bad_alloc();
  }
  ~OwnedSample() { dds_sample_free(sample_, descriptor_, DDS_FREE_ALL); }
  OwnedSample(const OwnedSample&) = delete;
  OwnedSample& operator=(const OwnedSample&) = delete;
  void* get() const { return sample_; }

 private:
  const dds_topic_descriptor_t* descriptor_;
  void* sample_;
};

}  // namespace

template <class M>
std::vector<Sample<M>> Reader<M>::take(std::size_t maxSamples) {
  using Traits = wire::Traits<M>;
  // Taken serialised, so that every sample's bounds are checked before Cyclone decodes it.
  std::vector<ddsi_serdata*> taken(maxSamples, nullptr);
  std::vector<dds_sample_info_t> infos(maxSamples);
  const dds_return_t n = check(dds_takecdr(reader_.handle(), taken.data(), static_cast<std::uint32_t>(maxSamples),
                                           infos.data(), DDS_ANY_STATE),
                               "dds_takecdr");
  // Each reference goes back whatever happens below (a conversion can run out of memory on a huge scene).
  struct References {
    std::vector<ddsi_serdata*>& taken;
    dds_return_t count;
    ~References() {
      for (dds_return_t i = 0; i < count; ++i) ddsi_serdata_unref(taken[static_cast<std::size_t>(i)]);
    }
  } references{taken, n};
  std::vector<Sample<M>> samples;
  samples.reserve(static_cast<std::size_t>(n));
  for (dds_return_t i = 0; i < n; ++i) {
    const ddsi_serdata* data = taken[static_cast<std::size_t>(i)];
    const dds_sample_info_t& info = infos[static_cast<std::size_t>(i)];
    Sample<M> sample;
    sample.validData = info.valid_data;
    sample.instanceState = instanceState(info.instance_state);
    sample.sourceTimestamp = info.source_timestamp;
    sample.publication = info.publication_handle;
    const OwnedSample wireSample(Traits::descriptor());
    const auto& wire = *static_cast<const typename Traits::Wire*>(wireSample.get());
    const std::vector<unsigned char> bytes = info.valid_data ? serialisedForm(data) : std::vector<unsigned char>();
    sample.wireBytes = bytes.size();
    const std::string violation = info.valid_data ? boundsViolation(bytes, Traits::descriptor()->m_ops) : std::string();
    if (info.valid_data) sampleType_ = data->type;
    if (info.valid_data && violation.empty() && ddsi_serdata_to_sample(data, wireSample.get(), nullptr, nullptr)) {
      try {
        sample.message = Traits::fromWire(wire);
      } catch (const std::exception& e) {
        sample.message = Traits::keyOf(wire);
        sample.error = e.what();
      }
    } else {
      // Invalid samples carry the key fields only, and so does one that is malformed: the key
      // Cyclone extracted when it received it. An invalid sample's serdata is untyped; it is decoded
      // with the type of the reader's valid samples (one topic, one type), or, before any came, from
      // the instance, while it exists.
      ddsi_serdata* key = data->type != nullptr ? ddsi_serdata_to_untyped(data) : ddsi_serdata_ref(data);
      const bool decoded = key != nullptr && sampleType_ != nullptr &&
                           ddsi_serdata_untyped_to_sample(sampleType_, key, wireSample.get(), nullptr, nullptr);
      if (key != nullptr) ddsi_serdata_unref(key);
      if (!decoded) (void)dds_instance_get_key(reader_.handle(), info.instance_handle, wireSample.get());
      sample.message = Traits::keyOf(wire);
      if (info.valid_data) {
        sample.error = "malformed sample" + (violation.empty() ? std::string(": Cyclone could not decode it")
                                                                : ": " + violation);
        // The key names the client only; its request is named by the value that follows it.
        if constexpr (requires { sample.message.requestId; })
          if (bytes.size() >= 4)
            sample.message.requestId =
                wire::leadingRequestId(bytes.data() + 4, bytes.size() - 4, isBigEndian(bytes)).value_or(0);
      }
    }
    samples.push_back(std::move(sample));
  }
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
