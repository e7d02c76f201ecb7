// The planning half of the planning stacks (issue 14, item 1): what MpcStack and LatticePursuitStack
// both build at Reset, built once here. The lattice over the map, its index, the supervisor's collision
// checker, the planner (planning::MakePlanner, one per clearance tier: tiered_planner.h) with the goal
// as its destination, and the PathSupervisor that keeps the path valid and replans on the planner's
// worker thread (path_supervisor.h).
//
// Choices:
// - The planner is any planning::PlannerSpec kind; the hybrid planner's seed is the scenario's, so a
//   run is reproducible for its seed (the others draw nothing or are not run by a stack).
// - A destination the planner refuses is not an error here: every plan then returns invalid_goal with
//   the reason, and the supervisor reports it as the stack's (no path).
// - Each plan's condition is the spec's budget on the steady clock.
#pragma once

#include <string>

#include "collision/collision_checker.h"
#include "control/controller.h"
#include "control/path_supervisor.h"
#include "control/tiered_planner.h"
#include "map/map_index.h"
#include "planning/lattice_builder.h"
#include "planning/lattice_graph.h"
#include "planning/planner_factory.h"

namespace autopath::control {

struct PlanningConfig {
  planning::LatticeConfig lattice;
  planning::PlannerSpec planner;
  collision::CollisionConfig collision;
  PathSupervisorConfig supervisor;
  double preferred_margin_m = 0.0;      // the planner tries this margin first (tiered_planner.h)

  // The lattice, the planner and the collision config.
  bool IsValid(std::string* error) const;
};

class SupervisedPlanner {
 public:
  // Builds everything for `context`'s map and goal (`context.map` and `context.scenario` outlive it).
  // Throws std::invalid_argument for an invalid config.
  SupervisedPlanner(const PlanningConfig& config, const ControllerContext& context);
  SupervisedPlanner(const SupervisedPlanner&) = delete;
  SupervisedPlanner& operator=(const SupervisedPlanner&) = delete;

  PathSupervisor& supervisor() { return supervisor_; }
  const PathSupervisor& supervisor() const { return supervisor_; }

 private:
  // In this order: each refers to the ones before, and the supervisor's worker stops first.
  planning::LatticeGraph graph_;
  map::MapIndex index_;
  collision::CollisionChecker checker_;   // the supervisor's (control thread)
  TieredPlanner planner_;                 // the planner thread's
  PathSupervisor supervisor_;
};

}  // namespace autopath::control
