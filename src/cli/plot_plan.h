// `autopath plot-plan SCENARIO --out FILE.png [--width W --height H] [--seed N] [--budget-s S]` runs
// the hybrid planner once on the scenario (scenario name or file) and draws its search as the paper's
// Fig. 4 (issue 5, item 4): the lane boundaries with their line types (solid, dashed, road edge
// thick), the obstacles (orange), the lattice edges it checked (grey free, red in collision), the
// sample edges it checked (light blue free, pink in collision), the invalid nodes (red rings), the
// samples (blue: Gaussian, violet: retracted, green: uniform), the start pose (red car) and the final
// path (thick dark green). The view is the region around the obstacles and the search's invalid nodes,
// 15 m wider along each side, grown to the picture's aspect ratio (one scale for x and y). Prints the
// plan's status and figures. Bad input (unknown scenario, size out of range, unwritable file) exits 2.
#pragma once

#include "cli/command.h"

namespace autopath::cli {

void AddPlotPlanCommand(CLI::App& app, CommandFn* run);

}  // namespace autopath::cli
