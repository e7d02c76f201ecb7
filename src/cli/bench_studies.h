// The paper's studies as bench commands (issue 6, item 4).
//
// `autopath bench scp [--scenarios 25] [--max-iterations 5] [--seed S] [--plant bicycle|mujoco]
// [--json FILE] [--png-prefix P]` is the study of section IV-A: scenario i is
// scenarios/root_four_barrels.yaml with each barrel moved by N(0, 1) m in x and in y (study/perturbation.h:
// resampled onto the road, drawn from (seed, i); the planner seeded seed + i), run closed loop with the
// aUToPath stack (controllers/autopath.yaml) once for each SCP iteration count k = 1..max, fixed (the
// converged stop off). Per run: outcome, the runner's minimum footprint clearance to any obstacle over the
// run, the MPC solve time of every tick. Printed: per scenario the clearance and safety rank of each k
// (rank 1 = largest clearance, the paper's Fig. 6), per k the successes, the rank counts, and the MPC
// solve time per tick pooled over all scenarios (mean +- std as Fig. 7, median and 95th percentile).
// --json writes all of it, the per-tick solve times included; --png-prefix P writes Pfig6_safety_ranks.png
// (per k, the number of scenarios at each rank, stacked) and Pfig7_solve_time.png (mean +- std per k).
//
// `autopath bench course [--trials 8] [--seed S] [--controller autopath,lattice] [--plant mujoco|bicycle]
// [--time-limit-s T] [--out DIR] [--json FILE] [--png FILE]` is the course of section V: trial i is
// scenarios/in_car_course.yaml with the start and each barrel moved uniformly within 0.3 m (drawn from
// (seed, i), the same for every controller; planner seeded seed + i). Per controller: the trials'
// outcomes, the success rate and the paper's Table III (the largest |value| across the trials of
// long. accel, long. jerk, lat. accel, steering angle and rate, as sim/metrics.h defines them) against
// the Table II limits (VehicleParams; held as sim::HoldsLimit judges it). --out DIR writes each trial's metrics.json and trajectory.csv to
// DIR/CONTROLLER_trialI/; --json writes the trials, the table and the plotted trial's series; --png
// draws the paper's Fig. 10 for the first controller's first successful trial (else its first trial):
// accel, jerk, lat. accel, steering angle and rate against time with their limits.
//
// The studies themselves are src/study/closed_loop_study.h (RunScpStudy, RunCourseStudy); these
// commands parse the arguments, run them on the plant --plant names, print, write and draw.
//
// Both exit 0 when the study ran (whatever its runs did), 2 on bad input.
#pragma once

#include "cli/command.h"

namespace autopath::cli {

// Adds `scp` and `course` to the `bench` subcommand.
void AddStudyCommands(CLI::App& bench, CommandFn* run);

}  // namespace autopath::cli
