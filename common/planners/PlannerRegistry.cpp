#include "common/planners/PlannerRegistry.h"

#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include <algorithm>
#include <functional>
#include <stdexcept>
#include <utility>

#include "common/planners/Crmpd.h"
#include "common/planners/CrmpdRrt.h"
#include "common/planners/EndpointCheckedPlanner.h"
#include "common/planners/Rmpd.h"
#include "common/planners/Stomp.h"

namespace rmpd {

namespace {

using Factory = std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr&)>;

// One table, in the order users see the names: ours, then OMPL's (their start and goal checked first,
// see EndpointCheckedPlanner).
const std::vector<std::pair<std::string, Factory>>& registry() {
  namespace og = ompl::geometric;
  static const std::vector<std::pair<std::string, Factory>> table = {
      {"crmpd-rrt", [](const auto& si) { return std::make_shared<CrmpdRrt>(si); }},
      {"crmpd", [](const auto& si) { return std::make_shared<Crmpd>(si); }},
      {"rmpd", [](const auto& si) { return std::make_shared<Rmpd>(si); }},
      {"stomp", [](const auto& si) { return std::make_shared<Stomp>(si); }},
      {"rrt", [](const auto& si) { return std::make_shared<EndpointCheckedPlanner<og::RRT>>(si); }},
      {"rrtconnect", [](const auto& si) { return std::make_shared<EndpointCheckedPlanner<og::RRTConnect>>(si); }},
      {"rrtstar", [](const auto& si) { return std::make_shared<EndpointCheckedPlanner<og::RRTstar>>(si); }},
      {"prm", [](const auto& si) { return std::make_shared<EndpointCheckedPlanner<og::PRM>>(si); }},
  };
  return table;
}

}  // namespace

std::vector<std::string> plannerNames() {
  std::vector<std::string> names;
  for (const auto& entry : registry()) names.push_back(entry.first);
  return names;
}

std::string defaultPlannerName() { return "crmpd-rrt"; }

bool isKnownPlanner(const std::string& name) {
  const auto& table = registry();
  return std::any_of(table.begin(), table.end(), [&](const auto& entry) { return entry.first == name; });
}

std::string unsupportedSpace(const std::string& name, const ompl::base::StateSpace& space) {
  return name == "stomp" ? Stomp::unsupportedSpace(space) : std::string();
}

ompl::base::PlannerPtr allocatePlanner(const std::string& name, const ompl::base::SpaceInformationPtr& si) {
  if (!si) throw std::invalid_argument("allocatePlanner('" + name + "'): no space information");
  for (const auto& entry : registry())
    if (entry.first == name) return entry.second(si);
  std::string known;
  for (const auto& entry : registry()) known += (known.empty() ? "" : ", ") + entry.first;
  throw std::invalid_argument("unknown planner '" + name + "' (known: " + known + ")");
}

}  // namespace rmpd
