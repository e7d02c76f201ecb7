// The paper's closed-loop studies as a library (issue 14, item 2): section IV-A's SCP study and
// section V's course. Each returns its result as data; `autopath bench scp` and `bench course` (src/cli)
// parse the arguments, print the tables, write the JSON and draw the charts, and the tests call these
// directly with a runner of their own.
//
// SCP study: scenario i is `root` with each barrel moved by N(0, 1) m in x and in y (perturbation.h:
// redrawn until on the road, drawn from (seed, i); its planner seeded seed + i), run closed loop with
// `base` once for each SCP iteration count k = 1..max_iterations, fixed (the converged stop off). Per
// scenario the runs' safety ranks by minimum clearance (rank 1 = largest, Fig. 6); per k the successes,
// the rank counts and the MPC solve time per tick pooled over all scenarios (Fig. 7).
//
// Course: trial i is `course` with the start and each barrel moved uniformly within 0.3 m (drawn from
// (seed, i), the same for every controller; planner seeded seed + i), run with each controller. Per
// controller the successes and the paper's Table III (the largest |value| across the trials of each
// TableThree() metric, as sim/metrics.h defines them); the run Fig. 10 draws is the first controller's
// first successful trial, else its first trial.
//
// Choices: the closed-loop run of one trial is the caller's TrialRunner (which plant, and through
// which factory), so the studies depend on the runner's result only and a test can stand in for it.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "control/controller_factory.h"
#include "scenario/scenario.h"
#include "sim/metrics.h"
#include "sim/runner.h"
#include "study/statistics.h"

namespace autopath::study {

// One closed-loop run of `scenario` with the controller `config` describes.
using TrialRunner = std::function<sim::RunResult(const scenario::Scenario& scenario, const control::ControllerConfig& config)>;

// The MPC solve time of every tick that ran one, in ms.
std::vector<double> SolveTimesMs(const sim::RunResult& result);

// ----------------------------------------------------------------------------------- SCP (IV-A)

struct ScpStudyConfig {
  int scenarios = 25;
  int max_iterations = 5;     // k = 1..this
  std::uint64_t seed = 1;
};

struct ScpRun {
  int k = 0;
  sim::RunMetrics metrics;
  std::vector<double> solve_ms;   // per tick
  int rank = 0;                   // among the scenario's runs, 1 = largest minimum clearance
};

struct ScpScenario {
  int index = 0;
  scenario::Scenario scenario;    // the perturbed scenario, named root_II, seeded seed + index
  std::vector<ScpRun> runs;       // k = 1..max, in order
};

struct ScpIterationCount {
  int k = 0;
  int successes = 0;
  std::vector<int> rank_counts;   // scenarios at rank 1..max
  Summary rank;                   // of the scenarios' ranks
  Summary solve_ms;               // every tick of every scenario
};

struct ScpStudyResult {
  std::vector<ScpScenario> scenarios;
  std::vector<ScpIterationCount> per_k;   // k = 1..max
};

// `on_scenario` (optional) sees each scenario as soon as its runs are done. Throws InputError when a
// perturbation cannot keep a barrel on the road (perturbation.h).
ScpStudyResult RunScpStudy(const scenario::Scenario& root, const control::ControllerConfig& base,
                           const ScpStudyConfig& config, const TrialRunner& run,
                           const std::function<void(const ScpScenario&)>& on_scenario = {});

// -------------------------------------------------------------------------------- course (V)

constexpr double kCourseShiftM = 0.3;

// One row of Table III: how the metric is read from a run, its Table II limit (VehicleParams).
struct TableRow {
  const char* name;
  const char* key;
  double sim::RunMetrics::*max;
  double limit;
};
std::vector<TableRow> TableThree();

struct CourseStudyConfig {
  int trials = 8;
  std::uint64_t seed = 1;
};

struct CourseController {
  std::string name;
  std::vector<sim::RunMetrics> trials;   // per trial, in order
  int successes = 0;
  sim::RunMetrics maxima;                // the TableThree() fields: the largest across the trials
};

struct CourseStudyResult {
  std::vector<scenario::Scenario> trials;       // the perturbed course of each trial
  std::vector<CourseController> controllers;    // in the order given
  int plotted_trial = -1;                       // Fig. 10's run: the first controller's ...
  std::optional<sim::RunResult> plotted;        // ... (see above)
};

// `on_trial` (optional) sees each run as it ends: the controller's index, the trial, the result.
// Throws std::invalid_argument for no controller or no trial; InputError as RunScpStudy.
CourseStudyResult RunCourseStudy(const scenario::Scenario& course, const std::vector<control::ControllerConfig>& stacks,
                                 const CourseStudyConfig& config, const TrialRunner& run,
                                 const std::function<void(std::size_t, int, const sim::RunResult&)>& on_trial = {});

}  // namespace autopath::study
