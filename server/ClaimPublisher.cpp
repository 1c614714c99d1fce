#include "server/ClaimPublisher.h"

#include <spdlog/spdlog.h>

namespace rmpd {

// Not auto-disposing: a server that dies leaves its claims registered (readers see them lose their
// writer), which tells nothing that the lost liveliness of its ServerStatus does not tell sooner.
ClaimPublisher::ClaimPublisher(const dds::Participant& participant, std::string serverId, ResultSink& results)
    : serverId_(std::move(serverId)),
      results_(results),
      topic_(participant),
      writer_(participant, topic_, {.partition = "", .autoDispose = false}) {}

void ClaimPublisher::planning(const RequestKey& key) { write(key, msg::Claim::State::PLANNING); }

void ClaimPublisher::publish(const msg::PlanResult& result) {
  results_.publish(result);
  write({result.clientId, result.requestId}, msg::Claim::State::ANSWERED);
}

void ClaimPublisher::write(const RequestKey& key, msg::Claim::State state) {
  const msg::Claim claim{key.clientId, key.requestId, serverId_, state};
  try {
    writer_.write(claim);
  } catch (const std::exception& e) {
    spdlog::warn("claim of request {} could not be published: {}", key.str(), e.what());
  }
}

}  // namespace rmpd
