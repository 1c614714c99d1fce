#pragma once

#include <ompl/base/Planner.h>

#include <map>
#include <string>

namespace rmpd {

/** Sets `params` (OMPL ParamSet keys, as declareParam declared them) on `planner`, key by key, so
 * that an error names the offending key. Throws std::invalid_argument naming the planner (`name`),
 * the key and, for an unknown key, the planner's parameters; for a rejected value, the value and
 * the planner's reason when it gave one. */
void setPlannerParameters(ompl::base::Planner& planner, const std::string& name,
                          const std::map<std::string, std::string>& params);

}  // namespace rmpd
