// `autopath bench planners` and `autopath bench map` as a user runs them: what they print and the JSON
// form of the runs (issue 4, item 7).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "../support/run_autopath.h"

namespace {

using ::testing::HasSubstr;

using autopath::testing::Outcome;
using autopath::testing::RunAutopath;

TEST(BenchPlanners, LatticeOnScenariosAAndBWritesEveryRun) {
  const std::filesystem::path json = std::filesystem::temp_directory_path() / "autopath_bench_planners_test.json";
  std::filesystem::remove(json);
  const Outcome o = RunAutopath("bench planners --planners lattice --runs 3 --json " + json.string());
  ASSERT_EQ(o.code, 0) << o.output;
  EXPECT_THAT(o.output, HasSubstr("paper_a  lattice   runs 3: found 3; solution time median"));
  EXPECT_THAT(o.output, HasSubstr("paper_b  lattice   runs 3: no_path 3; no solution"));
  std::ifstream in(json);
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["runs"].size(), 6u);
  for (const nlohmann::json& r : j["runs"]) {
    EXPECT_EQ(r["planner"], "lattice");
    EXPECT_TRUE(r["seed"].is_number_unsigned());
    for (const char* key : {"first_solution_ms", "first_length_m", "final_ms", "final_length_m"}) ASSERT_TRUE(r.contains(key)) << key;
    if (r["scenario"] == "paper_a") {
      EXPECT_EQ(r["status"], "found");
      EXPECT_GT(r["first_solution_ms"].get<double>(), 0.0);
      EXPECT_NEAR(r["first_length_m"].get<double>(), 188.9, 1.0);   // the paper's Table I
      EXPECT_EQ(r["final_length_m"], r["first_length_m"]);
    } else {
      EXPECT_EQ(r["scenario"], "paper_b");
      EXPECT_EQ(r["status"], "no_path");
      EXPECT_TRUE(r["first_solution_ms"].is_null());
      EXPECT_TRUE(r["final_length_m"].is_null());
    }
  }
  std::filesystem::remove(json);
}

// The free-space baselines on a budget that keeps CI cheap: one seeded run each on scenario A, every run
// a JSON row in the lattice's form, and the Table I layout.
TEST(BenchPlanners, BaselinesWriteTheirRunsAndTableOne) {
  const std::filesystem::path json = std::filesystem::temp_directory_path() / "autopath_bench_baselines_test.json";
  std::filesystem::remove(json);
  const Outcome o = RunAutopath("bench planners --planners lattice,aitstar,bitstar --scenarios paper_a --runs 1 "
                                "--budget-s 0.5 --json " + json.string());
  ASSERT_EQ(o.code, 0) << o.output;
  EXPECT_THAT(o.output, HasSubstr("aitstar: Reeds-Shepp, turning radius 7.01 m"));
  EXPECT_THAT(o.output, HasSubstr("paper_a  bitstar   runs 1: "));
  EXPECT_THAT(o.output, HasSubstr("TABLE I"));
  EXPECT_THAT(o.output, HasSubstr("| aitstar  |"));
  EXPECT_THAT(o.output, HasSubstr("| lattice  |  1/1 "));
  std::ifstream in(json);
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["runs"].size(), 3u);
  EXPECT_EQ(j["runs"][1]["planner"], "aitstar");
  EXPECT_EQ(j["runs"][2]["planner"], "bitstar");
  for (int i : {1, 2}) {
    const nlohmann::json& r = j["runs"][i];
    EXPECT_EQ(r["scenario"], "paper_a");
    EXPECT_EQ(r["seed"], 1u);
    if (r["status"] == "found") {
      // A solution counts only within the budget; Reeds-Shepp paths are no shorter than the straight line.
      EXPECT_LE(r["first_solution_ms"].get<double>(), 500.0);
      EXPECT_LE(r["first_solution_ms"].get<double>(), r["final_ms"].get<double>());
      EXPECT_GE(r["first_length_m"].get<double>(), 188.0);
      EXPECT_LE(r["final_length_m"].get<double>(), r["first_length_m"].get<double>());
    } else {
      EXPECT_EQ(r["status"], "timeout") << r;
      for (const char* key : {"first_solution_ms", "first_length_m", "final_ms", "final_length_m"}) {
        EXPECT_TRUE(r[key].is_null()) << key;
      }
    }
  }
  std::filesystem::remove(json);
}

TEST(BenchPlanners, UnknownPlannerIsBadInput) {
  const Outcome o = RunAutopath("bench planners --planners lattice,warp");
  EXPECT_EQ(o.code, 2);
  EXPECT_THAT(o.output, HasSubstr("--planners: unknown planner 'warp' (available: aitstar, bitstar, hybrid, lattice)"));
}

TEST(BenchMap, ReportsTheKarlsruheMapSize) {
  const Outcome o = RunAutopath(std::string("bench map ") + AUTOPATH_SHARED_DIR +
                                "/maps/lanelet2_mapping_example.osm --origin-lat 49.0 --origin-lon 8.4 --runs 1");
  ASSERT_EQ(o.code, 0) << o.output;
  EXPECT_THAT(o.output, HasSubstr("371 lanelets -> 468 lanes"));
  EXPECT_THAT(o.output, HasSubstr("map points (lattice nodes)"));
}

}  // namespace
