// The free-space baselines (AIT*, BIT* on Reeds-Shepp) on small procedural roads: solved paths are
// re-checked with the collision model and the drivable area, budgets end in timeouts, seeds repeat.
#include "planning/ompl_baseline.h"

#include <gtest/gtest.h>

#include <cmath>

#include "../support/obstacles.h"
#include "test_maps.h"

namespace autopath::planning {
namespace {

Obstacle Barrel(double x, double y) { return autopath::testing::MakeBarrel(x, y); }

Obstacle Barricade(double x, double y, double width_m) {
  Obstacle o;
  o.id = "barricade";
  o.kind = ObstacleKind::kBarricade;
  o.pose = {x, y, 0.0};
  o.length_m = 1.0;
  o.width_m = width_m;
  o.height_m = 1.0;
  return o;
}

struct World {
  explicit World(const std::vector<Obstacle>& obstacles, double length_m = 60.0)
      : map(map::BuildProceduralMap(testing::TwoLanes(length_m))), index(map), checker(vehicle, {}) {
    checker.SetObstacles(obstacles);
  }

  OmplBaseline Baseline(OmplPlanner planner, bool stop_at_first, std::uint64_t seed = 1) const {
    OmplBaselineConfig c;
    c.planner = planner;
    c.stop_at_first_solution = stop_at_first;
    c.seed = seed;
    return OmplBaseline(index, checker, vehicle, lattice, c);
  }

  // Every point clear and on the road, the pieces between points clear at the checker's resolution,
  // s adding up to the length, curvature within the turning radius.
  void ExpectPathValid(const PlanResult& r, const OmplBaseline& baseline, const Pose2& start,
                       const Pose2& goal) const {
    ASSERT_TRUE(r.IsSolutionUsable()) << r.message;
    ASSERT_FALSE(r.improvements.empty());
    ASSERT_GE(r.path.size(), 2u);
    const std::vector<PathPoint>& path = r.path;
    EXPECT_NEAR((path.front().pose.position() - start.position()).norm(), 0.0, 1e-6);
    EXPECT_NEAR((path.back().pose.position() - goal.position()).norm(), 0.0, 1e-6);
    EXPECT_NEAR(std::abs(WrapAngle(path.back().pose.yaw_rad - goal.yaw_rad)), 0.0, 1e-6);
    std::vector<Pose2> poses;
    for (std::size_t i = 0; i < path.size(); ++i) {
      EXPECT_TRUE(checker.IsPoseFree(path[i].pose)) << "point " << i;
      EXPECT_TRUE(baseline.OnDrivableArea(path[i].pose)) << "point " << i;
      EXPECT_GE(path[i].lane, 0);
      EXPECT_LE(std::abs(path[i].curvature_1pm), 1.0 / baseline.turning_radius_m() + 1e-12);
      if (i > 0) {
        const double chord = (path[i].pose.position() - path[i - 1].pose.position()).norm();
        EXPECT_LE(chord, path[i].s_m - path[i - 1].s_m + 1e-9);
        EXPECT_LE(path[i].s_m - path[i - 1].s_m, 0.5 + 1e-9);   // path_step_m
      }
      poses.push_back(path[i].pose);
    }
    EXPECT_TRUE(checker.IsPathFree(poses));
    EXPECT_NEAR(r.length_m, path.back().s_m, 1e-6);
    EXPECT_NEAR(r.length_m, r.improvements.back().length_m, 1e-6);
    EXPECT_GE(r.length_m, (goal.position() - start.position()).norm() - 1e-9);
    EXPECT_LE(r.improvements.back().length_m, r.improvements.front().length_m);
    EXPECT_LE(r.improvements.front().time_s, r.improvements.back().time_s);
    EXPECT_GT(r.collision_checks, 0);
  }

