// `autopath suite run SUITE [--jobs N] [--out DIR] [--video failed|all|none] [--junit FILE]
// [--backend local|slurm] [--baseline DIR]`, `autopath suite diff OLD_DIR NEW_DIR`, `autopath suite list
// SUITE` (the cases and their command lines, nothing run), and `autopath suite
// exec SUITE DIR INDEX [--video ...]`, the one case a Slurm task runs (not for users: the Slurm backend
// writes it into its array script). The work is in src/suite (suite_runner.h, suite_diff.h).
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <thread>

#include "cli/command.h"
#include "common/input_error.h"
#include "common/output_file.h"
#include "config/suite_loader.h"
#include "suite/report_page.h"
#include "suite/suite.h"
#include "suite/suite_diff.h"
#include "suite/suite_runner.h"

namespace autopath::cli {
namespace {

const std::map<std::string, suite::VideoPolicy> kVideo = {
    {"none", suite::VideoPolicy::kNone}, {"failed", suite::VideoPolicy::kFailed}, {"all", suite::VideoPolicy::kAll}};
const std::map<std::string, suite::RunOptions::Backend> kBackends = {
    {"local", suite::RunOptions::Backend::kLocal}, {"slurm", suite::RunOptions::Backend::kSlurm}};

// This program, so every case runs the same build as the suite.
std::string Self() { return std::filesystem::canonical("/proc/self/exe").string(); }

struct SuiteArgs {
  std::string suite;
  std::string out;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string video = "none";
  std::string junit;
  std::string backend = "local";
  std::string baseline;
};

struct ExecArgs {
  std::string suite, out, video = "none";
  int index = 0;
};

}  // namespace

void AddSuiteCommand(CLI::App& app, CommandFn* run) {
  CLI::App* cmd = app.add_subcommand("suite", "regression suites: run one, compare two runs");
  cmd->require_subcommand(1);

  auto a = std::make_shared<SuiteArgs>();
  CLI::App* r = cmd->add_subcommand("run", "run every case of a suite file (suites/*.yaml), each as its own process");
  r->add_option("suite", a->suite, "suite file")->required();
  r->add_option("--jobs", a->jobs, "cases at once (default: the number of cores)")->check(CLI::Range(1, 1024));
  r->add_option("--out", a->out, "output folder (default renders/suites/SUITE)");
  r->add_option("--video", a->video, "videos of the failed cases, of all, or none")
      ->check(CLI::IsMember({"none", "failed", "all"}))->capture_default_str();
  r->add_option("--junit", a->junit, "write JUnit XML to this file");
  r->add_option("--backend", a->backend, "local processes or a Slurm job array")
      ->check(CLI::IsMember({"local", "slurm"}))->capture_default_str();
  r->add_option("--baseline", a->baseline, "a previous run's output folder to diff against (exit 1 on a regression)");
  r->callback([a, run] {
    *run = [a] {
      const suite::Suite s = config::LoadSuite(a->suite);
      suite::RunOptions o;
      o.program = Self();
      o.out_dir = a->out.empty() ? "renders/suites/" + s.name : a->out;
      o.jobs = a->jobs;
      o.video = kVideo.at(a->video);
      o.backend = kBackends.at(a->backend);
      o.junit = a->junit;
      o.baseline = a->baseline;
      return suite::RunSuite(s, o);
    };
  });

  auto dirs = std::make_shared<std::pair<std::string, std::string>>();
  CLI::App* d = cmd->add_subcommand("diff", "compare two runs of a suite: exit 1 on a regression");
  d->add_option("old", dirs->first, "the baseline run's output folder")->required();
  d->add_option("new", dirs->second, "the new run's output folder (its index.html gets the diff)")->required();
  d->callback([dirs, run] {
    *run = [dirs] {
      const nlohmann::json older = suite::LoadSummary(dirs->first, "old");
      const nlohmann::json newer = suite::LoadSummary(dirs->second, "new");
      const nlohmann::json diff = suite::DiffSummaries(older, newer);
      suite::PrintDiff(diff, stdout);
      WriteWholeFile(std::filesystem::path(dirs->second) / "diff.json", diff.dump(2) + "\n", "new");
      suite::WriteReviewPage(newer, diff, dirs->second);
      return diff["regressions"].get<int>() > 0 ? 1 : 0;
    };
  });

  auto listed = std::make_shared<std::string>();
  CLI::App* l = cmd->add_subcommand("list", "print a suite's cases and the command line that runs each, without running");
  l->add_option("suite", *listed, "suite file")->required();
  l->callback([listed, run] {
    *run = [listed] {
      const suite::Suite s = config::LoadSuite(*listed);
      for (const suite::Case& c : s.cases) {
        std::string line = c.id + ":  autopath";
        for (const std::string& arg : suite::CaseArguments(c, "renders/suites/" + s.name + "/" + c.id, "")) line += " " + arg;
        std::printf("%s\n", line.c_str());
      }
      std::printf("suite %s: %zu cases\n", s.name.c_str(), s.cases.size());
      return 0;
    };
  });

  auto e = std::make_shared<ExecArgs>();
  CLI::App* x = cmd->add_subcommand("exec", "run case INDEX of a suite into DIR (what a Slurm task runs)");
  x->add_option("suite", e->suite, "suite file")->required();
  x->add_option("dir", e->out, "the suite run's output folder")->required();
  x->add_option("index", e->index, "the case's index in the suite")->required();
  x->add_option("--video", e->video, "video policy")->check(CLI::IsMember({"none", "failed", "all"}));
  x->callback([e, run] {
    *run = [e] { return suite::ExecCase(Self(), config::LoadSuite(e->suite), e->out, e->index, kVideo.at(e->video)); };
  });
}

}  // namespace autopath::cli
