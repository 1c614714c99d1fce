#include "server/FeedbackPublisher.h"

#include <spdlog/spdlog.h>

#include <utility>

namespace rmpd {

FeedbackPublisher::FeedbackPublisher(const dds::Participant& participant, std::string serverId, std::size_t maxClients)
    : writers_(participant, maxClients), serverId_(std::move(serverId)) {}

void FeedbackPublisher::prepare(const std::string& clientId) {
  try {
    writers_.writerFor(clientId);
  } catch (const std::exception& e) {
    spdlog::error("cannot create the feedback writer for client '{}': {}", clientId, e.what());
  }
}

void FeedbackPublisher::publish(msg::PlanFeedback feedback) {
  try {
    feedback.serverId = serverId_;
    writers_.writerFor(feedback.clientId)->write(feedback);
  } catch (const std::exception& e) {
    spdlog::warn("feedback {}#{} ({}) could not be published: {}", feedback.clientId, feedback.requestId,
                 feedback.sequence, e.what());
  }
}

}  // namespace rmpd
