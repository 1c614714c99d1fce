#pragma once

#include <string>

#include "common/core/Problem.h"
#include "common/core/Query.h"
#include "idl/Messages.h"

namespace rmpd {

/** Server policy for what one request may ask. */
struct RequestLimits {
  unsigned defaultInstances = 1;  ///< for instances == 0
  unsigned maxInstances = 64;
  double maxBudget = 3600.0;  ///< seconds
  unsigned cores = 1;         ///< the cores the server plans with (CoreBudget), shared by its requests
};

/** The request's fields that need no scene: client id, time budget, instances, planner, finite
 * numbers. Throws BadRequest naming the field. Returns the planner to run (the default for ""). */
std::string checkRequestFields(const msg::PlanRequest& request, const RequestLimits& limits);

/** Instances to run: the request's, or the default for 0. */
unsigned resolvedInstances(const msg::PlanRequest& request, const RequestLimits& limits);

/** The start and goal to plan between (the scene's default query for none), checked as values:
 * dimension and finiteness, a usable quaternion for SE3, and that the planner plans in the scene's
 * space (BadRequest). Whether they are usable
 * (bounds, collisions) is the parallel runner's to decide, as for every caller of the core
 * (EndpointValidity: it answers INVALID_START / INVALID_GOAL naming the coordinate). */
Query checkedQuery(const msg::PlanRequest& request, const Problem& problem);

}  // namespace rmpd
