// Writes a run's outputs: DIR/metrics.json (RunMetrics, schema in README.md) and DIR/trajectory.csv
// (one row a tick). Each file is written to a temporary name in DIR and renamed when complete, so a
// killed run never leaves a half-written file at the target name.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "sim/runner.h"

namespace autopath::sim {

nlohmann::json MetricsToJson(const RunMetrics& metrics);

// Creates `dir` if needed; each file appears whole or not at all (common/output_file.h). Throws
// InputError (key --out) or std::runtime_error when a file cannot be written.
void WriteRunOutputs(const std::string& dir, const RunResult& result);

}  // namespace autopath::sim
