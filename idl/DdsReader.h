#pragma once

#include <dds/dds.h>

struct ddsi_sertype;

#include <cstddef>
#include <string>
#include <vector>

#include "idl/DdsEntity.h"
#include "idl/Topics.h"

namespace rmpd::dds {

enum class InstanceState { ALIVE, DISPOSED, NO_WRITERS };

/** One sample taken from a reader, converted to its C++ message. */
template <class M>
struct Sample {
  M message;              ///< the whole message when validData and error is empty, else its key fields only
  bool validData = true;  ///< false: an instance-state change (dispose, writer gone) without data
  InstanceState instanceState = InstanceState::ALIVE;
  std::string error;  ///< why a valid wire sample could not be converted (it is malformed)
  std::size_t wireBytes = 0;  ///< the valid sample's serialised size, encapsulation header included
  dds_time_t sourceTimestamp = 0;
  dds_instance_handle_t publication = 0;  ///< the writer (PublicationPartitions::of)
};

struct ReaderOptions {
  std::vector<std::string> partitions;  ///< empty = the default partition
  bool ignoreLocal = false;             ///< ignore samples written by this participant
};

/** A data reader of topic M, with its own subscriber (so that it can join a partition). QoS: the
 * topic's (Topics.h). take() never throws for a malformed sample: it reports it in Sample::error. */
template <class M>
class Reader {
 public:
  Reader(const Participant& participant, const Topic<M>& topic, const ReaderOptions& options = {});

  /** Takes up to `maxSamples` samples without blocking. Throws DdsError when Cyclone fails. */
  std::vector<Sample<M>> take(std::size_t maxSamples = 64);

  dds_entity_t handle() const { return reader_.handle(); }

 private:
  DdsEntity subscriber_;
  DdsEntity reader_;
  const ddsi_sertype* sampleType_ = nullptr;  ///< of the valid samples taken, to decode invalid ones' keys
};

}  // namespace rmpd::dds
