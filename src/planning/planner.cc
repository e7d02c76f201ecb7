#include "planning/planner.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "common/format.h"

namespace autopath::planning {

double TerminationCondition::Now() const {
  if (clock) return clock();
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

bool TerminationCondition::IsValid(std::string* error) const {
  if (budget_s > 0.0 && std::isfinite(budget_s)) return true;
  if (error) {
    *error = "Invalid configuration. TerminationCondition::budget_s = " + FormatFigure(budget_s) +
             ". Violated constraint: finite and > 0";
  }
  return false;
}

PlanResult Planner::Plan(const Pose2& start, const TerminationCondition& condition) {
  std::string error;
  if (!condition.IsValid(&error)) throw std::invalid_argument(error);
  return DoPlan(start, condition);
}

}  // namespace autopath::planning
