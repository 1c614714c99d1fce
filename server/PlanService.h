#pragma once

#include "idl/Messages.h"
#include "server/CoreBudget.h"
#include "server/FeedbackSink.h"
#include "server/PendingRequest.h"
#include "server/RequestValidator.h"
#include "server/SceneStore.h"

namespace rmpd {

/** The request path, for one request on one worker thread: check the request, take its scene's
 * snapshot (waiting for a build within the budget), check start and goal against it, run the
 * parallel best-of-N planner within what is left of the end-to-end budget (one instance per core
 * the CoreBudget grants: as many as asked and free, at least one), and turn the outcome —
 * or whatever failed — into the PlanResult. A Cancel (or shutdown) stops the planners through their
 * termination condition. A request with streamFeedback has each planner event published as it
 * happens (FeedbackSink), until planning ends. */
class PlanService {
 public:
  /** `feedback` (may be null: no streaming) receives the PlanFeedback of requests that ask for it. */
  PlanService(const SceneStore& scenes, RequestLimits limits, FeedbackSink* feedback = nullptr);

  /** Never throws: every failure becomes the result's status and message (statusOf). */
  msg::PlanResult execute(PendingRequest& pending) const;

  /** Kept back from the budget for publishing the result, so that it leaves within the deadline. */
  static constexpr std::chrono::milliseconds kPublishReserve{2};

 private:
  msg::PlanResult plan(PendingRequest& pending, std::uint64_t& sceneVersion) const;

  const SceneStore& scenes_;
  RequestLimits limits_;
  FeedbackSink* feedback_;
  mutable CoreBudget cores_;
};

}  // namespace rmpd
