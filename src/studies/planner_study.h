// The paper's Table I as a library (issue 14, item 2; issue 4, item 7 set its form): planners of
// planning/planner_factory.h run `runs` times each from a scenario's start to its goal, one record a
// run, and the Table I cell of each planner and scenario. `autopath bench planners` (src/cli) parses
// its arguments, prints these and writes their JSON; the tests call them directly.
//
// Choices:
// - The lattice and the collision model are built once per scenario (the paper precomputes them) and
//   shared by every planner; the collision model has the scenario's obstacles and the default safety
//   margin.
// - One planner per run, seeded scenario seed + run (the hybrid planner's samples and edits persist
//   across its plans; the OMPL baselines seed their global RNG per run; the lattice draws nothing, so its
//   runs differ only in time), its destination set before the run's timing (the reverse tree, which
//   the paper precomputes too). A run's time is its Plan call only, on the steady clock.
// - First and final solutions are the result's first and last improvements; a run without a path has
//   none (an OMPL run whose first solution came after the budget included).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "collision/collision_checker.h"
#include "common/vehicle_params.h"
#include "map/map_index.h"
#include "map/road_map.h"
#include "planning/lattice_builder.h"
#include "planning/lattice_graph.h"
#include "planning/planner_factory.h"
#include "scenario/scenario.h"
#include "study/statistics.h"

namespace autopath::study {

// The static world of one scenario as every planner sees it.
struct PlannerWorld {
  scenario::Scenario scenario;
  VehicleParams vehicle;
  planning::LatticeConfig lattice_config;
  map::RoadMap map;
  std::unique_ptr<map::MapIndex> index;
  std::unique_ptr<collision::CollisionChecker> checker;
  planning::LatticeGraph graph;
  double lattice_build_ms = 0.0;
};

// Builds the map, its index, the collision model with the obstacles (the scenario's, then the parked
// cars of its map: sim::WithParkedCars), and the lattice (timed).
std::unique_ptr<PlannerWorld> MakePlannerWorld(const scenario::Scenario& scenario);

// One run in the form issue 4 set for every planner of the bench.
struct PlannerRun {
  std::string scenario;
  std::string planner;
  std::uint64_t seed = 0;
  planning::PlanStatus status = planning::PlanStatus::kNoPath;
  double time_ms = 0.0;   // the whole Plan call, solution or not
  std::optional<double> first_solution_ms, first_length_m, final_ms, final_length_m;
};

// One cell of Table I: a planner on a scenario.
struct PlannerCell {
  int runs = 0;
  int found = 0;
  double median_first_ms = 0.0;   // over every run, a run without a solution counting as endless (infinite)
  double first_length_m = 0.0;    // medians over the runs with a solution
  double final_length_m = 0.0;
};

// One planner's runs on one scenario, with what the bench reports beside them.
struct PlannerRuns {
  planning::PlannerKind kind = planning::PlannerKind::kLattice;
  std::vector<PlannerRun> runs;
  planning::PlanResult last;          // the last run's whole result (its message and figures)
  std::string destination_error;      // why the planner refused the goal, if it did
  double destination_ms = 0.0;        // SetDestination, mean per run
  int paths_clear = 0;                // returned paths the collision model re-checks as clear
  double max_overrun_ms = 0.0;        // the most a run took past the budget (0 when none did)
  std::map<std::string, int> statuses;   // runs per status name

  // Over the runs: the Plan times, and the time to and the length of the first and the final
  // solution over the runs that have one.
  Summary RunTimesMs() const;
  Summary FirstSolutionMs() const;
  Summary FirstLengthM() const;
  Summary FinalLengthM() const;
  PlannerCell Cell() const;
};

// `runs` runs of `kind`, stock configuration, each Plan call given `budget_s` (see Choices).
PlannerRuns RunPlanner(const PlannerWorld& world, planning::PlannerKind kind, int runs, double budget_s);

}  // namespace autopath::study
