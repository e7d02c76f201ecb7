// The studies as a library (issue 14, item 2), called directly: the SCP study and the course with a
// stand-in trial runner (so the aggregation is checked against figures the test chose), and Table I's
// planner runs on the paper's scenarios A and B.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "config/controller_loader.h"
#include "config/scenario_loader.h"
#include "studies/closed_loop_study.h"
#include "studies/planner_study.h"

namespace autopath::study {
namespace {

const std::string kRoot = AUTOPATH_SOURCE_DIR;

scenario::Scenario Load(const std::string& name) { return config::LoadScenario(kRoot + "/scenarios/" + name + ".yaml"); }
control::ControllerConfig Autopath() { return config::LoadControllerConfig(kRoot + "/controllers/autopath.yaml"); }

// A run with `ticks` ticks, each with an MPC solve of `solve_ms`.
sim::RunResult FakeRun(double clearance_m, bool reached, int ticks, double solve_ms) {
  sim::RunResult r;
  r.metrics.min_obstacle_distance_m = clearance_m;
  r.metrics.reached_goal = reached;
  for (int i = 0; i < ticks; ++i) {
    sim::TickRecord t;
    t.solve_time_s = 1e-3 * solve_ms;
    r.log.push_back(t);
  }
  r.log.emplace_back();   // a tick without a solve
  return r;
}

// Scenario 0: clearance falls with k (ranks 1, 2, 3); scenario 1: k = 2 and 3 tie, k = 1 misses the
// goal. Each run has k ticks of k ms.
TEST(ScpStudy, RanksCountsAndSolveTimesAreTheRunnersFigures) {
  const scenario::Scenario root = Load("root_four_barrels");
  std::vector<std::string> seen;
  std::vector<int> iterations;
  const TrialRunner run = [&](const scenario::Scenario& sc, const control::ControllerConfig& cc) {
    seen.push_back(sc.name);
    iterations.push_back(cc.corridor_mpc.mpc.scp_iterations);
    EXPECT_FALSE(cc.corridor_mpc.mpc.stop_when_converged);
    const int k = cc.corridor_mpc.mpc.scp_iterations;
    const bool first = sc.name == root.name + "_00";
    const double clearance = first ? 1.0 - 0.1 * k : (k == 1 ? 0.9 : 0.5);
    return FakeRun(clearance, first || k > 1, k, k);
  };
  std::vector<int> reported;
  const ScpStudyResult r = RunScpStudy(root, Autopath(), {2, 3, 5}, run, [&](const ScpScenario& s) { reported.push_back(s.index); });
  EXPECT_EQ(seen, (std::vector<std::string>{"root_four_barrels_00", "root_four_barrels_00", "root_four_barrels_00",
                                            "root_four_barrels_01", "root_four_barrels_01", "root_four_barrels_01"}));
  EXPECT_EQ(iterations, (std::vector<int>{1, 2, 3, 1, 2, 3}));
  EXPECT_EQ(reported, (std::vector<int>{0, 1}));
  ASSERT_EQ(r.scenarios.size(), 2u);
  EXPECT_EQ(r.scenarios[0].scenario.seed, 5u);
  EXPECT_EQ(r.scenarios[1].scenario.seed, 6u);
  std::vector<int> ranks;
  for (const ScpScenario& s : r.scenarios) {
    for (const ScpRun& scp_run : s.runs) ranks.push_back(scp_run.rank);
  }
  EXPECT_EQ(ranks, (std::vector<int>{1, 2, 3, 1, 2, 2}));
  ASSERT_EQ(r.per_k.size(), 3u);
  EXPECT_EQ(r.per_k[0].rank_counts, (std::vector<int>{2, 0, 0}));
  EXPECT_EQ(r.per_k[1].rank_counts, (std::vector<int>{0, 2, 0}));
  EXPECT_EQ(r.per_k[2].rank_counts, (std::vector<int>{0, 1, 1}));
  EXPECT_DOUBLE_EQ(r.per_k[2].rank.mean, 2.5);
  EXPECT_EQ(r.per_k[0].successes, 1);   // scenario 1 with k = 1 missed the goal
  EXPECT_EQ(r.per_k[1].successes, 2);
  EXPECT_EQ(r.per_k[2].solve_ms.count, 6);   // 3 ticks in each of 2 scenarios
  EXPECT_DOUBLE_EQ(r.per_k[2].solve_ms.mean, 3.0);
}

// The perturbed scenarios depend on the seed and the index only, and move the barrels.
TEST(ScpStudy, ScenariosAreSeededPerturbationsOfTheRoot) {
  const scenario::Scenario root = Load("root_four_barrels");
  std::vector<scenario::Scenario> a, b;
  auto record = [](std::vector<scenario::Scenario>* into) -> TrialRunner {
    return [into](const scenario::Scenario& sc, const control::ControllerConfig&) {
      into->push_back(sc);
      return FakeRun(1.0, true, 1, 1.0);
    };
  };
  RunScpStudy(root, Autopath(), {3, 1, 9}, record(&a));
  RunScpStudy(root, Autopath(), {2, 1, 9}, record(&b));
  ASSERT_EQ(a.size(), 3u);
  ASSERT_EQ(b.size(), 2u);
  for (std::size_t i = 0; i < b.size(); ++i) {
    ASSERT_EQ(a[i].obstacles.size(), root.obstacles.size());
    double moved = 0.0;
    for (std::size_t j = 0; j < root.obstacles.size(); ++j) {
      EXPECT_EQ(a[i].obstacles[j].pose.x_m, b[i].obstacles[j].pose.x_m);
      moved += std::abs(a[i].obstacles[j].pose.x_m - root.obstacles[j].pose.x_m);
    }
    EXPECT_GT(moved, 0.0);
  }
  EXPECT_NE(a[0].obstacles[0].pose.x_m, a[1].obstacles[0].pose.x_m);
}

// Two controllers, three trials: trial 0 fails for the first, so Fig. 10 draws its trial 1; the
// maxima are the largest across the trials; every controller sees the same trials.
TEST(CourseStudy, SuccessesMaximaAndThePlottedTrial) {
  const scenario::Scenario course = Load("in_car_course");
  control::ControllerConfig a = Autopath(), b = Autopath();
  a.name = "first";
  b.name = "second";
  std::map<std::string, std::vector<double>> starts;
  const TrialRunner run = [&](const scenario::Scenario& sc, const control::ControllerConfig& cc) {
    starts[cc.name].push_back(sc.start.x_m);
    const int trial = std::stoi(sc.name.substr(sc.name.find("_trial") + 6));
    sim::RunResult r = FakeRun(1.0, !(cc.name == "first" && trial == 0), 2, 1.0);
    r.metrics.max_long_accel_mps2 = 0.5 + trial;
    r.metrics.max_steering_rate_radps = cc.name == "first" ? 0.1 : 0.2 * (3 - trial);
    return r;
  };
  int reported = 0;
  const CourseStudyResult r =
      RunCourseStudy(course, {a, b}, {3, 4}, run, [&](std::size_t, int, const sim::RunResult&) { ++reported; });
  EXPECT_EQ(reported, 6);
  EXPECT_EQ(starts["first"], starts["second"]);
  ASSERT_EQ(r.trials.size(), 3u);
  EXPECT_EQ(r.trials[2].name, "in_car_course_trial2");
  EXPECT_EQ(r.trials[2].seed, 6u);
  ASSERT_EQ(r.controllers.size(), 2u);
  EXPECT_EQ(r.controllers[0].successes, 2);
  EXPECT_EQ(r.controllers[1].successes, 3);
  EXPECT_DOUBLE_EQ(r.controllers[0].maxima.max_long_accel_mps2, 2.5);
  EXPECT_DOUBLE_EQ(r.controllers[1].maxima.max_steering_rate_radps, 0.6);
  EXPECT_EQ(r.plotted_trial, 1);
  ASSERT_TRUE(r.plotted.has_value());
  EXPECT_TRUE(r.plotted->metrics.success());
  EXPECT_THROW(RunCourseStudy(course, {}, {3, 4}, run), std::invalid_argument);
  EXPECT_EQ(TableThree().size(), 5u);
}

// Table I's runs on the paper's scenarios: the lattice finds scenario A's 188.9 m path (the paper's
// Table I) every run and none through B's gap; the hybrid planner passes it.
TEST(PlannerStudy, LatticeAndHybridOnScenariosAAndB) {
  const std::unique_ptr<PlannerWorld> a = MakePlannerWorld(Load("paper_a"));
  const PlannerRuns lattice = RunPlanner(*a, planning::PlannerKind::kLattice, 2, 5.0);
  ASSERT_EQ(lattice.runs.size(), 2u);
  EXPECT_EQ(lattice.statuses.at("found"), 2);
  EXPECT_EQ(lattice.runs[1].seed, a->scenario.seed + 1);
  EXPECT_EQ(lattice.runs[0].planner, "lattice");
  EXPECT_NEAR(*lattice.runs[0].first_length_m, 188.9, 1.0);
  EXPECT_EQ(lattice.runs[0].first_length_m, lattice.runs[0].final_length_m);
  EXPECT_EQ(lattice.paths_clear, 2);
  const PlannerCell cell = lattice.Cell();
  EXPECT_EQ(cell.found, 2);
  EXPECT_NEAR(cell.final_length_m, 188.9, 1.0);

  const std::unique_ptr<PlannerWorld> b = MakePlannerWorld(Load("paper_b"));
  const PlannerRuns blocked = RunPlanner(*b, planning::PlannerKind::kLattice, 1, 5.0);
  EXPECT_EQ(blocked.statuses.at("no_path"), 1);
  EXPECT_FALSE(blocked.runs[0].first_solution_ms.has_value());
  EXPECT_TRUE(std::isinf(blocked.Cell().median_first_ms));
  const PlannerRuns hybrid = RunPlanner(*b, planning::PlannerKind::kHybrid, 1, 5.0);
  ASSERT_EQ(hybrid.runs[0].status, planning::PlanStatus::kFound) << hybrid.last.message;
  EXPECT_GT(hybrid.last.samples_added, 0);
  EXPECT_LE(*hybrid.runs[0].first_solution_ms, *hybrid.runs[0].final_ms);
  EXPECT_LE(*hybrid.runs[0].final_length_m, *hybrid.runs[0].first_length_m);
}

}  // namespace
}  // namespace autopath::study
