// `autopath suite diff OLD_DIR NEW_DIR`: what changed between two runs of a suite, case by case (cases
// matched by id): outcomes that changed, cases added or removed, and metrics that moved beyond a
// tolerance. A regression is a case that passed and now fails, or a metric that moved the wrong way
// beyond its tolerance; an improvement is the same the right way. Exit 1 on any regression.
//
// Tolerances, chosen so that the noise of a deterministic run (none) and of a measured one (the
// machine's load) stay under them while a change a reviewer cares about does not:
//   min_obstacle_distance_m        lower is worse      0.05 m (the footprint's distance; the stacks keep >= 0.2 m margins)
//   the five Table III maxima      higher is worse     5 % of their Table II limit (VehicleParams)
//   collisions                     higher is worse     0
//   max_road_departure_m           higher is worse     0.01 m
//   sim_time_s (time to the goal)  higher is worse     5 % or 0.5 s, whichever is larger; only when both reached it
//   timing.solve_time_ms.p95       listed, not judged  50 % or 5 ms, whichever is larger
// The MPC's solve time is measured on the wall clock: it is listed when it moves (a reviewer wants to
// see it) but counts as neither a regression nor an improvement, since the machine's load alone moves it
// by more than any tolerance that would still catch a change (the smoke suite's p95 doubled between
// --jobs 1 and --jobs 2 on a shared 2-core machine: 71 -> 149 ms, 36 -> 76 ms).
#pragma once

#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

namespace autopath::suite {

// DIR/summary.json; throws InputError (key `key`) when it is missing or not a suite summary.
nlohmann::json LoadSummary(const std::string& dir, const char* key);

// {"old", "new", "regressions", "improvements", "outcomes": [{id, old, new, regression}],
//  "added": [id], "removed": [id], "moved": [{id, metric, old, new, tolerance, regression, judged}]}
nlohmann::json DiffSummaries(const nlohmann::json& old_summary, const nlohmann::json& new_summary);

void PrintDiff(const nlohmann::json& diff, std::FILE* out);

}  // namespace autopath::suite
