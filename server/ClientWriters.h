#pragma once

#include <cstddef>
#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "idl/DdsWriter.h"
#include "idl/Topics.h"

namespace rmpd {

/** One writer of topic M per client, in the client's own partition (dds::resultPartition), so that
 * a client's reader matches only its own writer and never receives other clients' samples. Created
 * on first use and kept in a bounded LRU cache: the least recently used client loses its writer (a
 * caller still writing through it holds its own reference; the client's next use creates a new one).
 * Thread safe. */
template <class M>
class ClientWriters {
 public:
  using Writer = dds::Writer<M>;

  ClientWriters(const dds::Participant& participant, std::size_t maxClients)
      : participant_(participant), topic_(participant), maxClients_(maxClients) {}

  /** The client's writer, created if it has none. Throws what creating a DDS writer throws. */
  std::shared_ptr<Writer> writerFor(const std::string& clientId) {
    const std::lock_guard lock(mutex_);
    if (const auto it = clients_.find(clientId); it != clients_.end()) {
      lru_.splice(lru_.begin(), lru_, it->second.lru);
      return it->second.writer;
    }
    dds::WriterOptions options;
    options.partition = dds::resultPartition(clientId);
    auto writer = std::make_shared<Writer>(participant_, topic_, options);
    lru_.push_front(clientId);
    clients_.emplace(clientId, Entry{writer, lru_.begin()});
    while (clients_.size() > maxClients_) {
      clients_.erase(lru_.back());
      lru_.pop_back();
    }
    return writer;
  }

 private:
  struct Entry {
    std::shared_ptr<Writer> writer;
    std::list<std::string>::iterator lru;
  };

  const dds::Participant& participant_;
  dds::Topic<M> topic_;
  std::size_t maxClients_;
  std::mutex mutex_;
  std::map<std::string, Entry> clients_;
  std::list<std::string> lru_;  // most recently used first
};

}  // namespace rmpd
