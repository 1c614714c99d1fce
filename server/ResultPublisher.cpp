#include "server/ResultPublisher.h"

#include <spdlog/spdlog.h>

namespace rmpd {

ResultPublisher::ResultPublisher(const dds::Participant& participant, std::size_t maxClients)
    : writers_(participant, maxClients) {}

void ResultPublisher::prepare(const std::string& clientId) {
  try {
    writers_.writerFor(clientId);
  } catch (const std::exception& e) {
    spdlog::error("cannot create the result writer for client '{}': {}", clientId, e.what());
  }
}

void ResultPublisher::publish(const msg::PlanResult& result) {
  try {
    const auto writer = writers_.writerFor(result.clientId);
    if (writer->matchedReaders() == 0 && !writer->waitForReaders(1, kMatchTimeout))
      spdlog::warn("result {}#{}: no reader in partition '{}' (is the client still there?); publishing anyway",
                   result.clientId, result.requestId, dds::resultPartition(result.clientId));
    writer->write(result);
  } catch (const std::exception& e) {
    spdlog::error("result {}#{} could not be published: {}", result.clientId, result.requestId, e.what());
  }
}

}  // namespace rmpd
