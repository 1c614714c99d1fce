#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "server/PendingRequest.h"

namespace rmpd {

/** The bounded queue between the receive thread and the workers, fair across clients: one FIFO per
 * client id, served round-robin, so that a client with a hundred requests waiting delays another
 * client's next request by at most one request per other client. Never drops: push() gives the
 * request back when the queue is full, for the caller to answer OVERLOADED. Thread safe. */
class RequestQueue {
 public:
  explicit RequestQueue(std::size_t capacity);

  /** Queues `request`; when `capacity()` requests already wait (or the queue is closed), returns it
   * unqueued. */
  std::optional<PendingRequest> push(PendingRequest request);

  /** The next request, round-robin across clients; blocks while empty; nullopt once closed. */
  std::optional<PendingRequest> pop();

  /** Takes the queued request with `key` out of the queue (e.g. cancelled); nullopt if not queued. */
  std::optional<PendingRequest> remove(const RequestKey& key);
  /** The same, only when `only` accepts the queued request (called under the queue's lock). */
  std::optional<PendingRequest> remove(const RequestKey& key, const std::function<bool(const PendingRequest&)>& only);

  /** Wakes every pop() (they return nullopt from now on) and returns what was still queued. */
  std::vector<PendingRequest> close();

  std::size_t size() const;
  std::size_t capacity() const { return capacity_; }

 private:
  const std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable available_;
  std::map<std::string, std::deque<PendingRequest>> perClient_;
  std::deque<std::string> turn_;  // clients with queued requests, in serving order
  std::size_t size_ = 0;
  bool closed_ = false;
};

}  // namespace rmpd
