#include "control/path_supervisor.h"

#include <gtest/gtest.h>

#include "../support/obstacles.h"

namespace autopath::control {
namespace {

Obstacle Barrel(const std::string& id, double x, double y) { return testing::MakeBarrel(x, y, 0.3, id); }

// A planner that returns a straight path along y = `y_` from the start, or fails when told to.
struct FakePlanner {
  double y = 0.0;
  int length_m = 100;
  bool fail = false;
  int calls = 0;
  Pose2 last_start;
  planning::PlanResult operator()(const Pose2& start) {
    ++calls;
    last_start = start;
    planning::PlanResult r;
    if (fail) {
      r.status = planning::PlanStatus::kNoPath;
      r.message = "no way";
      return r;
    }
    r.status = planning::PlanStatus::kFound;
    for (int i = 0; i <= length_m; ++i) r.path.push_back({{start.x_m + i, y, 0.0}, static_cast<double>(i), 0.0, 0});
    r.length_m = length_m;
    return r;
  }
};

plant::Measurement At(double x, double y) {
  plant::Measurement m;
  m.pose = {x, y, 0.0};
  return m;
}

struct Fixture {
  Fixture() : checker(VehicleParams{}, collision::CollisionConfig{}),
              supervisor(PathSupervisorConfig{}, &checker,
                         [this](const Pose2& s, const std::vector<Obstacle>&) { return planner(s); }) {}
  FakePlanner planner;
  collision::CollisionChecker checker;
  PathSupervisor supervisor;
};

TEST(PathSupervisor, PlansFirstThenOnlyWhenSomethingChanges) {
  Fixture f;
  PathSupervisor::Update u = f.supervisor.Step(0.0, At(0, 0), {});
  EXPECT_TRUE(u.replanned);
  EXPECT_TRUE(u.path_changed);
  EXPECT_EQ(u.message, "replanned (first plan)");
  u = f.supervisor.Step(0.05, At(1, 0), {});
  EXPECT_FALSE(u.replanned);
  EXPECT_TRUE(u.has_path);
  // A new obstacle off the path: it replans, the checker now holds the obstacle, and the current path
  // stays because it is still clear and the new one is no shorter than what remains of it.
  u = f.supervisor.Step(0.1, At(2, 0), {Barrel("b", 30, 5)});
  EXPECT_TRUE(u.replanned);
  EXPECT_FALSE(u.path_changed);
  EXPECT_EQ(u.message, "kept the path (new obstacle seen): still clear, and no shorter one");
  EXPECT_EQ(f.checker.obstacles().size(), 1u);
  // The same obstacle again, or barely moved: nothing.
  u = f.supervisor.Step(0.15, At(3, 0), {Barrel("b", 30.1, 5)});
  EXPECT_FALSE(u.replanned);
  // Moved by more than the threshold: new, and this time the planner finds a much shorter path.
  f.planner.length_m = 50;
  u = f.supervisor.Step(0.2, At(4, 0), {Barrel("b", 31, 5)});
  EXPECT_TRUE(u.path_changed);
  EXPECT_EQ(u.message, "replanned (new obstacle seen)");
  EXPECT_EQ(f.planner.calls, 3);
  // A new obstacle on the path: the path is replaced even by a longer one.
  f.planner.length_m = 100;
  f.planner.y = 3.0;
  u = f.supervisor.Step(0.3, At(5, 0), {Barrel("on_path", 20, 0)});
  EXPECT_TRUE(u.path_changed);
  EXPECT_DOUBLE_EQ(f.supervisor.path().back().pose.y_m, 3.0);
}

TEST(PathSupervisor, ReplansFromThePathAheadOfTheCarAndKeepsTheStretchBefore) {
  // Two cars a fraction of a metre apart on the same path see the same new obstacle: both replans
  // start from the same pose on the path (the point replan_lead_m ahead), so they give one path.
  std::vector<std::vector<planning::PathPoint>> paths;
  for (double x : {10.1, 10.4}) {
    Fixture f;
    f.supervisor.Step(0.0, At(0, 0), {});
    f.planner.y = 3.0;
    const PathSupervisor::Update u = f.supervisor.Step(1.0, At(x, 0.05), {Barrel("on_path", 40, 0)});
    ASSERT_TRUE(u.path_changed) << u.message;
    EXPECT_DOUBLE_EQ(f.planner.last_start.x_m, 13.0);   // path points 1 m apart: the first >= 3 m ahead
    EXPECT_DOUBLE_EQ(f.planner.last_start.y_m, 0.0);
    const std::vector<planning::PathPoint>& p = f.supervisor.path();
    // The kept stretch, from the car's nearest path point, then the new plan; s runs on from 0.
    EXPECT_DOUBLE_EQ(p.front().pose.x_m, 10.0);
    EXPECT_DOUBLE_EQ(p.front().s_m, 0.0);
    for (std::size_t i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(p[i].pose.y_m, 0.0);
    EXPECT_DOUBLE_EQ(p[3].pose.x_m, 13.0);
    EXPECT_DOUBLE_EQ(p[3].s_m, 3.0);
    EXPECT_DOUBLE_EQ(p.back().s_m, 103.0);
    paths.push_back(p);
  }
  ASSERT_EQ(paths[0].size(), paths[1].size());
  for (std::size_t i = 0; i < paths[0].size(); ++i) EXPECT_EQ(paths[0][i].pose.x_m, paths[1][i].pose.x_m);
}

TEST(PathSupervisor, ReplansFromTheCarWhenItStraysOrTheLeadIsBlocked) {
  Fixture f;
  f.supervisor.Step(0.0, At(0, 0), {});
  // Strayed: from the car's pose.
  f.supervisor.Step(1.5, At(10, 2.0), {});
  EXPECT_DOUBLE_EQ(f.planner.last_start.x_m, 10.0);
  EXPECT_DOUBLE_EQ(f.planner.last_start.y_m, 2.0);
  EXPECT_DOUBLE_EQ(f.supervisor.path().front().pose.y_m, 0.0);   // the fake plans along y = 0
  // A barrel 2 m ahead, inside the lead stretch: from the car's pose.
  f.planner.y = -3.0;
  const PathSupervisor::Update u = f.supervisor.Step(1.6, At(10.5, 0), {Barrel("close", 12.5, 0)});
  ASSERT_TRUE(u.path_changed) << u.message;
  EXPECT_DOUBLE_EQ(f.planner.last_start.x_m, 10.5);
  EXPECT_DOUBLE_EQ(f.supervisor.path().front().pose.y_m, -3.0);
}

TEST(PathSupervisor, ReplansWhenTheCarStraysButNotEveryTick) {
  Fixture f;
  f.supervisor.Step(0.0, At(0, 0), {});
  PathSupervisor::Update u = f.supervisor.Step(0.5, At(5, 2.0), {});
  EXPECT_FALSE(u.replanned);  // within min_replan_interval_s of the first plan
  u = f.supervisor.Step(1.2, At(6, 2.0), {});
  EXPECT_TRUE(u.replanned);
  EXPECT_EQ(u.message.rfind("replanned (strayed 2.000000 m", 0), 0u) << u.message;
  u = f.supervisor.Step(1.25, At(6.5, 0.0), {});
  EXPECT_FALSE(u.replanned);
}

TEST(PathSupervisor, KeepsTheLastPathWhileItIsClearThenGivesUp) {
  Fixture f;
  f.supervisor.Step(0.0, At(0, 0), {});
  f.planner.fail = true;
  // A barrel off the path: the replan fails but the old path is still clear.
  PathSupervisor::Update u = f.supervisor.Step(0.1, At(1, 0), {Barrel("off", 40, 6)});
  EXPECT_TRUE(u.has_path);
  EXPECT_EQ(u.message, "plan failed (new obstacle seen): no way");
  // A barrel on the path: the replan fails and the old path is blocked.
  u = f.supervisor.Step(0.2, At(2, 0), {Barrel("on", 40, 0)});
  EXPECT_FALSE(u.has_path);
  EXPECT_EQ(u.message, "plan failed (new obstacle seen): no way; the last path is blocked");
  // It retries after the interval and recovers when the planner can.
  f.planner.fail = false;
  f.planner.y = 5.0;
  u = f.supervisor.Step(0.3, At(2.5, 0), {});
  EXPECT_FALSE(u.replanned);
  u = f.supervisor.Step(1.3, At(3, 0), {});
  EXPECT_TRUE(u.has_path);
  EXPECT_EQ(u.message, "replanned (no path yet)");
}

// Imperfect perception (issue 16, item 3): noisy reports are averaged, not read as a moved obstacle
// every tick; a report that stops while the sensor should see it is forgotten after forget_after_s; an
// obstacle out of the cone is kept however long it is not reported.
TEST(PathSupervisor, AveragesNoisyReportsAndForgetsWhatTheSensorShouldSeeAndDoesNot) {
  Fixture f;
  f.supervisor.SetSensor({40.0, 2.0}, {});
  f.supervisor.Step(0.0, At(0, 0), {});
  double t = 0.05;
  // Reports 0.15 m either side of (20, 0) and one barrel at (-20, 0), behind, as it was seen once.
  PathSupervisor::Update u = f.supervisor.Step(t, At(0, 0), {Barrel("ghost", 20.15, 0), Barrel("behind", -20, 0)});
  EXPECT_EQ(u.message, "replanned (new obstacle seen)");
  const int calls = f.planner.calls;
  for (int k = 0; k < 10; ++k) {
    t += 0.05;
    u = f.supervisor.Step(t, At(0, 0), {Barrel("ghost", k % 2 == 0 ? 19.85 : 20.15, 0)});
    EXPECT_FALSE(u.replanned) << k;
  }
  EXPECT_EQ(f.planner.calls, calls);
  ASSERT_EQ(f.supervisor.known_obstacles().size(), 2u);
  // The mean of the reports stayed within moved_threshold_m of the first: what was planned with holds.
  EXPECT_EQ(f.supervisor.known_obstacles()[1].pose.x_m, 20.15);
  // The ghost is no longer reported: remembered for forget_after_s (0.5 s), then forgotten.
  const double gone = t + 0.05;
  for (; t < gone + 0.45; t += 0.05) {
    u = f.supervisor.Step(t + 0.05, At(0, 0), {});
    ASSERT_EQ(f.supervisor.known_obstacles().size(), 2u) << t;
  }
  u = f.supervisor.Step(gone + 0.55, At(0, 0), {});
  ASSERT_EQ(f.supervisor.known_obstacles().size(), 1u);
  EXPECT_EQ(f.supervisor.known_obstacles()[0].id, "behind");
  EXPECT_EQ(f.checker.obstacles().size(), 1u);
  EXPECT_EQ(u.message, "kept the path (obstacle ghost no longer seen): still clear, and no shorter one");
}

TEST(PathSupervisor, WithoutASensorNothingIsForgotten) {
  Fixture f;
  f.supervisor.Step(0.0, At(0, 0), {});
  f.supervisor.Step(0.05, At(0, 0), {Barrel("b", 20, 3)});
  for (int k = 2; k < 100; ++k) f.supervisor.Step(0.05 * k, At(0, 0), {});
  EXPECT_EQ(f.supervisor.known_obstacles().size(), 1u);
}

}  // namespace
}  // namespace autopath::control
