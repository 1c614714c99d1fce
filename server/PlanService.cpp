#include "server/PlanService.h"

#include <ompl/base/PlannerTerminationCondition.h>

#include "common/tools/ParallelPlanner.h"
#include "idl/CoreConversions.h"
#include "idl/RequestFailure.h"

namespace rmpd {

namespace {

using Clock = PendingRequest::Clock;

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

std::string stopMessage(const PendingRequest& pending) {
  return pending.control().shuttingDown ? "the server is shutting down"
                                        : "cancelled by the client after " +
                                              std::to_string(seconds(Clock::now() - pending.received())) + " s";
}

}  // namespace

PlanService::PlanService(const SceneStore& scenes, RequestLimits limits, FeedbackSink* feedback)
    : scenes_(scenes), limits_(limits), feedback_(feedback), cores_(limits.cores) {}

msg::PlanResult PlanService::execute(PendingRequest& pending) const {
  std::uint64_t sceneVersion = 0;
  msg::PlanResult result;
  try {
    result = plan(pending, sceneVersion);
  } catch (...) {
    result = resultOf(pending.request(), statusOf(std::current_exception()));
  }
  // However the planners ended, a stopped request reports why it stopped.
  if (pending.control().stopRequested()) {
    const std::string why = stopMessage(pending);
    result = resultOf(pending.request(),
                      pending.control().shuttingDown ? statusOf(ShuttingDown(why)) : statusOf(Cancelled(why)));
  }
  result.sceneVersion = sceneVersion;
  return result;
}

msg::PlanResult PlanService::plan(PendingRequest& pending, std::uint64_t& sceneVersion) const {
  const msg::PlanRequest& request = pending.request();
  const std::string planner = checkRequestFields(request, limits_);
  const unsigned instances = resolvedInstances(request, limits_);
  pending.noteResolved(planner, instances);
  if (pending.control().stopRequested()) throw Cancelled(stopMessage(pending));

  const RequestControl& control = pending.control();
  const SceneSnapshot snapshot = scenes_.acquire(request.scene, request.sceneVersion, pending.deadline(),
                                                 [&control] { return control.stopRequested(); });
  sceneVersion = snapshot.version;
  const Query query = checkedQuery(request, *snapshot.problem);

  const auto remaining = pending.deadline() - Clock::now() - kPublishReserve;
  if (remaining <= Clock::duration::zero())
    throw DeadlineExpired("the time budget of " + std::to_string(request.timeBudget) +
                          " s ran out before planning could start (" +
                          std::to_string(seconds(Clock::now() - pending.received())) + " s after receipt)");
  PlanOptions options = planOptionsOf(request);
  options.planner = planner;
  const CoreBudget::Grant grant = cores_.acquire(instances);
  options.instances = grant.cores();
  options.timeLimit = seconds(remaining);

  // The observer is called one event at a time (PlanEventStream), so the sequence needs no lock.
  std::uint64_t sequence = 0;
  if (request.streamFeedback && feedback_ != nullptr)
    options.observer = [this, &request, &pending, &sequence](const PlanEvent& event) {
      feedback_->publish(feedbackOf(request, event, seconds(Clock::now() - pending.received()), ++sequence));
    };

  // Read from every planner thread: RequestControl's flags are atomics.
  const ompl::base::PlannerTerminationCondition stop([&control] { return control.stopRequested(); });
  const PlanOutcome outcome = planParallel(*snapshot.problem, query, options, stop);
  msg::PlanResult result = resultOf(request, outcome);
  if (grant.cores() < instances)
    result.message += "; " + std::to_string(instances) + " instances asked, " + std::to_string(grant.cores()) +
                      " run: this server plans with " + std::to_string(cores_.cores()) + " cores, " +
                      std::to_string(grant.freeBefore()) + " of them free";
  return result;
}

}  // namespace rmpd
