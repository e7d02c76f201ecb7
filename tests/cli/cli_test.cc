// The autopath program as a user runs it: exit codes, one-line errors, the files a run writes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "../support/run_autopath.h"

namespace {

using ::testing::HasSubstr;

using autopath::testing::Outcome;
using autopath::testing::RunAutopath;

std::filesystem::path TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("autopath_cli_test_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

std::string Write(const std::filesystem::path& dir, const std::string& name, const std::string& text) {
  std::filesystem::create_directories(dir);
  const auto p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

TEST(Cli, RunsTheDemoScenarioAndWritesMetricsAndTrajectory) {
  const auto out = TempDir("demo");
  const Outcome o = RunAutopath("run scenarios/demo_curve.yaml --plant mujoco --out " + out.string());
  EXPECT_EQ(o.code, 0) << o.output;
  EXPECT_THAT(o.output, HasSubstr("demo_curve: success (goal reached)"));
  std::ifstream in(out / "metrics.json");
  const nlohmann::json m = nlohmann::json::parse(in);
  EXPECT_TRUE(m["reached_goal"].get<bool>());
  EXPECT_EQ(m["collisions"].get<int>(), 0);
  EXPECT_EQ(m["plant"], "mujoco");
  EXPECT_EQ(m["controller"], "autopath");   // the default stack
  EXPECT_LE(m["max_steering_angle_rad"].get<double>(), 0.52);
  EXPECT_TRUE(std::filesystem::file_size(out / "trajectory.csv") > 1000);
  std::filesystem::remove_all(out);
}

TEST(Cli, AFailedRunExitsWithOne) {
  // The lane follower ignores obstacles: on scenario A it runs into the items and the run fails.
  const auto out = TempDir("fail");
  const Outcome o =
      RunAutopath("run scenarios/paper_a.yaml --controller lane_follower --plant bicycle --out " + out.string());
  EXPECT_EQ(o.code, 1) << o.output;
  EXPECT_THAT(o.output, HasSubstr("FAILED"));
  std::filesystem::remove_all(out);
}

TEST(Cli, BadInputIsOneLineAndExitCodeTwo) {
  const auto dir = TempDir("bad");
  const std::string bad = Write(dir, "bad.yaml", "road:\n  lanes: 2\n");
  Outcome o = RunAutopath("validate " + bad);
  EXPECT_EQ(o.code, 2);
  EXPECT_EQ(o.output, "autopath: " + bad + ":2: road.origin: missing required key\n");

  o = RunAutopath("run /nonexistent/s.yaml");
  EXPECT_EQ(o.code, 2);
  EXPECT_EQ(o.output, "autopath: /nonexistent/s.yaml: cannot open file\n");

  o = RunAutopath("run scenarios/paper_a.yaml --controller no_such_stack");
  EXPECT_EQ(o.code, 2);
  EXPECT_THAT(o.output, HasSubstr("--controller: controller 'no_such_stack' not found"));

  // The shipped lane follower with its rate (line 4) out of range: reported at the key by the config's
  // own rule (ControllerConfig::IsValid).
  std::ifstream shipped(std::string(AUTOPATH_SOURCE_DIR) + "/controllers/lane_follower.yaml");
  std::string text((std::istreambuf_iterator<char>(shipped)), std::istreambuf_iterator<char>());
  ASSERT_NE(text.find("\nrate_hz: 20\n"), std::string::npos);
  text.replace(text.find("\nrate_hz: 20\n"), 13, "\nrate_hz: 500\n");
  const std::string ctrl = Write(dir, "c.yaml", text);
  o = RunAutopath("run scenarios/paper_a.yaml --controller " + ctrl + " --out " + (dir / "refused").string());
  EXPECT_EQ(o.code, 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "refused"));  // a refused run writes nothing
  EXPECT_EQ(o.output, "autopath: " + ctrl +
                          ":4: rate_hz: Invalid configuration. ControllerConfig::rate_hz = 500. Violated constraint: in [1, 200]\n");

  o = RunAutopath("run scenarios/paper_a.yaml --plant teleport");
  EXPECT_EQ(o.code, 2);

  o = RunAutopath("frobnicate");
  EXPECT_EQ(o.code, 2);
  std::filesystem::remove_all(dir);
}

TEST(Cli, ValidateAcceptsEveryShippedScenario) {
  for (const auto& e : std::filesystem::directory_iterator(std::string(AUTOPATH_SOURCE_DIR) + "/scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    const Outcome o = RunAutopath("validate " + e.path().string());
    EXPECT_EQ(o.code, 0) << o.output;
    EXPECT_THAT(o.output, HasSubstr(": valid ("));
  }
}

TEST(Cli, SameSeedSameTrajectory) {
  const auto a = TempDir("det_a"), b = TempDir("det_b");
  ASSERT_EQ(RunAutopath("run scenarios/demo_curve.yaml --plant mujoco --seed 3 --out " + a.string()).code, 0);
  ASSERT_EQ(RunAutopath("run scenarios/demo_curve.yaml --plant mujoco --seed 3 --out " + b.string()).code, 0);
  auto slurp = [](const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  EXPECT_EQ(slurp(a / "trajectory.csv"), slurp(b / "trajectory.csv"));
  std::filesystem::remove_all(a);
  std::filesystem::remove_all(b);
}

// CommonRoad files (issue 13, item 4): run, validate and import, the marks of what a run left out, the
// choice of a planning problem, and bad input as one line at file:line with exit code 2.
const std::string kTutorial = "../shared/commonroad/ZAM_Tutorial-1_2_T-1.xml";
const std::string kLoadingBay = "../shared/commonroad/ZAM_Loading_Bay-1_1_T.xml";

TEST(Cli, RunsACommonRoadScenarioAndMarksTheDynamicObstaclesItLeftOut) {
  const auto out = TempDir("commonroad");
  const Outcome o = RunAutopath("run " + kTutorial + " --plant bicycle --out " + out.string());
  EXPECT_EQ(o.code, 0) << o.output;
  EXPECT_THAT(o.output, HasSubstr("ZAM_Tutorial-1_2_T-1: success (goal reached)"));
  EXPECT_THAT(o.output, HasSubstr("autopath: note: " + kTutorial + ": dynamic obstacles 42, 44 are ignored"));
  std::ifstream in(out / "metrics.json");
  const nlohmann::json m = nlohmann::json::parse(in);
  EXPECT_EQ(m["planning_problem"], "100");
  EXPECT_EQ(m["ignored_dynamic_obstacles"], nlohmann::json::array({"42", "44"}));
  EXPECT_EQ(m["notes"].size(), 1u);
  std::filesystem::remove_all(out);
}

TEST(Cli, ChoosesAPlanningProblemAndSaysWhyOneIsRefused) {
  const auto out = TempDir("loading_bay");
  Outcome o = RunAutopath("run " + kLoadingBay + " --planning-problem 107 --plant bicycle --out " + out.string());
  EXPECT_EQ(o.code, 1) << o.output;
  EXPECT_THAT(o.output, HasSubstr("ZAM_Loading_Bay-1_1_T_107: FAILED (stopped: controller failed"));
  EXPECT_THAT(o.output, HasSubstr("planning problem 107: no car-lane map point puts the car's centre in the goal area"));
  o = RunAutopath("validate " + kLoadingBay + " --planning-problem 111");
  EXPECT_EQ(o.code, 0) << o.output;
  // The map points depend on the sampling step (about 1.1 km of lanes at 1 m), not on the problem.
  EXPECT_THAT(o.output, HasSubstr(": valid (3 lanes, "));
  EXPECT_THAT(o.output, HasSubstr(" map points, 67 obstacles, planning problem 111)"));
  o = RunAutopath("validate " + kLoadingBay + " --planning-problem 5");
  EXPECT_EQ(o.code, 2);
  EXPECT_EQ(o.output, "autopath: " + kLoadingBay +
                          ": --planning-problem: no planning problem 5 in the file; it has 100, 101, 102, 103, 104, 105, 106, "
                          "107, 108, 109, 110, 111\n");
  o = RunAutopath("validate scenarios/paper_a.yaml --planning-problem 100");
  EXPECT_EQ(o.code, 2);
  EXPECT_THAT(o.output, HasSubstr("--planning-problem: applies to CommonRoad scenario files (.xml) only"));
  std::filesystem::remove_all(out);
}

TEST(Cli, ImportsACommonRoadScenarioAsAYamlScenarioThatRuns) {
  const auto dir = TempDir("import");
  std::filesystem::create_directories(dir);
  const std::string yaml = (dir / "tutorial.yaml").string();
  Outcome o = RunAutopath("import " + kTutorial + " --out " + yaml);
  EXPECT_EQ(o.code, 0) << o.output;
  EXPECT_THAT(o.output, HasSubstr("wrote " + yaml + " (planning problem 100, 1 obstacles)"));
  o = RunAutopath("validate " + yaml);
  EXPECT_EQ(o.code, 0) << o.output;
  EXPECT_THAT(o.output, HasSubstr("valid (3 lanes, 600 map points, 1 obstacles, planning problem 100, dynamic obstacles ignored: 42, 44)"));
  o = RunAutopath("run " + yaml + " --plant bicycle --out " + (dir / "run").string());
  EXPECT_EQ(o.code, 0) << o.output;
  EXPECT_THAT(o.output, HasSubstr("tutorial: success (goal reached) after 3.5 s"));
  EXPECT_THAT(o.output, HasSubstr("dynamic obstacles 42, 44 are ignored"));
  // Nothing half-written beside it, and import reads CommonRoad files only.
  for (const auto& e : std::filesystem::directory_iterator(dir)) EXPECT_EQ(e.path().filename().string().find(".tutorial"), std::string::npos);
  o = RunAutopath("import scenarios/paper_a.yaml --out " + (dir / "a.yaml").string());
  EXPECT_EQ(o.code, 2);
  EXPECT_THAT(o.output, HasSubstr("import reads CommonRoad scenario files (.xml)"));
  o = RunAutopath("import " + kTutorial + " --out /nonexistent/dir/t.yaml");
  EXPECT_EQ(o.code, 2) << o.output;
  std::filesystem::remove_all(dir);
}

TEST(Cli, BrokenOrUnsupportedCommonRoadInputIsOneLineAtItsLine) {
  const auto dir = TempDir("commonroad_bad");
  const std::string broken = Write(dir, "broken.xml", "<?xml version=\"1.0\"?>\n<commonRoad commonRoadVersion=\"2020a\" timeStepSize=\"0.1\">\n  <lanelet id=\"1\">\n</commonRoad>\n");
  Outcome o = RunAutopath("run " + broken);
  EXPECT_EQ(o.code, 2);
  EXPECT_THAT(o.output, ::testing::MatchesRegex("autopath: " + broken + ":[34]: xml: broken XML: .*\n"));
  const std::string unsupported = Write(dir, "unsupported.xml",
                                        "<?xml version=\"1.0\"?>\n<commonRoad commonRoadVersion=\"2018b\" timeStepSize=\"0.1\">\n"
                                        "  <staticObstacle id=\"1\"/>\n</commonRoad>\n");
  o = RunAutopath("validate " + unsupported);
  EXPECT_EQ(o.code, 2);
  EXPECT_EQ(o.output, "autopath: " + unsupported +
                          ":3: staticObstacle: is a CommonRoad 2020a element; this file is 2018b, which writes obstacles as <obstacle> "
                          "with a <role>\n");
  std::filesystem::remove_all(dir);
}

}  // namespace
