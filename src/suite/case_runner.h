// One case of a suite, start to end: its run as a process of its own (`autopath run ...`, suite.h's
// CaseArguments) with the case's wall-clock limit, the expectation judged on what it wrote, its charts
// (run_charts.h) and DIR/ID/case.json. The local backend calls this on several threads; a Slurm task
// calls it for its one case (`autopath suite exec`), so both backends leave the same folder behind:
//
//   DIR/ID/metrics.json, trajectory.csv, timing.csv   what the run wrote (absent when it crashed or hung)
//   DIR/ID/stdout.txt, stderr.txt         the run's output, kept whatever happened
//   DIR/ID/video.mp4                      when the video policy asked for one
//   DIR/ID/*.png                          the charts, when there is a trajectory
//   DIR/ID/case.json                      CaseOutcome, written last (whole or not at all)
//
// Video policy `failed`: a failed case is run once more with --video (a run is deterministic and
// rendering never changes it, README "Command line"), so passing cases pay nothing for videos; a case
// that crashed or timed out gets none (its second run would cost another timeout).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "suite/process.h"
#include "suite/suite.h"

namespace autopath::suite {

enum class VideoPolicy { kNone, kFailed, kAll };

struct CaseOutcome {
  std::string id;
  bool passed = false;
  std::string reason;               // why the case did not meet its expectation; empty when it did
  ProcessResult process;
  nlohmann::json metrics;           // the run's metrics.json; null when it wrote none
  nlohmann::json solve_time_ms;     // {median, p95, max} of the MPC's solve per tick; null without one
  std::string video;                // file name in the case folder; empty without one
  std::vector<std::string> charts;  // file names in the case folder
  std::string stderr_tail;          // the last 2000 bytes of stderr.txt
};

nlohmann::json ToJson(const CaseOutcome& o);
CaseOutcome CaseOutcomeFromJson(const nlohmann::json& j);  // throws nlohmann::json::exception when malformed

// "" when `metrics` (metrics.json of a run that exited with `process`) meets `expect`, else why not.
// `metrics` is null when the run wrote none.
std::string Judge(const Expectation& expect, const ProcessResult& process, const nlohmann::json& metrics);

// Runs `c` with `program` (the autopath binary) into `case_dir`, which is emptied first.
CaseOutcome RunCase(const std::string& program, const Case& c, const std::filesystem::path& case_dir, VideoPolicy video);

}  // namespace autopath::suite
