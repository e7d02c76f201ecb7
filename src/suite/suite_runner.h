// `autopath suite run`: every case of a suite as a process of its own, N at a time, on this machine
// (local backend: N threads, each running one case after another, case_runner.h) or on a Slurm cluster
// (one job array, one case per task, `sbatch --wait`; each task is `autopath suite exec` for its
// index, which runs the case exactly as the local backend does, so both fill DIR the same way). Then
// DIR/summary.json, the table on stdout, the JUnit XML when asked, and DIR/index.html (report_page.h),
// with the diff against a baseline run when given (suite_diff.h).
//
// A progress line goes to stderr as cases finish: done/total, failures so far, the estimated time left
// (the cases left at the rate they have finished so far).
#pragma once

#include <string>

#include "suite/case_runner.h"
#include "suite/suite.h"

namespace autopath::suite {

struct RunOptions {
  enum class Backend { kLocal, kSlurm };
  std::string program;           // the autopath binary each case runs
  std::string out_dir;           // DIR
  int jobs = 1;                  // cases at once (Slurm: the array's task limit, `%N`)
  VideoPolicy video = VideoPolicy::kNone;
  Backend backend = Backend::kLocal;
  std::string junit;             // JUnit XML file; empty for none
  std::string baseline;          // a previous run's DIR to diff against; empty for none
};

// Returns the exit code: 0 when every case met its expectation (and, with a baseline, nothing
// regressed), else 1. Throws InputError for bad options (no sbatch on PATH for the Slurm backend, a
// baseline without summary.json) and when an output cannot be written.
int RunSuite(const Suite& suite, const RunOptions& options);

// A Slurm task's work: case `index` of `suite` into DIR/ID. Returns 0 whatever the case's outcome (that
// is in DIR/ID/case.json); throws InputError for an index out of range. The task (`autopath suite
// exec`) reads the suite file again rather than a copy of the cases, since loading is deterministic; so
// do not edit a suite file while its array is queued (its tasks would run the edited cases).
int ExecCase(const std::string& program, const Suite& suite, const std::string& out_dir, int index, VideoPolicy video);

}  // namespace autopath::suite
