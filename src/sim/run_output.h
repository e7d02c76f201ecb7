// Writes a run's outputs: DIR/metrics.json (RunMetrics, schema in README.md), DIR/trajectory.csv (one
// row a tick, the status last since it is free text) and DIR/timing.csv (one row a tick: the MPC's solve
// time, empty on a tick without one, and the tick's CPU time). The timing is measured on this machine,
// not simulated, so it has a file of its own: trajectory.csv stays the same bits for the same scenario
// and seed. Each file is written to a temporary name in DIR and renamed when complete, so a
// killed run never leaves a half-written file at the target name.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/runner.h"

namespace autopath::sim {

nlohmann::json MetricsToJson(const RunMetrics& metrics);

// Creates `dir` if needed; each file appears whole or not at all (common/output_file.h). Throws
// InputError (key --out) or std::runtime_error when a file cannot be written.
void WriteRunOutputs(const std::string& dir, const RunResult& result);

// DIR/trajectory.csv and DIR/timing.csv (when there) back as the ticks they were written from, for
// what they hold (the measurement, the command, clearance, road departure, the stop flag, the status,
// the solve and CPU times; not the perceived obstacles nor the latencies). Columns are found by name,
// so a file with more columns reads too. Throws InputError naming the file, the row and the column.
std::vector<TickRecord> ReadRunLog(const std::string& dir);

}  // namespace autopath::sim
