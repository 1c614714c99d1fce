#pragma once

#include <ompl/base/Planner.h>

#include <string>
#include <vector>

namespace rmpd {

/** Every planner the project offers, by the name users type: ours ("rmpd", "crmpd", the complete
 * cRMPD variant and any others) and OMPL's ("rrt", "rrtconnect", "rrtstar", "prm"). */
std::vector<std::string> plannerNames();

/** The project's best cRMPD-based planner: the service's and the CLI's default. */
std::string defaultPlannerName();

bool isKnownPlanner(const std::string& name);

/** Why planner `name` cannot plan in `space`, empty when it can (STOMP needs a vector space: it
 * cannot plan in SE(3)); empty for an unknown name. For checking a request before planning it. */
std::string unsupportedSpace(const std::string& name, const ompl::base::StateSpace& space);

/** A new planner of that name on `si`, not yet set up. Throws std::invalid_argument naming the
 * planner and listing the known names when `name` is unknown. */
ompl::base::PlannerPtr allocatePlanner(const std::string& name, const ompl::base::SpaceInformationPtr& si);

}  // namespace rmpd
