#include "suite/suite_runner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include "common/input_error.h"
#include "common/output_file.h"
#include "suite/report_page.h"
#include "suite/suite_diff.h"
#include "suite/summary.h"

namespace autopath::suite {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string Duration(double s) {
  char b[32];
  const int t = static_cast<int>(s + 0.5);
  if (t >= 3600) {
    std::snprintf(b, sizeof(b), "%dh%02dm", t / 3600, (t / 60) % 60);
  } else {
    std::snprintf(b, sizeof(b), "%dm%02ds", t / 60, t % 60);
  }
  return b;
}

// The progress line on stderr; thread-safe.
class Progress {
 public:
  Progress(std::string suite, int total) : suite_(std::move(suite)), total_(total) {}

  void Done(const std::string& id, bool passed) {
    const std::lock_guard<std::mutex> lock(mutex_);
    ++done_;
    failed_ += passed ? 0 : 1;
    Print(id + (passed ? " pass" : " FAIL"));
  }
  void Count(int done, int failed) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (done == done_) return;
    done_ = done;
    failed_ = failed;
    Print("");
  }

 private:
  void Print(const std::string& last) {
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    const int left = total_ - done_;
    // The rate seen so far (cases per wall second, whatever the slots) for the cases left.
    const double eta = done_ > 0 ? elapsed / done_ * left : 0.0;
    std::fprintf(stderr, "suite %s: %d/%d done, %d failed, %s elapsed, ~%s left%s%s\n", suite_.c_str(), done_, total_,
                 failed_, Duration(elapsed).c_str(), done_ > 0 ? Duration(eta).c_str() : "?",
                 last.empty() ? "" : "; ", last.c_str());
  }

  std::mutex mutex_;
  const std::string suite_;
  const int total_;
  int done_ = 0, failed_ = 0;
  const Clock::time_point start_ = Clock::now();
};

std::vector<CaseOutcome> RunLocal(const Suite& suite, const RunOptions& o) {
  const int n = static_cast<int>(suite.cases.size());
  std::vector<CaseOutcome> outcomes(suite.cases.size());
  std::atomic<int> next{0};
  Progress progress(suite.name, n);
  auto worker = [&] {
    for (int i = next++; i < n; i = next++) {
      const Case& c = suite.cases[i];
      outcomes[i] = RunCase(o.program, c, fs::path(o.out_dir) / c.id, o.video);
      progress.Done(c.id, outcomes[i].passed);
    }
  };
  std::vector<std::thread> threads;
  for (int t = 0; t < std::min(o.jobs, n); ++t) threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();
  return outcomes;
}

std::string VideoName(VideoPolicy v) {
  switch (v) {
    case VideoPolicy::kNone: return "none";
    case VideoPolicy::kFailed: return "failed";
    case VideoPolicy::kAll: return "all";
  }
  return "none";
}

