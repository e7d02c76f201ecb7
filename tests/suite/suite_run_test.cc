// `autopath suite` end to end on short bicycle-model cases: a failing case and a hung one are failed
// cases while the others run, a kill -9 of a case is a failed case, --jobs 1 and --jobs 2 give the
// same summary.json metrics, the JUnit XML validates, `suite diff` passes two equal runs and flags a
// hand-edited regression, and a bad suite file is one error with exit code 2.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "suite_files.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using autopath::testing::Shell;
using autopath::testing::Slurp;
using autopath::testing::TempDir;

const std::string kBinary = AUTOPATH_BINARY;
const std::string kSource = AUTOPATH_SOURCE_DIR;
const std::string kData = kSource + "/tests/suite/data/";

nlohmann::json Summary(const fs::path& dir) { return nlohmann::json::parse(Slurp(dir / "summary.json")); }

const nlohmann::json& CaseOf(const nlohmann::json& summary, const std::string& id) {
  for (const nlohmann::json& c : summary["cases"]) {
    if (c["id"] == id) return c;
  }
  throw std::runtime_error("no case " + id);
}

TEST(SuiteRun, AFailingAndAHungCaseFailWhileTheOthersRun) {
  const fs::path d = TempDir("failing");
  const int rc = Shell(kBinary + " suite run " + kData + "failing.yaml --jobs 2 --out " + (d / "out").string() +
                           " --junit " + (d / "junit.xml").string(), d / "log");
  const std::string log = Slurp(d / "log");
  EXPECT_EQ(rc, 1) << log;
  EXPECT_THAT(log, HasSubstr("suite failing: 4/4 done, 2 failed"));
  const nlohmann::json s = Summary(d / "out");
  EXPECT_EQ(s["total"], 4);
  EXPECT_EQ(s["passed"], 2);
  EXPECT_TRUE(CaseOf(s, "demo_curve-lane_follower-bicycle-s1")["passed"].get<bool>());
  EXPECT_TRUE(CaseOf(s, "demo_curve-lane_follower-bicycle-s2")["passed"].get<bool>());
  const nlohmann::json& impossible = CaseOf(s, "impossible_goal-lane_follower-bicycle-s1");
  EXPECT_FALSE(impossible["passed"].get<bool>());
  EXPECT_THAT(impossible["reason"].get<std::string>(), HasSubstr("not a success: time limit"));
  EXPECT_FALSE(impossible["crashed"].get<bool>());
  const nlohmann::json& hang = CaseOf(s, "hang-autopath-bicycle-s1");
  EXPECT_FALSE(hang["passed"].get<bool>());
  EXPECT_TRUE(hang["crashed"].get<bool>());
  EXPECT_THAT(hang["reason"].get<std::string>(), HasSubstr("timed out after 1 s"));
  EXPECT_TRUE(fs::exists(d / "out" / "hang-autopath-bicycle-s1" / "stderr.txt"));
  EXPECT_FALSE(fs::exists(d / "out" / "hang-autopath-bicycle-s1" / "metrics.json"));
  const std::string junit = Slurp(d / "junit.xml");
  EXPECT_THAT(junit, HasSubstr("tests=\"4\" failures=\"1\" errors=\"1\""));
  EXPECT_EQ(Shell("xmllint --noout --schema " + kData + "junit.xsd " + (d / "junit.xml").string(), d / "xmllint"), 0)
      << Slurp(d / "xmllint");
  EXPECT_TRUE(fs::is_regular_file(d / "out" / "index.html"));
  fs::remove_all(d);
}

// The pid of a child of `parent` whose command line holds `needle`, or 0.
pid_t ChildWith(pid_t parent, const std::string& needle) {
  for (const fs::directory_entry& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(e.path() / "stat");
    std::string line;
    std::getline(stat, line);
    const std::size_t close = line.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(line.substr(close + 2));
    char state = 0;
    pid_t ppid = 0;
    rest >> state >> ppid;
    if (ppid != parent) continue;
    std::string cmdline = Slurp(e.path() / "cmdline");
    for (char& c : cmdline) c = c == '\0' ? ' ' : c;
    if (cmdline.find(needle) != std::string::npos) return static_cast<pid_t>(std::stoi(name));
  }
  return 0;
}

