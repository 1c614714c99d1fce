#include "client/PendingRequests.h"

#include <sstream>

#include "client/Client.h"

namespace rmpd {

namespace {

// Failed request ids remembered, to tell a late result from a duplicate.
constexpr std::size_t kFailedMemory = 4096;

}  // namespace

PendingRequests::PendingRequests(std::string clientId, std::uint64_t firstRequestId)
    : clientId_(std::move(clientId)), firstRequestId_(firstRequestId) {}

std::future<msg::PlanResult> PendingRequests::add(const msg::PlanRequest& request, Clock::time_point deadline,
                                                  FeedbackCallback onFeedback) {
  Pending& pending = pending_[request.requestId];
  pending.deadline = deadline;
  pending.onFeedback = std::move(onFeedback);
  ++counts_.submitted;
  return pending.promise.get_future();
}

bool PendingRequests::answer(msg::PlanResult result, std::uint64_t nextRequestId) {
  const auto it = pending_.find(result.requestId);
  if (result.clientId != clientId_ || it == pending_.end()) {
    if (result.clientId == clientId_ && result.requestId >= firstRequestId_ &&
        result.requestId < nextRequestId)
      ++(failed_.count(result.requestId) ? counts_.late : counts_.duplicates);
    else
      ++counts_.strays;
    return false;
  }
  it->second.promise.set_value(std::move(result));
  pending_.erase(it);
  ++counts_.answered;
  return true;
}

void PendingRequests::fail(std::uint64_t id, const std::string& why) {
  const auto it = pending_.find(id);
  if (it == pending_.end()) return;
  it->second.promise.set_exception(std::make_exception_ptr(ServiceUnavailable(why)));
  pending_.erase(it);
  // Bounded: a long-lived client must not grow with every request that ever failed. A result that
  // comes later than the last kFailedMemory failures is counted as a duplicate instead of late.
  if (failed_.insert(id).second) failedOrder_.push_back(id);
  while (failedOrder_.size() > kFailedMemory) {
    failed_.erase(failedOrder_.front());
    failedOrder_.pop_front();
  }
  ++counts_.failed;
}

std::vector<std::uint64_t> PendingRequests::expire(Clock::time_point now, bool serversLost, double replyGrace) {
  std::vector<std::uint64_t> expired;
  for (const auto& [id, pending] : pending_)
    if (serversLost || now >= pending.deadline) expired.push_back(id);
  for (const auto id : expired) {
    std::ostringstream why;
    if (serversLost)
      why << "every rmpd server disappeared before request " << id << " was answered";
    else
      why << "no result for request " << id << " within its time budget plus " << replyGrace << " s";
    fail(id, why.str());
  }
  return expired;
}

void PendingRequests::abandonAll() {
  for (auto& [id, pending] : pending_)
    pending.promise.set_exception(std::make_exception_ptr(
        ServiceUnavailable("client shut down before request " + std::to_string(id) + " was answered")));
  pending_.clear();
}

PendingRequests::FeedbackCallback PendingRequests::feedbackFor(std::uint64_t id) const {
  const auto it = pending_.find(id);
  return it == pending_.end() ? FeedbackCallback{} : it->second.onFeedback;
}

}  // namespace rmpd
