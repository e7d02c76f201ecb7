// `autopath bench planners [--planners lattice] [--runs N] [--budget-s S] [--scenarios a,b] [--json FILE]`
// runs the paper's scenarios A and B (scenarios/paper_a.yaml, paper_b.yaml) with each planner and prints,
// per scenario and planner, the status, the solution time (median, min, max over the runs) and the path
// length; --json writes {"runs": [...]}, one object a run: scenario, planner, seed, status,
// first_solution_ms, first_length_m, final_ms, final_length_m (null where there is none).
// The times are the planner's Plan call only; the lattice and the reverse tree are built once per
// scenario before (the paper precomputes them) and their build times are printed beside.
//
// `autopath bench map FILE [--origin-lat D --origin-lon D] [--runs N]` loads a Lanelet2 map and prints
// its load time (median of the runs; the file is read once, outside the timing), its size (lanelets,
// lanes, map points = lattice nodes, lattice edges by kind) and the lattice build time.
#pragma once

#include "cli/command.h"

namespace autopath::cli {

void AddBenchCommand(CLI::App& app, CommandFn* run);

}  // namespace autopath::cli
