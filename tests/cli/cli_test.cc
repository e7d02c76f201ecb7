// The autopath program as a user runs it: exit codes, one-line errors, the files a run writes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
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

  const std::string ctrl = Write(dir, "c.yaml", "type: lane_follower\nrate_hz: 500\n");
  o = RunAutopath("run scenarios/paper_a.yaml --controller " + ctrl + " --out " + (dir / "refused").string());
  EXPECT_EQ(o.code, 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "refused"));  // a refused run writes nothing
  EXPECT_EQ(o.output, "autopath: " + ctrl + ":2: rate_hz: must be in [1, 200], got 500\n");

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

}  // namespace
