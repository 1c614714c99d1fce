#include "idl/CoreConversions.h"

namespace rmpd {

StatusReport statusOf(const PlanOutcome& outcome) {
  using ompl::base::PlannerStatus;
  const auto with = [&outcome](msg::PlanStatus status, const char* fallback) {
    return StatusReport{status, outcome.message.empty() ? std::string(fallback) : outcome.message};
  };
  switch (outcome.status) {
    case PlannerStatus::EXACT_SOLUTION:
      return with(msg::PlanStatus::SOLVED, "solved");
    case PlannerStatus::TIMEOUT:
      return with(msg::PlanStatus::TIMEOUT, "the time budget ran out before any instance found a solution");
    case PlannerStatus::INVALID_START:
      return with(msg::PlanStatus::INVALID_START, "the start state is invalid (out of bounds or in collision)");
    case PlannerStatus::INVALID_GOAL:
      return with(msg::PlanStatus::INVALID_GOAL, "the goal state is invalid (out of bounds or in collision)");
    case PlannerStatus::ABORT:
      return with(msg::PlanStatus::CANCELLED, "cancelled");
    case PlannerStatus::APPROXIMATE_SOLUTION:
    case PlannerStatus::UNKNOWN:
      return with(msg::PlanStatus::NO_SOLUTION, "no instance found a solution");
    case PlannerStatus::CRASH:
      return with(msg::PlanStatus::SERVER_ERROR, "a planner instance failed");
    default:
      break;
  }
  return with(msg::PlanStatus::SERVER_ERROR, "the planner returned an unexpected status");
}

PlanOptions planOptionsOf(const msg::PlanRequest& request) {
  PlanOptions options;
  options.planner = request.planner;
  options.instances = request.instances;
  options.timeLimit = request.timeBudget;
  options.objective = request.objective;
  options.seed = request.seed;
  options.postProcess = request.postProcess;
  options.clearanceMargin = request.clearanceMargin;
  return options;
}

Query queryOf(const msg::PlanRequest& request, const std::optional<Query>& defaultQuery) {
  if (request.start.empty() && request.goal.empty() && !request.goalPose) {
    if (!defaultQuery)
      throw BadRequest("the request gives no start and goal, and scene '" + request.scene + "' has no default query");
    return *defaultQuery;
  }
  if (request.goalPose) {
    if (!request.goal.empty()) throw BadRequest("the request gives both a goal state and a goal pose");
    if (request.start.empty()) throw BadRequest("the request gives a goal pose but no start");
    return Query{request.start, {}, request.goalPose};
  }
  if (request.start.empty()) throw BadRequest("the request gives a goal but no start");
  if (request.goal.empty()) throw BadRequest("the request gives a start but no goal");
  return Query{request.start, request.goal};
}

msg::PlanResult resultOf(const msg::PlanRequest& request, const StatusReport& report) {
  msg::PlanResult result;
  result.clientId = request.clientId;
  result.requestId = request.requestId;
  result.status = report.status;
  result.message = report.message;
  result.scene = request.scene;
  return result;
}

msg::PlanResult resultOf(const msg::PlanRequest& request, const PlanOutcome& outcome) {
  msg::PlanResult result = resultOf(request, statusOf(outcome));
  if (result.status == msg::PlanStatus::SOLVED) {
    result.path = outcome.path;
    result.length = outcome.length;
    result.qsmt = outcome.qsmt;
    result.clearance = outcome.clearance.value_or(-1.0);
  }
  result.collisionChecks = outcome.collisionChecks;
  result.postProcessingChecks = outcome.postProcessingChecks;
  result.planningTime = outcome.planningTime;
  result.instancesRun = outcome.instancesRun;
  result.instancesSolved = outcome.instancesSolved;
  return result;
}

msg::PlanFeedback feedbackOf(const msg::PlanRequest& request, const PlanEvent& event, double elapsed,
                             std::uint64_t sequence) {
  msg::PlanFeedback feedback;
  feedback.clientId = request.clientId;
  feedback.requestId = request.requestId;
  feedback.sequence = sequence;
  feedback.instance = event.instance;
  // PlanEvent::Kind and msg::PlanFeedback::Event list the same events in the same order.
  static_assert(static_cast<int>(PlanEvent::Kind::FIRST_SOLUTION) ==
                static_cast<int>(msg::PlanFeedback::Event::FIRST_SOLUTION));
  static_assert(static_cast<int>(PlanEvent::Kind::STAGE_DONE) == static_cast<int>(msg::PlanFeedback::Event::STAGE_DONE));
  static_assert(static_cast<int>(PlanEvent::Kind::INSTANCE_FINISHED) ==
                static_cast<int>(msg::PlanFeedback::Event::INSTANCE_FINISHED));
  static_assert(static_cast<int>(PlanEvent::Kind::INSTANCE_FAILED) ==
                static_cast<int>(msg::PlanFeedback::Event::INSTANCE_FAILED));
  feedback.event = static_cast<msg::PlanFeedback::Event>(event.kind);
  feedback.stage = event.stage;
  feedback.message = event.message;
  feedback.elapsed = elapsed;
  feedback.collisionChecks = event.collisionChecks;
  feedback.instancesSolved = event.instancesSolved;
  feedback.instances = event.instances;
  feedback.path = event.path;
  feedback.length = event.length;
  feedback.qsmt = event.qsmt;
  return feedback;
}

}  // namespace rmpd
