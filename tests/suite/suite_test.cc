// The suite library without the autopath program: loading (strict, like a scenario file), case
// expansion, the judge, a process's limits (with /bin/sh as the child), the diff, the JUnit XML
// (validated by xmllint against tests/suite/data/junit.xsd) and the review page's HTML.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/input_error.h"
#include "config/suite_loader.h"
#include "suite/case_runner.h"
#include "suite/process.h"
#include "suite/report_page.h"
#include "suite/suite.h"
#include "suite/suite_diff.h"
#include "suite/summary.h"
#include "suite_files.h"

namespace autopath::suite {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::Slurp;
using testing::TempDir;

fs::path Write(const fs::path& file, const std::string& text) {
  std::ofstream(file) << text;
  return file;
}

std::string LoadError(const std::string& yaml) {
  const fs::path d = TempDir("load");
  const fs::path f = Write(d / "s.yaml", yaml);
  try {
    config::LoadSuite(f.string());
  } catch (const InputError& e) {
    fs::remove_all(d);
    return e.what();
  }
  fs::remove_all(d);
  return "";
}

const std::string kScenarios = std::string(AUTOPATH_SOURCE_DIR) + "/scenarios";

TEST(SuiteLoad, ExpandsTheCrossProductWithGlobsAndRanges) {
  const fs::path d = TempDir("expand");
  const fs::path f = Write(d / "nightly.yaml", "cases:\n"
                                              "  - scenarios: [" + kScenarios + "/paper_*.yaml]\n"
                                              "    controllers: [autopath, lattice]\n"
                                              "    plants: [bicycle, mujoco]\n"
                                              "    seed_range: {from: 3, to: 5}\n"
                                              "    perturb: {obstacles_sigma_m: 0.5}\n"
                                              "    metrics: {min_obstacle_distance_m: {min: 0.2}, sim_time_s: {max: 40}}\n");
  const Suite s = config::LoadSuite(f.string());
  EXPECT_EQ(s.name, "nightly");
  ASSERT_EQ(s.cases.size(), 2u * 2u * 2u * 3u);
  EXPECT_EQ(s.cases.front().id, "paper_a-autopath-bicycle-s3");
  EXPECT_EQ(s.cases.back().id, "paper_b-lattice-mujoco-s5");
  EXPECT_EQ(s.cases.front().expect.thresholds.size(), 2u);
  ASSERT_TRUE(s.cases.front().perturb.has_value());
  EXPECT_EQ(s.cases.front().perturb->obstacles_sigma_m, 0.5);
  EXPECT_EQ(s.cases.front().perturb->start_radius_m, 0.0);
  EXPECT_EQ(s.cases.front().wall_limit_s, 600.0);
  const std::vector<std::string> args = CaseArguments(s.cases.front(), "/o", "/o/v.mp4");
  EXPECT_THAT(args, ::testing::ElementsAre("run", kScenarios + "/paper_a.yaml", "--controller", "autopath", "--plant",
                                           "bicycle", "--seed", "3", "--out", "/o", "--perturb-obstacles-sigma",
                                           "0.500000", "--perturb-start-radius", "0.000000", "--video", "/o/v.mp4"));
  fs::remove_all(d);
}

TEST(SuiteLoad, IsAsStrictAsAScenarioFile) {
  const std::string entry = "cases:\n  - scenarios: [" + kScenarios + "/paper_a.yaml]\n    controllers: [autopath]\n"
                            "    plants: [bicycle]\n";
  EXPECT_THAT(LoadError(entry + "    seeds: [1]\n    colour: red\n"), HasSubstr(":6: cases[0].colour: unknown key"));
  EXPECT_THAT(LoadError(entry + "    seeds: [1]\n    plants: [mujoco]\n"), HasSubstr("duplicate key"));
  EXPECT_THAT(LoadError(entry), HasSubstr("cases[0].seeds: give exactly one of seeds"));
  EXPECT_THAT(LoadError(entry + "    seeds: [-1]\n"), HasSubstr("cases[0].seeds[0]: must be >= 0"));
  EXPECT_THAT(LoadError(entry + "    seeds: [1]\n    expect: crash\n"), HasSubstr("cases[0].expect: must be one of {stop, success}"));
  EXPECT_THAT(LoadError(entry + "    seeds: [1]\n    metrics: {max_speed: {max: 3}}\n"),
              HasSubstr("cases[0].metrics.max_speed: unknown key"));
  EXPECT_THAT(LoadError(entry + "    seeds: [1]\n    metrics: {sim_time_s: {min: 3, max: 2}}\n"),
              HasSubstr("cases[0].metrics.sim_time_s.max: must be >= min"));
  EXPECT_THAT(LoadError(entry + "    seeds: [1]\n    perturb: {obstacles_sigma_m: -1}\n"),
              HasSubstr("cases[0].perturb.obstacles_sigma_m: must be in [0, 10]"));
  EXPECT_THAT(LoadError(entry + "    seeds: [1, 1]\n"), HasSubstr("case paper_a-autopath-bicycle-s1 is also made by"));
  EXPECT_THAT(LoadError("cases:\n  - scenarios: [nowhere/*.yaml]\n    controllers: [autopath]\n    plants: [bicycle]\n"
                        "    seeds: [1]\n"),
              HasSubstr("'nowhere/*.yaml' names no scenario file"));
  EXPECT_THAT(LoadError("cases:\n  - scenarios: [" + kScenarios + "/paper_a.yaml]\n    controllers: [autopath]\n"
                        "    plants: [dbw]\n    seeds: [1]\n"),
              HasSubstr(":4: cases[0].plants[0]: must be one of {bicycle, mujoco}"));
  EXPECT_THAT(LoadError("cases: []\n"), HasSubstr("cases: must hold at least one entry"));
  EXPECT_THAT(LoadError(entry + "    seeds: [1]\n    name: ../up\n"), HasSubstr("cases[0].name: case id '../up-autopath"));
}

ProcessResult Exited(int code) { return {true, code, 0, false, 1.0, ""}; }

TEST(Judge, SuccessStopAndThresholds) {
  const nlohmann::json ok = {{"success", true}, {"end_reason", "goal reached"}, {"collisions", 0},
                             {"max_road_departure_m", 0.0}, {"min_obstacle_distance_m", 0.3}, {"sim_time_s", 20.0}};
  EXPECT_EQ(Judge({}, Exited(0), ok), "");
  EXPECT_THAT(Judge({}, Exited(1), ok), HasSubstr("exited 1"));
  nlohmann::json failed = ok;
  failed["success"] = false;
  failed["end_reason"] = "time limit";
  failed["limit_violations"] = {{{"name", "long_jerk_mps3"}, {"max_value", 2.0}, {"limit", 0.9}}};
  EXPECT_EQ(Judge({}, Exited(1), failed), "not a success: time limit; long_jerk_mps3 2 > 0.9");

  const Expectation stop{Expectation::Kind::kStop, {}};
  EXPECT_THAT(Judge(stop, Exited(0), ok), HasSubstr("expected a standstill"));
  nlohmann::json stopped = failed;
  stopped["end_reason"] = "stopped: blocked";
  EXPECT_EQ(Judge(stop, Exited(1), stopped), "");
  stopped["collisions"] = 1;
  EXPECT_THAT(Judge(stop, Exited(1), stopped), HasSubstr("after 1 collisions"));

  const Expectation clear{Expectation::Kind::kSuccess, {{"min_obstacle_distance_m", 0.5, std::nullopt}}};
  EXPECT_EQ(Judge(clear, Exited(0), ok), "min_obstacle_distance_m 0.3 < min 0.5");
  nlohmann::json no_obstacles = ok;
  no_obstacles["min_obstacle_distance_m"] = nullptr;
  EXPECT_THAT(Judge(clear, Exited(0), no_obstacles), HasSubstr("not measured"));

  EXPECT_EQ(Judge({}, {true, -1, SIGKILL, false, 1.0, ""}, nullptr), "killed by signal 9 (Killed)");
  EXPECT_THAT(Judge({}, Exited(2), nullptr), HasSubstr("bad input"));
  EXPECT_THAT(Judge({}, Exited(0), nullptr), HasSubstr("wrote no metrics.json"));
}

TEST(Process, ExitCodeSignalTimeoutAndOutputs) {
  const fs::path d = TempDir("process");
  const ProcessResult e = RunProcess("/bin/sh", {"-c", "echo out; echo err >&2; exit 3"}, d / "o", d / "e", 10.0);
  EXPECT_TRUE(e.Ok());
  EXPECT_EQ(e.exit_code, 3);
  EXPECT_EQ(Slurp(d / "o"), "out\n");
  EXPECT_EQ(Slurp(d / "e"), "err\n");
  const ProcessResult k = RunProcess("/bin/sh", {"-c", "kill -9 $$"}, d / "o", d / "e", 10.0);
  EXPECT_EQ(k.signal, SIGKILL);
  EXPECT_FALSE(k.Ok());
  // A hang, and a grandchild that would outlive it: the whole group goes.
  const ProcessResult h = RunProcess("/bin/sh", {"-c", "sleep 30 & sleep 30"}, d / "o", d / "e", 0.5);
  EXPECT_TRUE(h.timed_out);
  EXPECT_LT(h.wall_s, 5.0);
  EXPECT_THAT(h.Describe(), HasSubstr("timed out"));
  const ProcessResult n = RunProcess(d / "no_such_program", {}, d / "o", d / "e", 1.0);
  EXPECT_FALSE(n.started);
  fs::remove_all(d);
}

// A summary as Summarize writes it, with two cases.
nlohmann::json TwoCases() {
  auto c = [](const std::string& id, bool passed, double clearance, double jerk) {
    return nlohmann::json{{"id", id}, {"scenario", "paper_a"}, {"controller", "autopath"}, {"plant", "bicycle"},
                          {"seed", 1}, {"perturb", nullptr}, {"expect", "success"}, {"passed", passed},
                          {"reason", passed ? "" : "not a success: time limit <b>"}, {"process", "exit 1"},
                          {"crashed", false},
                          {"metrics", {{"reached_goal", passed}, {"min_obstacle_distance_m", clearance},
                                       {"max_long_jerk_mps3", jerk}, {"sim_time_s", 30.0}, {"end_reason", "goal reached"}}},
                          {"timing", {{"case_wall_s", 2.5}, {"solve_time_ms", {{"median", 4.0}, {"p95", 8.0}, {"max", 9.0}}}}},
                          {"video", ""}, {"charts", {"speed.png"}}, {"stderr_tail", passed ? "" : "a\x01 <err>"}};
  };
  return {{"suite", "t"}, {"file", "t.yaml"}, {"description", "d"}, {"backend", "local"}, {"jobs", 2}, {"wall_s", 3.25},
          {"total", 2}, {"passed", 1}, {"failed", 1},
          {"groups", {{{"controller", "autopath"}, {"plant", "bicycle"}, {"passed", 1}, {"cases", 2}}}},
          {"cases", {c("a", true, 0.4, 0.8), c("b", false, 0.3, 0.8)}}};
}

TEST(Diff, FlagsAHandEditedRegression) {
  const nlohmann::json old = TwoCases();
  EXPECT_EQ(DiffSummaries(old, old)["regressions"], 0);
  nlohmann::json edited = old;
  edited["cases"][0]["passed"] = false;                                  // a: pass -> fail
  edited["cases"][1]["metrics"]["min_obstacle_distance_m"] = 0.2;       // b: 0.1 m closer (tolerance 0.05)
  edited["cases"][1]["metrics"]["max_long_jerk_mps3"] = 0.82;           // within 5 % of 0.9: not a move
  edited["cases"][1]["timing"]["solve_time_ms"]["p95"] = 80.0;          // measured: listed, not judged
  const nlohmann::json d = DiffSummaries(old, edited);
  EXPECT_EQ(d["regressions"], 2);
  ASSERT_EQ(d["outcomes"].size(), 1u);
  EXPECT_EQ(d["outcomes"][0]["id"], "a");
  ASSERT_EQ(d["moved"].size(), 2u);
  EXPECT_EQ(d["moved"][0]["metric"], "min_obstacle_distance_m");
  EXPECT_TRUE(d["moved"][0]["regression"].get<bool>());
  EXPECT_EQ(d["moved"][1]["metric"], "timing.solve_time_ms.p95");
  EXPECT_FALSE(d["moved"][1]["judged"].get<bool>());
  // The other way round, both are improvements.
  const nlohmann::json back = DiffSummaries(edited, old);
  EXPECT_EQ(back["regressions"], 0);
  EXPECT_EQ(back["improvements"], 2);  // the solve time counts in neither
  edited["cases"].erase(0);
  EXPECT_EQ(DiffSummaries(old, edited)["removed"], nlohmann::json({"a"}));
}

TEST(JUnit, ValidatesAgainstTheSchemaAndCountsFailures) {
  const fs::path d = TempDir("junit");
  nlohmann::json s = TwoCases();
  s["cases"].push_back(s["cases"][1]);
  s["cases"][2]["id"] = "c";
  s["cases"][2]["crashed"] = true;
  s["total"] = 3;
  WriteJUnit(s, (d / "j.xml").string());
  const std::string xml = Slurp(d / "j.xml");
  EXPECT_THAT(xml, HasSubstr("tests=\"3\" failures=\"1\" errors=\"1\""));
  EXPECT_THAT(xml, HasSubstr("<failure type=\"expectation\" message=\"not a success: time limit &lt;b>\""));
  EXPECT_THAT(xml, HasSubstr("<error type=\"crash\""));
  EXPECT_THAT(xml, HasSubstr("<system-err>a? &lt;err&gt;</system-err>"));  // no control character in XML 1.0
  const std::string cmd = "xmllint --noout --schema " + std::string(AUTOPATH_SOURCE_DIR) + "/tests/suite/data/junit.xsd " +
                          (d / "j.xml").string();
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  // The schema can fail: a testcase without a name is refused.
  Write(d / "bad.xml", "<testsuites><testsuite name=\"x\" tests=\"1\" failures=\"0\" errors=\"0\"><testcase/>"
                       "</testsuite></testsuites>");
  const std::string bad = "xmllint --noout --schema " + std::string(AUTOPATH_SOURCE_DIR) +
                          "/tests/suite/data/junit.xsd " + (d / "bad.xml").string() + " 2>/dev/null";
  EXPECT_NE(std::system(bad.c_str()), 0);
  fs::remove_all(d);
}

TEST(ReviewPage, OneRowPerCaseEscapedAndTheDiff) {
  const fs::path d = TempDir("page");
  nlohmann::json s = TwoCases();
  nlohmann::json edited = s;
  edited["cases"][0]["passed"] = false;
  WriteReviewPage(edited, DiffSummaries(s, edited), d.string());
  const std::string html = Slurp(d / "index.html");
  std::size_t rows = 0;
  for (std::size_t p = html.find("<tr class=\"", html.find("<table id=\"cases\"")); p != std::string::npos;
       p = html.find("<tr class=\"", p + 1)) {
    ++rows;
  }
  EXPECT_EQ(rows, 2u);
  EXPECT_THAT(html, HasSubstr("time limit &lt;b&gt;"));
  EXPECT_THAT(html, ::testing::Not(HasSubstr("<b>\"")));
  EXPECT_THAT(html, HasSubstr("id=\"diff-table\""));
  EXPECT_THAT(html, HasSubstr("<img class=\"chart\" alt=\"speed.png\" src=\"a/speed.png\">"));
  fs::remove_all(d);
}

}  // namespace
}  // namespace autopath::suite