  VehicleParams vehicle;
  LatticeConfig lattice;
  map::RoadMap map;
  map::MapIndex index;
  collision::CollisionChecker checker;
};

const Pose2 kStart{5.0, 1.75, 0.0};
const Pose2 kGoal{50.0, 1.75, 0.0};

// One run of `baseline` from `start` to `goal` within `budget_s` (on the steady clock).
PlanResult PlanOnce(OmplBaseline& baseline, const Pose2& start, const Pose2& goal, double budget_s) {
  EXPECT_TRUE(baseline.SetDestination({goal}));
  return baseline.Plan(start, {budget_s});
}

// Also the guard of the state space: AIT* runs on Reeds-Shepp (on Dubins, Debian's OMPL 1.5.2 aborts
// the process, shared/DEPENDENCIES.md trap 6, so no test may try it).
TEST(OmplBaseline, AitStarOnReedsSheppPassesOneBarrel) {
  const World w({Barrel(28.0, 1.75)});
  OmplBaseline aitstar = w.Baseline(OmplPlanner::kAitStar, true);
  EXPECT_NEAR(aitstar.turning_radius_m(), 7.0, 0.05);   // 4.67 m kinematic x 1.5, as the lattice
  const PlanResult r = PlanOnce(aitstar, kStart, kGoal, 60.0);
  w.ExpectPathValid(r, aitstar, kStart, kGoal);
  EXPECT_EQ(r.improvements.size(), 1u);   // stopped at the first
  // Around the barrel: some of the path leaves the right lane's centreline.
  double max_offset = 0.0;
  for (const PathPoint& p : r.path) max_offset = std::max(max_offset, std::abs(p.pose.y_m - 1.75));
  EXPECT_GT(max_offset, 0.8);
}

TEST(OmplBaseline, BitStarPassesOneBarrelAndImprovesUntilTheBudget) {
  const World w({Barrel(28.0, 1.75)});
  OmplBaseline bitstar = w.Baseline(OmplPlanner::kBitStar, false, 3);
  const PlanResult r = PlanOnce(bitstar, kStart, kGoal, 1.0);
  w.ExpectPathValid(r, bitstar, kStart, kGoal);
  for (std::size_t i = 1; i < r.improvements.size(); ++i) {
    EXPECT_LT(r.improvements[i].length_m, r.improvements[i - 1].length_m);
    EXPECT_GE(r.improvements[i].time_s, r.improvements[i - 1].time_s);
  }
  EXPECT_GE(r.time_s, 1.0);   // ran to its budget: it does not stop at the first solution
}

TEST(OmplBaseline, SameSeedSameFirstSolution) {
  const World w({Barrel(28.0, 1.75)});
  for (const OmplPlanner planner : {OmplPlanner::kBitStar, OmplPlanner::kAitStar}) {
    OmplBaseline seven = w.Baseline(planner, true, 7), eight = w.Baseline(planner, true, 8);
    const PlanResult a = PlanOnce(seven, kStart, kGoal, 60.0);
    const PlanResult other = PlanOnce(eight, kStart, kGoal, 60.0);   // RNGs in between
    const PlanResult b = PlanOnce(seven, kStart, kGoal, 60.0);
    ASSERT_TRUE(a.IsSolutionUsable() && b.IsSolutionUsable() && other.IsSolutionUsable()) << ToString(planner);
    EXPECT_EQ(a.improvements.front().length_m, b.improvements.front().length_m) << ToString(planner);
    ASSERT_EQ(a.path.size(), b.path.size()) << ToString(planner);
    for (std::size_t i = 0; i < a.path.size(); ++i) {
      EXPECT_EQ(a.path[i].pose.x_m, b.path[i].pose.x_m);
      EXPECT_EQ(a.path[i].pose.y_m, b.path[i].pose.y_m);
    }
  }
}

TEST(OmplBaseline, TinyBudgetEndsInTimeoutWithoutAPath) {
  const World w({Barrel(28.0, 1.75)});
  for (const OmplPlanner planner : {OmplPlanner::kAitStar, OmplPlanner::kBitStar}) {
    OmplBaseline baseline = w.Baseline(planner, false);
    const PlanResult r = PlanOnce(baseline, kStart, kGoal, 1e-4);
    EXPECT_EQ(r.status, PlanStatus::kTimeout) << r.message;
    EXPECT_TRUE(r.path.empty());
    EXPECT_TRUE(r.improvements.empty());
    EXPECT_NE(r.message.find("no solution within the budget of 0.0001 s"), std::string::npos) << r.message;
  }
}

TEST(OmplBaseline, BlockedRoadEndsInTimeoutAtTheBudget) {
  // A barricade across both lanes: the goal cannot be reached.
  const World w({Barricade(28.0, 3.5, 7.5)});
  for (const OmplPlanner planner : {OmplPlanner::kAitStar, OmplPlanner::kBitStar}) {
    OmplBaseline baseline = w.Baseline(planner, false);
    const PlanResult r = PlanOnce(baseline, kStart, kGoal, 0.3);
    EXPECT_EQ(r.status, PlanStatus::kTimeout) << ToString(planner) << ": " << r.message;
    EXPECT_TRUE(r.path.empty());
    EXPECT_GE(r.time_s, 0.3);
  }
}

TEST(OmplBaseline, StartAndGoalAreCheckedAgainstObstaclesAndTheRoad) {
  const World w({Barrel(28.0, 1.75)});
  OmplBaseline baseline = w.Baseline(OmplPlanner::kBitStar, true);
  EXPECT_EQ(baseline.Plan(kStart, {1.0}).message, "no destination set");
  const PlanResult in_barrel = PlanOnce(baseline, {27.0, 1.75, 0.0}, kGoal, 1.0);
  EXPECT_EQ(in_barrel.status, PlanStatus::kInvalidStart);
  EXPECT_EQ(in_barrel.message, "the start pose is in collision");
  const PlanResult off_road = PlanOnce(baseline, kStart, {50.0, 9.0, 0.0}, 1.0);
  EXPECT_EQ(off_road.status, PlanStatus::kInvalidGoal);
  EXPECT_EQ(off_road.message, "the goal pose is off the drivable area");
  // The footprint's centre decides, not the rear axle: a rear axle on the road with the centre past its end.
  EXPECT_TRUE(baseline.OnDrivableArea({58.0, 1.75, M_PI}));
  EXPECT_FALSE(baseline.OnDrivableArea({59.5, 1.75, 0.0}));
  EXPECT_TRUE(baseline.OnDrivableArea({5.0, 6.9, 0.0}));
  EXPECT_FALSE(baseline.OnDrivableArea({5.0, 7.1, 0.0}));
}

TEST(OmplBaseline, RefusesABadConfig) {
  const World w({});
  OmplBaselineConfig c;
  c.path_step_m = 0.0;
  std::string error;
  EXPECT_FALSE(c.IsValid(&error));
  EXPECT_EQ(error, "Invalid configuration. OmplBaselineConfig::path_step_m = 0. Violated constraint: > 0");
  EXPECT_THROW(OmplBaseline(w.index, w.checker, w.vehicle, w.lattice, c), std::invalid_argument);
}

}  // namespace
}  // namespace autopath::planning
