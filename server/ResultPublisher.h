#pragma once

#include <chrono>
#include <cstddef>
#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "idl/DdsWriter.h"
#include "server/ResultSink.h"

namespace rmpd {

/** Publishes PlanResults, each in its client's own partition (dds::resultPartition), so that a
 * client's reader matches only the writer of its partition and never receives other clients'
 * results. One writer per client, created on the client's first request (prepare(), called when the
 * request arrives, so that discovery runs while the request is planned), kept in a bounded LRU cache.
 * Thread safe. */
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
  using ResultWriter = dds::Writer<msg::PlanResult>;
  struct Client {
    std::shared_ptr<ResultWriter> writer;
    std::list<std::string>::iterator lru;
  };

  std::shared_ptr<ResultWriter> writerFor(const std::string& clientId);

  const dds::Participant& participant_;
  dds::Topic<msg::PlanResult> topic_;
  std::size_t maxClients_;
  std::mutex mutex_;
  std::map<std::string, Client> clients_;
  std::list<std::string> lru_;  // most recently used first
};

}  // namespace rmpd
