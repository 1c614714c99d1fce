#pragma once

#include <chrono>
#include <cstddef>
#include <deque>
#include <map>
#include <memory>
#include <mutex>

#include "server/RequestKey.h"

namespace rmpd {

/** The requests in flight (queued or running) by key, so that a Cancel finds its request wherever it
 * is, and a duplicate of a request still in flight is recognised. Cancels that arrive before their
 * request (Cancel and PlanRequest are different topics: DDS does not order them) are remembered for
 * a while, so that the request is cancelled on arrival. Thread safe. */
class RequestTracker {
 public:
  using Clock = std::chrono::steady_clock;

  explicit RequestTracker(std::chrono::seconds earlyCancelMemory = std::chrono::seconds(30),
                          std::size_t maxEarlyCancels = 4096);

  /** Registers a new request; false when a request with this key is already in flight. */
  bool admit(const RequestKey& key, std::shared_ptr<RequestControl> control);
  /** The request was answered. */
  void release(const RequestKey& key);

  /** Flags the request's control as cancelled; false when it is not in flight (the cancel is then
   * remembered for an early arrival). */
  bool cancel(const RequestKey& key);
  /** True (once) when a cancel for `key` arrived before the request did. */
  bool takeEarlyCancel(const RequestKey& key);

  /** Flags every request in flight as shutting down; with `handOver`, also as handed over to the
   * other servers (RequestControl::handedOver). */
  void shutdownAll(bool handOver = false);
  std::size_t inFlight() const;
  /** The requests of `clientId` in flight (queued or running) here. */
  std::size_t inFlightFor(const std::string& clientId) const;

 private:
  void expireEarlyCancels(Clock::time_point now);

  std::chrono::seconds earlyCancelMemory_;
  std::size_t maxEarlyCancels_;
  mutable std::mutex mutex_;
  std::map<RequestKey, std::shared_ptr<RequestControl>> inFlight_;
  std::map<std::string, std::size_t> perClient_;
  std::map<RequestKey, Clock::time_point> earlyCancels_;
  std::deque<std::pair<Clock::time_point, RequestKey>> earlyCancelOrder_;
};

}  // namespace rmpd
