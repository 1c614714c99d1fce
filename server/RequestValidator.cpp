#include "server/RequestValidator.h"

#include <cmath>

#include "common/planners/PlannerRegistry.h"
#include "idl/CoreConversions.h"
#include "idl/RequestFailure.h"
#include "idl/Topics.h"

namespace rmpd {

namespace {

void checkFinite(const std::vector<double>& values, const char* what) {
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      throw BadRequest(std::string(what) + " value " + std::to_string(i) + " is not finite");
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

}  // namespace

std::string checkRequestFields(const msg::PlanRequest& request, const RequestLimits& limits) {
  if (request.clientId.empty()) throw BadRequest("the request has an empty client id");
  if (dds::hasPartitionWildcard(request.clientId))
    throw BadRequest("the client id '" + request.clientId +
                     "' holds a partition wildcard ('*', '?' or '['); a client id must be literal");
  if (request.scene.empty()) throw BadRequest("the request names no scene");
  if (!std::isfinite(request.timeBudget) || request.timeBudget <= 0.0)
    throw BadRequest("the time budget must be a positive number of seconds, got " + std::to_string(request.timeBudget));
  if (request.timeBudget > limits.maxBudget)
    throw BadRequest("the time budget of " + std::to_string(request.timeBudget) + " s exceeds this server's limit of " +
                     std::to_string(limits.maxBudget) + " s");
  if (request.instances > limits.maxInstances)
    throw BadRequest("too many instances: " + std::to_string(request.instances) + " requested, this server allows at most " +
                     std::to_string(limits.maxInstances));
  if (!std::isfinite(request.clearanceMargin) || request.clearanceMargin < 0.0)
    throw BadRequest("the clearance margin must be a finite distance of at least 0, got " +
                     std::to_string(request.clearanceMargin));
  checkFinite(request.start, "start");
  checkFinite(request.goal, "goal");
  const std::string planner = request.planner.empty() ? defaultPlannerName() : request.planner;
  if (!isKnownPlanner(planner))
    throw BadRequest("unknown planner '" + planner + "'; known planners: " + joined(plannerNames()));
  return planner;
}

unsigned resolvedInstances(const msg::PlanRequest& request, const RequestLimits& limits) {
  return request.instances == 0 ? limits.defaultInstances : request.instances;
}

Query checkedQuery(const msg::PlanRequest& request, const Problem& problem) {
  Query query = queryOf(request, problem.defaultQuery());
  const std::size_t dimension = problem.stateDimension();
  const std::string space = toString(problem.space());
  if (query.goalPose && problem.space() != SpaceKind::JOINTS)
    throw BadRequest("the request gives a goal pose, but scene '" + problem.name() + "' is " + space +
                     ": only an arm's scene (joints) takes one; give a goal state");
  for (const auto* state : {&query.start, &query.goal}) {
    const char* what = state == &query.start ? "start" : "goal";
    if (state == &query.goal && query.goalPose) continue;
    if (state->size() != dimension)
      throw BadRequest(std::string(what) + " has " + std::to_string(state->size()) + " values, scene '" + problem.name() +
                       "' is " + space + " and needs " + std::to_string(dimension) +
                       (problem.space() == SpaceKind::SE3    ? " (x y z qx qy qz qw)"
                        : problem.space() == SpaceKind::SE2  ? " (x y yaw)"
                        : problem.space() == SpaceKind::JOINTS ? " (one value a joint)"
                                                             : " (x y)"));
    checkFinite(*state, what);
    if (problem.space() == SpaceKind::SE3) {
      const double norm = std::sqrt((*state)[3] * (*state)[3] + (*state)[4] * (*state)[4] + (*state)[5] * (*state)[5] +
                                    (*state)[6] * (*state)[6]);
      if (norm < 1e-9) throw BadRequest(std::string(what) + " has a zero quaternion (qx qy qz qw all 0)");
    }
  }
  if (request.clearanceMargin > 0.0 && problem.scene()->clearanceOracle() == nullptr)
    throw BadRequest("scene '" + problem.name() + "' is a bitmap without distance queries, so it cannot keep a clearance margin");
  const std::string planner = request.planner.empty() ? defaultPlannerName() : request.planner;
  const std::string unsupported = unsupportedSpace(planner, *problem.makeStateSpace());
  if (!unsupported.empty()) throw BadRequest(unsupported + ": scene '" + problem.name() + "' is " + toString(problem.space()));
  return query;
}

}  // namespace rmpd
