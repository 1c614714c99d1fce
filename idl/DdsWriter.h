#pragma once

#include <dds/dds.h>

#include <chrono>
#include <string>

#include "idl/DdsEntity.h"
#include "idl/Topics.h"

namespace rmpd::dds {

struct WriterOptions {
  std::string partition;     ///< empty = the default partition
  bool autoDispose = true;   ///< deleting the writer disposes its instances (DDS's default)
};

/** A data writer of topic M with its own publisher (so that it can publish in a partition). QoS: the
 * topic's (Topics.h). Every operation throws DdsError naming the call when Cyclone fails, e.g.
 * TIMEOUT when a reliable reader does not acknowledge within the topic's max blocking time. */
template <class M>
class Writer {
 public:
  Writer(const Participant& participant, const Topic<M>& topic, const WriterOptions& options = {});

  void write(const M& message);
  /** Disposes the instance of `message`'s key: readers see it NOT_ALIVE_DISPOSED. */
  void dispose(const M& message);
  /** Asserts liveliness without writing (MANUAL_BY_TOPIC topics). */
  void assertLiveliness();

  /** Readers currently matched (DDS publication-matched status); clears the trigger notifyMatches() set. */
  int matchedReaders() const;
  /** From now on the writer triggers a waitset it is attached to (WaitSet::attach(handle(), ...)) when
   * a reader matches or unmatches, until matchedReaders() is read. */
  void notifyMatches() const;
  /** Waits until at least `count` readers are matched; false on timeout. */
  bool waitForReaders(int count, std::chrono::nanoseconds timeout) const;

  dds_entity_t handle() const { return writer_.handle(); }

 private:
  DdsEntity publisher_;
  DdsEntity writer_;
};

}  // namespace rmpd::dds