std::string Quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::optional<CaseOutcome> ReadOutcome(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return std::nullopt;
  try {
    return CaseOutcomeFromJson(nlohmann::json::parse(in));
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

std::vector<CaseOutcome> RunSlurm(const Suite& suite, const RunOptions& o) {
  const int n = static_cast<int>(suite.cases.size());
  const fs::path out = fs::absolute(o.out_dir);
  const fs::path slurm = out / ".slurm";
  fs::create_directories(slurm);
  for (const Case& c : suite.cases) fs::remove_all(out / c.id);  // no stale case.json counts as done
  const fs::path script = slurm / "array.sh";
  WriteWholeFile(script,
                 "#!/bin/sh\n# One case of suite " + suite.name + " per task of the array (autopath suite run --backend slurm).\n"
                 "exec " + Quoted(o.program) + " suite exec " + Quoted(fs::absolute(suite.file).string()) + " " +
                     Quoted(out.string()) + " \"$SLURM_ARRAY_TASK_ID\" --video " + VideoName(o.video) + "\n",
                 "--out");
  double limit_s = 0.0, longest_s = 0.0;
  for (const Case& c : suite.cases) {
    limit_s += c.wall_limit_s;
    longest_s = std::max(longest_s, c.wall_limit_s);
  }
  // Slurm's own limit per task, in minutes, as a backstop: the task enforces the case's limit itself.
  const int task_minutes = static_cast<int>(longest_s / 60.0) + 2;
  Progress progress(suite.name, n);
  auto count = [&] {
    int done = 0, failed = 0;
    for (const Case& c : suite.cases) {
      if (std::optional<CaseOutcome> r = ReadOutcome(out / c.id / "case.json")) {
        ++done;
        failed += r->passed ? 0 : 1;
      }
    }
    progress.Count(done, failed);
  };
  const ProcessResult sbatch = RunProcess(
      "sbatch",
      {"--wait", "--array=0-" + std::to_string(n - 1) + "%" + std::to_string(o.jobs), "--job-name=autopath-" + suite.name,
       "--output=" + (slurm / "task-%a.out").string(), "--chdir=" + fs::current_path().string(),
       "--time=" + std::to_string(task_minutes), "--ntasks=1", "--cpus-per-task=1", script.string()},
      slurm / "sbatch.out", slurm / "sbatch.err", limit_s + 600.0, count);
  if (!sbatch.started) {
    throw InputError("", 0, "--backend", "slurm: " + sbatch.error + " (is Slurm installed? scripts/slurm-local.sh starts a single-node cluster)");
  }
  std::vector<CaseOutcome> outcomes;
  for (int i = 0; i < n; ++i) {
    const Case& c = suite.cases[i];
    if (std::optional<CaseOutcome> r = ReadOutcome(out / c.id / "case.json")) {
      outcomes.push_back(std::move(*r));
      continue;
    }
    // The task never ran the case, or died before case.json: Slurm's output for it is the stderr.
    CaseOutcome lost;
    lost.id = c.id;
    lost.process.error = "sbatch " + sbatch.Describe();
    lost.reason = "the Slurm task left no case.json (sbatch " + sbatch.Describe() + ")";
    std::ifstream task(slurm / ("task-" + std::to_string(i) + ".out"));
    std::ifstream err(slurm / "sbatch.err");
    std::stringstream s;
    s << task.rdbuf() << err.rdbuf();
    lost.stderr_tail = s.str().substr(0, 2000);
    outcomes.push_back(std::move(lost));
  }
  return outcomes;
}

}  // namespace

int RunSuite(const Suite& suite, const RunOptions& o) {
  if (o.jobs < 1) throw InputError("", 0, "--jobs", "must be >= 1, got " + std::to_string(o.jobs));
  nlohmann::json baseline;
  if (!o.baseline.empty()) baseline = LoadSummary(o.baseline, "--baseline");
  fs::create_directories(o.out_dir);
  // Refuse a JUnit file that cannot be written now, not after hours of cases (OutputFile checks the
  // folder and removes its temporary).
  if (!o.junit.empty()) OutputFile check(o.junit, "--junit");
  const auto start = Clock::now();
  std::fprintf(stderr, "suite %s: %zu cases, %d at a time on the %s backend, into %s\n", suite.name.c_str(),
               suite.cases.size(), o.jobs, o.backend == RunOptions::Backend::kLocal ? "local" : "slurm", o.out_dir.c_str());
  const std::vector<CaseOutcome> outcomes = o.backend == RunOptions::Backend::kLocal ? RunLocal(suite, o) : RunSlurm(suite, o);
  const RunInfo info{o.backend == RunOptions::Backend::kLocal ? "local" : "slurm", o.jobs,
                     std::chrono::duration<double>(Clock::now() - start).count()};
  const nlohmann::json summary = Summarize(suite, outcomes, info);
  const fs::path out(o.out_dir);
  WriteWholeFile(out / "summary.json", summary.dump(2) + "\n", "--out");
  if (!o.junit.empty()) WriteJUnit(summary, o.junit);
  PrintTable(summary, stdout);
  nlohmann::json diff;
  if (!baseline.is_null()) {
    diff = DiffSummaries(baseline, summary);
    WriteWholeFile(out / "diff.json", diff.dump(2) + "\n", "--out");
    PrintDiff(diff, stdout);
  }
  WriteReviewPage(summary, diff, o.out_dir);
  std::printf("review page: %s\n", (fs::absolute(out) / "index.html").c_str());
  const bool regressed = !diff.is_null() && diff["regressions"].get<int>() > 0;
  return summary["failed"].get<int>() == 0 && !regressed ? 0 : 1;
}

int ExecCase(const std::string& program, const Suite& suite, const std::string& out_dir, int index, VideoPolicy video) {
  if (index < 0 || index >= static_cast<int>(suite.cases.size())) {
    throw InputError(suite.file, 0, "index", "must be in [0, " + std::to_string(suite.cases.size() - 1) + "], got " +
                                                 std::to_string(index));
  }
  const Case& c = suite.cases[index];
  RunCase(program, c, fs::path(out_dir) / c.id, video);
  return 0;
}

}  // namespace autopath::suite
