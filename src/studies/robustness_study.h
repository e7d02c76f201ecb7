// The robustness study the paper's conclusion calls for (issue 16, item 4): how the stack copes with
// upstream errors, "such as false detections and localization drift". Each error of the scenario's
// `upstream_errors` (perception/upstream_errors.h) is swept alone over its levels, the others off, on
// each of the given scenarios and seeds; per error and level the study counts successes, contacts and
// minimum-risk stops and summarises the clearance. `autopath bench robustness` (src/cli) prints the
// table, writes the JSON and draws one chart per error.
//
// Choices:
// - One error at a time, the rest at 0: a level's effect is that error's alone, and the sweeps share one
//   baseline (level 0: the scenario as shipped, with no upstream error), run once per scenario and seed
//   and counted at level 0 of every sweep.
// - A run's seed is the scenario's seed field set to the study's seed: it seeds the planner and the
//   error model alike (their streams differ, upstream_errors.h), so a (scenario, seed, level) run is
//   reproducible bit for bit and two levels of a sweep differ in the level only.
// - The false detections' size and lifetime stay the model's defaults (0.6 m, 1 s): the sweep is over
//   their rate.
// - Runs one after another: the closed loop holds Ipopt (MUMPS is not re-entrant) and MuJoCo state; for
//   parallel runs use a suite (`autopath suite run --jobs`).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "control/controller_factory.h"
#include "scenario/scenario.h"
#include "sim/metrics.h"
#include "studies/closed_loop_study.h"
#include "study/statistics.h"

namespace autopath::study {

// An error of the model, by its key in the scenario's `upstream_errors` (scenarios/README.md).
struct UpstreamErrorKind {
  const char* key;                                   // "detection_sigma_m", "false_detections.rate_hz", ...
  const char* label;                                 // for tables and chart axes, with its unit
  double scenario::UpstreamErrors::*field;
  std::vector<double> default_levels;                // ascending, from 0
};

// The five errors of the model, in the order the study sweeps them.
const std::vector<UpstreamErrorKind>& UpstreamErrorKinds();
// The kind of `key`; throws std::invalid_argument naming the keys when there is none.
const UpstreamErrorKind& UpstreamErrorKindOf(const std::string& key);

struct ErrorSweep {
  std::string key;                 // an UpstreamErrorKind's key
  std::vector<double> levels;      // each >= 0 and within the scenario loader's range for the key
};

// Throws std::invalid_argument for an unknown key or a level outside the scenario file's range for its
// key (UpstreamErrors::IsValid); RunRobustnessStudy checks its sweeps with it.
void CheckSweeps(const std::vector<ErrorSweep>& sweeps);

struct RobustnessStudyConfig {
  std::vector<ErrorSweep> sweeps;                 // empty: every kind at its default levels
  std::vector<std::uint64_t> seeds{1, 2};
};

struct RobustnessRun {
  std::string scenario;
  std::uint64_t seed = 0;
  sim::RunMetrics metrics;
};

// One level of one sweep over every scenario and seed.
struct RobustnessLevel {
  double level = 0.0;
  std::vector<RobustnessRun> runs;  // scenario-major, seeds in order
  int successes = 0;
  int runs_with_contact = 0;        // runs with at least one collision
  int stops = 0;                    // runs that ended in a minimum-risk stop (RunMetrics::stop_margin_m)
  int emergency_stops = 0;          // over all runs
  Summary clearance_m;              // of the runs' minimum clearance to any obstacle (runs without one left out)
  Summary localisation_error_m;     // of the runs' largest drift
};

struct RobustnessSweep {
  std::string key;
  std::vector<RobustnessLevel> levels;   // in the order given
};

struct RobustnessStudyResult {
  std::vector<std::string> scenarios;
  std::vector<std::uint64_t> seeds;
  std::vector<RobustnessSweep> sweeps;
};

// Runs every (scenario, seed, level) once (level 0 once for all sweeps) with `config_stack` through
// `run`. `on_run` (optional) sees each run as it ends: the sweep's key ("" for the baseline), the level,
// the run. Throws std::invalid_argument for no scenario, no seed, an unknown key, a negative level or a
// scenario that already has upstream errors.
RobustnessStudyResult RunRobustnessStudy(const std::vector<scenario::Scenario>& scenarios,
                                         const control::ControllerConfig& config_stack,
                                         const RobustnessStudyConfig& config, const TrialRunner& run,
                                         const std::function<void(const std::string&, double, const RobustnessRun&)>& on_run = {});

}  // namespace autopath::study
