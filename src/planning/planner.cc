#include "planning/planner.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "common/invalid_config.h"

namespace autopath::planning {

double TerminationCondition::Now() const {
  if (clock) return clock();
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

bool TerminationCondition::IsValid(std::string* error) const {
  return InRange(error, "TerminationCondition", "budget_s", budget_s, Range::Positive());
}

PlanResult Planner::Plan(const Pose2& start, const TerminationCondition& condition) {
  std::string error;
  if (!condition.IsValid(&error)) throw std::invalid_argument(error);
  return DoPlan(start, condition);
}

}  // namespace autopath::planning
