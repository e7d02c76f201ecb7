// The review page of a suite run: DIR/index.html, one static file that opens from the file system (no
// server, no network, every script and style inline; the videos and charts by relative path, so the
// folder can be copied or archived whole). It shows the pass rate per controller and plant, the diff
// against a baseline when there is one, the table of cases (click a heading to sort, choose an outcome
// to filter), and per case: why it failed, its video, its charts (run_charts.h), its metrics and, for
// a failed case, the end of its stderr.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace autopath::suite {

// `summary` as Summarize makes it; `diff` as DiffSummaries makes it, or null. Writes DIR/index.html
// whole (common/output_file.h); throws InputError (key --out) when it cannot.
void WriteReviewPage(const nlohmann::json& summary, const nlohmann::json& diff, const std::string& dir);

}  // namespace autopath::suite
