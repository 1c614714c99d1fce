#include "server/ResultPublisher.h"

#include <spdlog/spdlog.h>

namespace rmpd {

ResultPublisher::ResultPublisher(const dds::Participant& participant, std::size_t maxClients)
    : participant_(participant), topic_(participant), maxClients_(maxClients) {}

void ResultPublisher::prepare(const std::string& clientId) {
  try {
    writerFor(clientId);
  } catch (const std::exception& e) {
    spdlog::error("cannot create the result writer for client '{}': {}", clientId, e.what());
  }
}

std::shared_ptr<ResultPublisher::ResultWriter> ResultPublisher::writerFor(const std::string& clientId) {
  const std::lock_guard lock(mutex_);
  if (const auto it = clients_.find(clientId); it != clients_.end()) {
    lru_.splice(lru_.begin(), lru_, it->second.lru);
    return it->second.writer;
  }
  dds::WriterOptions options;
  options.partition = dds::resultPartition(clientId);
  auto writer = std::make_shared<ResultWriter>(participant_, topic_, options);
  lru_.push_front(clientId);
  clients_.emplace(clientId, Client{writer, lru_.begin()});
  // The least recently served client loses its writer; a worker still publishing through it holds
  // its own reference, and the client's next request creates a new one.
  while (clients_.size() > maxClients_) {
    clients_.erase(lru_.back());
    lru_.pop_back();
  }
  return writer;
}

void ResultPublisher::publish(const msg::PlanResult& result) {
  try {
    const auto writer = writerFor(result.clientId);
    if (writer->matchedReaders() == 0 && !writer->waitForReaders(1, kMatchTimeout))
      spdlog::warn("result {}#{}: no reader in partition '{}' (is the client still there?); publishing anyway",
                   result.clientId, result.requestId, dds::resultPartition(result.clientId));
    writer->write(result);
    // Every result is an instance of its own (keyed by client id and request id): unregistered once
    // written (reliable delivery goes on), so that neither this writer nor the client's reader keeps
    // one per request ever answered.
    writer->unregisterInstance(result);
  } catch (const std::exception& e) {
    spdlog::error("result {}#{} could not be published: {}", result.clientId, result.requestId, e.what());
  }
}

}  // namespace rmpd
