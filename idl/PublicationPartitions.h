#pragma once

#include <dds/dds.h>

#include <chrono>
#include <string>
#include <unordered_map>
#include <vector>

#include "idl/DdsEntity.h"
#include "idl/DdsParticipant.h"

namespace rmpd::dds {

/** The partitions of the remote writers of some topics, by the writer's instance handle
 * (Sample::publication), as discovery (the DCPSPublication built-in topic) reports them. With DDS
 * Security a writer exists only in partitions its permissions grant, so its partitions say whom it
 * may speak for. A writer is discovered before any of its samples arrives; one that has left is
 * remembered for kGoneMemory, so that the samples it wrote just before leaving are still told
 * apart. Not thread safe. */
class PublicationPartitions {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::chrono::seconds kGoneMemory{60};

  PublicationPartitions(const Participant& participant, std::vector<std::string> topicNames);

  /** Takes what discovery learnt since the last call: call it before taking the topics' samples. */
  void refresh(Clock::time_point now = Clock::now());

  /** The writer's partitions ("" for the default one); nullptr when no such writer was discovered. */
  const std::vector<std::string>* of(dds_instance_handle_t publication) const;

 private:
  struct Writer {
    std::vector<std::string> partitions;
    bool gone = false;
    Clock::time_point goneAt;
  };

  void forgetLongGone(Clock::time_point now);

  std::vector<std::string> topicNames_;
  DdsEntity reader_;
  std::unordered_map<dds_instance_handle_t, Writer> writers_;
};

}  // namespace rmpd::dds
