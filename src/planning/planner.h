// The one planner interface (issue 14, item 1), OMPL-shaped: a planner is given its destination once
// (SetDestination: the reverse tree of paper Algorithm 2, InitializeDestination) and then plans from a
// start pose until its TerminationCondition says stop (OMPL's Planner::solve(const
// PlannerTerminationCondition&)), returning a PlanResult whose status says why it stopped. The lattice
// planner, the hybrid planner and the OMPL baselines implement it; planner_factory.h builds any of
// them from a PlannerSpec.
//
// Choices:
// - Public calls are non-virtual and forward to private Do... virtuals (Drake's systems framework):
//   Plan checks its condition before any planner sees it.
// - The condition carries the budget and the clock it is read on, so no planner reads a clock of its
//   own: tests give a clock that advances a fixed step a read (a budget is then a fixed amount of
//   work), the stacks and the bench the steady clock. The budget runs from the start of each Plan
//   call, so a caller can hand one condition to every plan (the tiered planner's tiers each get the
//   whole budget, as each planner's own budget gave them before).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>

#include "common/geometry.h"
#include "planning/plan_result.h"
#include "scenario/scenario.h"

namespace autopath::planning {

struct Destination {
  Pose2 pose;                     // goal rear-axle pose
  double tolerance_m = 2.0;
  double yaw_tolerance_rad = 0.5;
  std::optional<int> parking_slot = std::nullopt;   // a slot of the map's first parking lot (a scenario's parking area)
};

// The destination of a scenario's goal.
inline Destination DestinationOf(const scenario::Goal& goal) {
  return {goal.pose, goal.tolerance_m, goal.yaw_tolerance_rad, goal.parking_slot};
}

// When a Plan call must return (OMPL's PlannerTerminationCondition for a time limit): `budget_s`
// seconds of `clock` after Plan was called.
struct TerminationCondition {
  using Clock = std::function<double()>;   // seconds, non-decreasing

  // `{0.5}` is half a second on the steady clock.
  TerminationCondition(double budget, Clock clock_or_steady = {}) : budget_s(budget), clock(std::move(clock_or_steady)) {}

  double budget_s;
  Clock clock;                             // empty: std::chrono::steady_clock

  double Now() const;
  // Ceres style: false and a message when the budget is not finite and > 0.
  bool IsValid(std::string* error) const;
};

class Planner {
 public:
  virtual ~Planner() = default;
  Planner(const Planner&) = delete;
  Planner& operator=(const Planner&) = delete;

  // Sets the destination of the plans that follow. False (and Plan then returns invalid_goal with the
  // same message) when the planner cannot serve it; each planner says when.
  bool SetDestination(const Destination& destination, std::string* message = nullptr) {
    return DoSetDestination(destination, message);
  }

  // One plan from `start` (rear-axle pose) to the destination, returning by the time `condition`
  // says (within one step of the search: each planner says where it reads the clock). Never throws
  // while planning; throws std::invalid_argument, before it starts, for an invalid condition.
  PlanResult Plan(const Pose2& start, const TerminationCondition& condition);

 protected:
  Planner() = default;

 private:
  virtual bool DoSetDestination(const Destination& destination, std::string* message) = 0;
  virtual PlanResult DoPlan(const Pose2& start, const TerminationCondition& condition) = 0;
};

}  // namespace autopath::planning
