// Every planner from one description (issue 14, item 1): the stacks (control/supervised_planner.h),
// `bench planners` and `plot-plan` build their planners here, so a planner is made and budgeted the
// same way wherever it runs.
//
// Choices:
// - One spec holds each kind's config and the kind chosen; only the chosen one is read or checked
//   (a controller file names one planner section).
// - The budget lives in the spec, not in the planners' configs: it is the caller's TerminationCondition
//   (planner.h), and Budget() makes it on the steady clock (or a given one).
// - Its own target (autopath::planning_factory): it links the OMPL baselines (autopath::planning_ompl)
//   privately, so a user of the factory links OMPL but includes none of its headers.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <utility>

#include "collision/collision_checker.h"
#include "common/vehicle_params.h"
#include "map/map_index.h"
#include "planning/hybrid_planner.h"
#include "planning/lattice_builder.h"
#include "planning/lattice_graph.h"
#include "planning/lattice_planner.h"
#include "planning/ompl_baseline.h"
#include "planning/planner.h"

namespace autopath::planning {

enum class PlannerKind { kLattice, kHybrid, kAitStar, kBitStar };

// "lattice", "hybrid", "aitstar", "bitstar" (the bench's and the controller files' names).
const char* ToString(PlannerKind kind);
// Every kind by its name, in name order.
const std::map<std::string, PlannerKind>& PlannerKindNames();

struct PlannerSpec {
  PlannerKind kind = PlannerKind::kHybrid;
  double time_budget_s = 1.0;        // of each Plan call
  LatticePlannerConfig lattice;      // kind kLattice
  HybridPlannerConfig hybrid;        // kind kHybrid
  OmplBaselineConfig ompl;           // kinds kAitStar, kBitStar (its `planner` is set from the kind)

  // The condition of one Plan call: the budget on `clock` (empty: the steady clock).
  TerminationCondition Budget(TerminationCondition::Clock clock = {}) const { return {time_budget_s, std::move(clock)}; }
  // The budget and the chosen kind's config.
  bool IsValid(std::string* error) const;
};

// What a planner plans on; everything must outlive the planners made from it. `index` indexes the
// map `graph` was built on.
struct PlanningInputs {
  const LatticeGraph* graph = nullptr;
  const map::MapIndex* index = nullptr;
  const collision::CollisionChecker* checker = nullptr;
  VehicleParams vehicle;
  LatticeConfig lattice;
};

// Throws std::invalid_argument for an invalid spec, as the planners' constructors do.
std::unique_ptr<Planner> MakePlanner(const PlannerSpec& spec, const PlanningInputs& inputs);

}  // namespace autopath::planning
