#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include "idl/Messages.h"
#include "server/RequestKey.h"
#include "server/RequestTracker.h"
#include "server/ResultSink.h"

namespace rmpd {

/** What every request needs to be answered: shared by all requests, outlives them all. */
struct ReplyContext {
  std::string serverId;
  ResultSink& sink;
  RequestTracker& tracker;
  std::atomic<std::uint64_t> served{0};
};

/** One admitted request on its way through the server, and the guarantee that it gets exactly one
 * PlanResult: answer() publishes once; a PendingRequest destroyed unanswered (a bug, or an exception
 * nobody caught) answers SERVER_ERROR itself rather than leave the client waiting. Move-only.
 *
 * The deadline is end to end: it starts when the server received the request. */
class PendingRequest {
 public:
  using Clock = std::chrono::steady_clock;

  /** The request must already be admitted to context.tracker with `control` (answer() releases it). */
  PendingRequest(msg::PlanRequest request, Clock::time_point received, std::shared_ptr<RequestControl> control,
                 ReplyContext& context);
  ~PendingRequest();
  PendingRequest(PendingRequest&& other) noexcept;
  PendingRequest& operator=(PendingRequest&& other) noexcept;
  PendingRequest(const PendingRequest&) = delete;
  PendingRequest& operator=(const PendingRequest&) = delete;

  const msg::PlanRequest& request() const { return request_; }
  RequestKey key() const { return {request_.clientId, request_.requestId}; }
  Clock::time_point received() const { return received_; }
  /** received() + the time budget (a non-positive or non-finite budget gives received()). */
  Clock::time_point deadline() const;
  RequestControl& control() const { return *control_; }
  const std::shared_ptr<RequestControl>& sharedControl() const { return control_; }

  /** What the log line reports as planner and instances (set once resolved against the defaults). */
  void noteResolved(std::string planner, unsigned instances);

  /** Completes `result` (key, server id, server time), publishes it, logs the request's line and
   * releases it. Only the first call publishes. A request handed over to the fleet at shutdown
   * (RequestControl::handedOver) is withdrawn instead. */
  void answer(msg::PlanResult result);
  bool answered() const { return context_ == nullptr; }

  /** Releases the request without an answer: another server answers it (it claimed the request
   * too and wins the tie, see Server::takeClaims, or this server is stopping and hands it over). */
  void withdraw();
  /** Prefixed to the result's message, e.g. "planned again by S: server T was lost". */
  void setNote(std::string note) { note_ = std::move(note); }

 private:
  void answerIfDropped() noexcept;

  msg::PlanRequest request_;
  Clock::time_point received_;
  std::shared_ptr<RequestControl> control_;
  ReplyContext* context_;  // not owned; null once answered or moved from
  std::string planner_;
  unsigned instances_ = 0;
  std::string note_;
};

}  // namespace rmpd
