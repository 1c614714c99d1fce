#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

#include "idl/DdsWriter.h"

namespace rmpd {

/** Publishes the server's ServerStatus every dds::kStatusPeriod from start() on, and at once after
 * poke() (a scene
 * became ready or was rejected: clients waiting for it should not wait a period). Each write asserts
 * the MANUAL_BY_TOPIC liveliness, so a server that dies loses it within dds::kStatusLease. stop()
 * (and the destructor) disposes the instance: clients see the server leave. */
class StatusPublisher {
 public:
  StatusPublisher(const dds::Participant& participant, std::function<msg::ServerStatus()> snapshot);
  ~StatusPublisher();
  StatusPublisher(const StatusPublisher&) = delete;
  StatusPublisher& operator=(const StatusPublisher&) = delete;

  /** Publishes the first status and starts the periodic thread. Before start(), poke() only marks
   * that a status is due (the snapshot's sources may not exist yet). */
  void start();
  void poke();
  void stop();

 private:
  void run();
  void publish();

  std::function<msg::ServerStatus()> snapshot_;
  dds::Topic<msg::ServerStatus> topic_;
  dds::Writer<msg::ServerStatus> writer_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool poked_ = false;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace rmpd
