// What a suite run leaves besides the case folders: DIR/summary.json, the table on stdout and the
// JUnit XML for CI (one <testcase> per case; a case whose run crashed, hung or wrote nothing is an
// <error>, one that ran and missed its expectation a <failure>, with the run's stderr in <system-err>).
//
// summary.json keeps each case's metrics.json in `metrics` less what is measured on the wall clock
// (wall_time_s, real_time_factor, tick_cpu_s), which goes to `timing` with the MPC's solve times and the
// case's process wall time: `metrics` is the same whatever --jobs is and on either backend, `timing` is
// not. The JUnit XML follows the schema Jenkins reads (its junit-10.xsd, the surefire format): times in
// seconds with a decimal point, counts on <testsuites> and <testsuite>.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "suite/case_runner.h"
#include "suite/suite.h"

namespace autopath::suite {

struct RunInfo {
  std::string backend;   // "local" or "slurm"
  int jobs = 1;
  double wall_s = 0.0;
};

// `outcomes` in the suite's case order.
nlohmann::json Summarize(const Suite& suite, const std::vector<CaseOutcome>& outcomes, const RunInfo& info);

// The metrics.json keys that summary.json moves to `timing`.
const std::vector<std::string>& WallClockMetrics();

// One row per case, then the pass rate per controller and plant.
void PrintTable(const nlohmann::json& summary, std::FILE* out);

// Throws InputError (key --junit) when the file cannot be written.
void WriteJUnit(const nlohmann::json& summary, const std::string& path);

}  // namespace autopath::suite
