#pragma once

#include <cstddef>
#include <string>

#include "server/ClientWriters.h"
#include "server/FeedbackSink.h"

namespace rmpd {

/** Publishes PlanFeedback in each client's own partition (ClientWriters), with this server's id.
 * It never waits for a reader: a planner thread calls it, and feedback nobody reads is lost by
 * design (the PlanResult is the answer). Thread safe. */
class FeedbackPublisher : public FeedbackSink {
 public:
  FeedbackPublisher(const dds::Participant& participant, std::string serverId, std::size_t maxClients = 256);

  /** Creates the client's writer if it has none yet (when a streaming request arrives, so that its
   * discovery runs before the first event). */
  void prepare(const std::string& clientId);

  void publish(msg::PlanFeedback feedback) override;

 private:
  ClientWriters<msg::PlanFeedback> writers_;
  std::string serverId_;
};

}  // namespace rmpd