TEST(SuiteRun, AKillNineOfACaseIsAFailedCaseNotAFailedSuite) {
  const fs::path d = TempDir("kill");
  const pid_t suite = fork();
  ASSERT_GE(suite, 0);
  if (suite == 0) {
    const std::string out = (d / "out").string(), log = (d / "log").string();
    freopen(log.c_str(), "w", stdout);
    freopen(log.c_str(), "a", stderr);
    execl(kBinary.c_str(), kBinary.c_str(), "suite", "run", (kData + "long_case.yaml").c_str(), "--jobs", "2", "--out",
          out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  pid_t victim = 0;
  for (int i = 0; i < 200 && victim == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    victim = ChildWith(suite, "root_four_barrels");
  }
  ASSERT_NE(victim, 0) << "the long case never started";
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // well into its run
  ASSERT_EQ(kill(victim, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(waitpid(suite, &status, 0), suite);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1) << Slurp(d / "log");
  const nlohmann::json s = Summary(d / "out");
  const nlohmann::json& killed = CaseOf(s, "root_four_barrels-autopath-bicycle-s1");
  EXPECT_FALSE(killed["passed"].get<bool>());
  EXPECT_EQ(killed["reason"].get<std::string>().rfind("killed by signal 9", 0), 0u) << killed["reason"];
  EXPECT_TRUE(CaseOf(s, "demo_curve-lane_follower-bicycle-s1")["passed"].get<bool>());
  fs::remove_all(d);
}

TEST(SuiteRun, SameMetricsWhateverJobsAndDiffFlagsAnEditedRegression) {
  const fs::path d = TempDir("jobs");
  const std::string smoke = kSource + "/suites/smoke.yaml";
  ASSERT_EQ(Shell(kBinary + " suite run " + smoke + " --jobs 1 --out " + (d / "j1").string() + " --junit " +
                      (d / "j1.xml").string(), d / "log1"), 0) << Slurp(d / "log1");
  ASSERT_EQ(Shell(kBinary + " suite run " + smoke + " --jobs 2 --out " + (d / "j2").string(), d / "log2"), 0)
      << Slurp(d / "log2");
  const nlohmann::json a = Summary(d / "j1"), b = Summary(d / "j2");
  ASSERT_EQ(a["cases"].size(), b["cases"].size());
  ASSERT_GE(a["cases"].size(), 4u);
  for (std::size_t i = 0; i < a["cases"].size(); ++i) {
    EXPECT_EQ(a["cases"][i]["id"], b["cases"][i]["id"]);
    EXPECT_EQ(a["cases"][i]["metrics"], b["cases"][i]["metrics"]) << a["cases"][i]["id"];
    EXPECT_TRUE(a["cases"][i]["metrics"].contains("min_obstacle_distance_m"));
  }
  EXPECT_EQ(Shell("xmllint --noout --schema " + kData + "junit.xsd " + (d / "j1.xml").string(), d / "xmllint"), 0)
      << Slurp(d / "xmllint");
  EXPECT_EQ(Shell(kBinary + " suite diff " + (d / "j1").string() + " " + (d / "j2").string(), d / "diff"), 0)
      << Slurp(d / "diff");

  // A hand-edited regression: the first case 0.3 m closer to an obstacle.
  nlohmann::json edited = b;
  nlohmann::json& m = edited["cases"][0]["metrics"];
  m["min_obstacle_distance_m"] = m["min_obstacle_distance_m"].get<double>() - 0.3;
  std::ofstream(d / "j2" / "summary.json") << edited.dump(2);
  EXPECT_EQ(Shell(kBinary + " suite diff " + (d / "j1").string() + " " + (d / "j2").string(), d / "diff"), 1);
  const std::string diff = Slurp(d / "diff");
  EXPECT_THAT(diff, HasSubstr("1 regressions"));
  EXPECT_THAT(diff, HasSubstr("REGRESSION  " + a["cases"][0]["id"].get<std::string>()));
  EXPECT_THAT(Slurp(d / "j2" / "index.html"), HasSubstr("id=\"diff-table\""));
  fs::remove_all(d);
}

TEST(SuiteRun, ListPrintsEveryCaseAndItsCommandLine) {
  const fs::path d = TempDir("list");
  ASSERT_EQ(Shell(kBinary + " suite list " + kSource + "/suites/regression.yaml", d / "log"), 0);
  const std::string out = Slurp(d / "log");
  // 9 scenarios x 2 stacks x 2 plants x 3 seeds, and the 2 pedestrian scenarios with autopath alone.
  EXPECT_THAT(out, HasSubstr("suite regression: 120 cases"));
  EXPECT_THAT(out, HasSubstr("karlsruhe_traffic_light-lattice-bicycle-s2:"));
  EXPECT_THAT(out, HasSubstr("in_car_course_pedestrians-autopath-mujoco-s3:"));
  EXPECT_THAT(out, ::testing::Not(HasSubstr("in_car_course_pedestrians-lattice")));
  EXPECT_THAT(out, HasSubstr("paper_b-lattice-mujoco-s3:  autopath run " + kSource +
                             "/scenarios/paper_b.yaml --controller lattice --plant mujoco --seed 3 --out "
                             "renders/suites/regression/paper_b-lattice-mujoco-s3\n"));
  fs::remove_all(d);
}

TEST(SuiteRun, ABadSuiteFileIsOneErrorAndExitTwo) {
  const fs::path d = TempDir("bad");
  std::ofstream(d / "bad.yaml") << "cases:\n  - scenarios: [x.yaml]\n    controller: [autopath]\n";
  EXPECT_EQ(Shell(kBinary + " suite run " + (d / "bad.yaml").string(), d / "log"), 2);
  EXPECT_THAT(Slurp(d / "log"), HasSubstr("bad.yaml:2: cases[0].scenarios: 'x.yaml' names no scenario file"));
  EXPECT_EQ(Shell(kBinary + " suite run " + kData + "failing.yaml --out " + (d / "out").string() + " --junit " +
                      (d / "no" / "j.xml").string(), d / "log"), 2);
  EXPECT_THAT(Slurp(d / "log"), HasSubstr("--junit"));
  EXPECT_TRUE(fs::is_empty(d / "out")) << "refused before any case ran";
  EXPECT_EQ(Shell(kBinary + " suite diff " + d.string() + " " + d.string(), d / "log"), 2);
  EXPECT_THAT(Slurp(d / "log"), HasSubstr("no summary.json"));
  fs::remove_all(d);
}

}  // namespace
