#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <future>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "client/RequestCounts.h"
#include "idl/Messages.h"

namespace rmpd {

/** The requests a client has sent and awaits, each with the promise its caller's future reads, and
 * the ids of the last ones that failed, to tell a late result from a duplicate. Every added request's
 * future becomes ready exactly once. Not thread safe: the Client guards it with its own mutex. */
class PendingRequests {
 public:
  using Clock = std::chrono::steady_clock;
  using FeedbackCallback = std::function<void(const msg::PlanFeedback&)>;

  /** `clientId` is the client's; its request ids run from `firstRequestId` up. */
  PendingRequests(std::string clientId, std::uint64_t firstRequestId);

  /** Awaits the answer to `request` (its key: client and request id) until `deadline`. */
  std::future<msg::PlanResult> add(const msg::PlanRequest& request, Clock::time_point deadline,
                                   FeedbackCallback onFeedback);

  /** Completes the request `result` answers; false when no request awaits it (counted as late,
   * duplicate or stray). `nextRequestId` is the next id the client would send: ids below it were sent. */
  bool answer(msg::PlanResult result, std::uint64_t nextRequestId);

  /** Completes request `id` with ServiceUnavailable(`why`); nothing when it is not pending. */
  void fail(std::uint64_t id, const std::string& why);

  /** Fails every request past its deadline at `now` — every request at all when `serversLost` — saying
   * why; returns their ids. `replyGrace` is what the deadlines allowed beyond the budgets, for the
   * message. */
  std::vector<std::uint64_t> expire(Clock::time_point now, bool serversLost, double replyGrace);

  /** Fails every pending request: the client is shutting down. */
  void abandonAll();

  /** The feedback callback of pending request `id`; empty when it has none or is not pending. */
  FeedbackCallback feedbackFor(std::uint64_t id) const;

  const RequestCounts& counts() const { return counts_; }

 private:
  struct Pending {
    std::promise<msg::PlanResult> promise;
    Clock::time_point deadline;
    FeedbackCallback onFeedback;
  };

  std::string clientId_;
  std::uint64_t firstRequestId_;
  std::unordered_map<std::uint64_t, Pending> pending_;
  std::set<std::uint64_t> failed_;
  std::deque<std::uint64_t> failedOrder_;
  RequestCounts counts_;
};

}  // namespace rmpd
