#pragma once

#include <chrono>
#include <cstddef>
#include <string>

#include "server/ClientWriters.h"
#include "server/ResultSink.h"

namespace rmpd {

/** Publishes PlanResults, each in its client's own partition (ClientWriters), so that a client never
 * receives other clients' results. The client's writer is created on its first request (prepare(),
 * called when the request arrives, so that discovery runs while the request is planned). Thread
 * safe. */
class ResultPublisher : public ResultSink {
 public:
  ResultPublisher(const dds::Participant& participant, std::size_t maxClients = 256);

  /** Creates the client's writer if it has none yet. */
  void prepare(const std::string& clientId);

  /** Writes the result; a failure (no reader acknowledging in time) is logged, not thrown. */
  void publish(const msg::PlanResult& result) override;

  /** How long publish() waits for the client's reader to be matched by a new writer. A reliable
   * writer delivers to the readers matched when it writes; a client creates its reader before its
   * first request, so this only waits out discovery of the new writer's partition. */
  static constexpr std::chrono::seconds kMatchTimeout{2};

 private:
  ClientWriters<msg::PlanResult> writers_;
};

}  // namespace rmpd
