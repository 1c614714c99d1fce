#include "common/planners/PlannerParameters.h"

#include <exception>
#include <stdexcept>
#include <vector>

namespace rmpd {

void setPlannerParameters(ompl::base::Planner& planner, const std::string& name,
                          const std::map<std::string, std::string>& params) {
  // Key by key rather than one setParams(kv, false): OMPL would only say that some key failed.
  for (const auto& [key, value] : params) {
    if (!planner.params().hasParam(key)) {
      std::vector<std::string> known;
      planner.params().getParamNames(known);
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      throw std::invalid_argument("planner '" + name + "' has no parameter '" + key +
                                  "' (its parameters: " + list + ")");
    }
    bool ok = false;
    try {
      ok = planner.params().setParam(key, value);
    } catch (const std::exception& e) {
      throw std::invalid_argument("planner '" + name + "': parameter '" + key + "' = '" + value +
                                  "': " + e.what());
    }
    if (!ok)
      throw std::invalid_argument("planner '" + name + "': invalid value '" + value + "' for parameter '" +
                                  key + "'");
  }
}

}  // namespace rmpd
