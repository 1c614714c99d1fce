#include "idl/Messages.h"

#include <array>
#include <utility>

namespace rmpd::msg {

namespace {

constexpr std::array<std::pair<PlanStatus, const char*>, 12> kStatusNames{{
    {PlanStatus::SOLVED, "SOLVED"},
    {PlanStatus::TIMEOUT, "TIMEOUT"},
    {PlanStatus::NO_SOLUTION, "NO_SOLUTION"},
    {PlanStatus::INVALID_START, "INVALID_START"},
    {PlanStatus::INVALID_GOAL, "INVALID_GOAL"},
    {PlanStatus::UNKNOWN_SCENE, "UNKNOWN_SCENE"},
    {PlanStatus::SCENE_VERSION_MISMATCH, "SCENE_VERSION_MISMATCH"},
    {PlanStatus::BAD_REQUEST, "BAD_REQUEST"},
    {PlanStatus::CANCELLED, "CANCELLED"},
    {PlanStatus::OVERLOADED, "OVERLOADED"},
    {PlanStatus::SERVER_ERROR, "SERVER_ERROR"},
    {PlanStatus::SERVER_LOST, "SERVER_LOST"},
}};

}  // namespace

std::string toString(PlanStatus status) {
  for (const auto& [value, name] : kStatusNames)
    if (value == status) return name;
  return "UNKNOWN_STATUS";
}

std::optional<PlanStatus> planStatusFromString(std::string_view text) {
  for (const auto& [value, name] : kStatusNames)
    if (text == name) return value;
  return std::nullopt;
}

std::string toString(PlanFeedback::Event event) {
  switch (event) {
    case PlanFeedback::Event::FIRST_SOLUTION:
      return "first solution";
    case PlanFeedback::Event::STAGE_DONE:
      return "stage done";
    case PlanFeedback::Event::INSTANCE_FINISHED:
      return "instance finished";
    case PlanFeedback::Event::INSTANCE_FAILED:
      return "instance failed";
  }
  return "unknown event";
}

std::string toString(Objective objective) {
  return objective == Objective::SMOOTHNESS ? "smoothness" : "length";
}

std::optional<Objective> objectiveFromString(std::string_view text) {
  if (text == "length") return Objective::LENGTH;
  if (text == "smoothness") return Objective::SMOOTHNESS;
  return std::nullopt;
}

}  // namespace rmpd::msg
