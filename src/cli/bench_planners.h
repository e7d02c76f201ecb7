// `autopath bench planners [--planners hybrid,lattice,aitstar,bitstar] [--runs N] [--budget-s S] [--scenarios a,b] [--json FILE]`
// runs the paper's scenarios A and B (scenarios/paper_a.yaml, paper_b.yaml) with each planner and prints,
// per scenario and planner, the status, the solution time (median, min, max over the runs) and the path
// length; --json writes {"runs": [...]}, one object a run: scenario, planner, seed, status,
// first_solution_ms, first_length_m, final_ms, final_length_m (null where there is none).
// The runs are study::RunPlanner's (src/study/planner_study.h, which says how they are made and timed);
// this command parses, prints and writes. The times are the planner's Plan call only; the lattice is
// built once per scenario and each run's reverse tree before its timing (the paper precomputes them),
// and their build times are printed beside. aitstar and bitstar are OMPL's stock AIT* and BIT*
// (planning/ompl_baseline.h), seeded scenario seed + run, each run ending at the budget; a run without
// a solution by then is a timeout. Last comes the
// paper's Table I: per planner and scenario, success (runs with a path / runs), the median time to the
// first solution over all runs (a run without one counts as longer than the budget, printed ">budget")
// and the median first -> final lengths of the successful runs.
//
// `autopath bench map FILE [--projection tangent|mgrs|local] [--mgrs-grid SQUARE] [--origin-lat D
// --origin-lon D] [--runs N]` loads a Lanelet2 map and prints its frame, its load time (median of the
// runs; the file is read once, outside the timing), its size (lanelets, lanes, map points = lattice
// nodes, lattice edges by kind), its lanelets' turn directions, its bounds' line types and height
// range, and the lattice build time.
#pragma once

#include "cli/command.h"

namespace autopath::cli {

void AddBenchCommand(CLI::App& app, CommandFn* run);

}  // namespace autopath::cli
