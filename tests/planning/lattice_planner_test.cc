#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "map/lanelet2_loader.h"
#include "map/map_index.h"
#include "planning/lattice_planner.h"
#include "../support/obstacles.h"
#include "test_maps.h"

namespace autopath::planning {
namespace {

Obstacle Barrel(double x, double y) { return autopath::testing::MakeBarrel(x, y); }

// A map, its index, lattice and collision checker, and a planner on them.
struct World {
  explicit World(const map::RoadMap& m, const std::vector<Obstacle>& obstacles = {}, LatticePlannerConfig planner_config = {})
      : map(m), index(map), graph(BuildLattice(map, vehicle, lattice)), checker(MakeChecker(vehicle, obstacles)),
        planner(graph, index, checker, vehicle, lattice, planner_config) {}

  static collision::CollisionChecker MakeChecker(const VehicleParams& v, const std::vector<Obstacle>& obstacles) {
    collision::CollisionChecker c(v, {});
    c.SetObstacles(obstacles);
    return c;
  }

  // Every path point is clear, consecutive points are close, and s adds up.
  // On procedural roads every curvature is one the Bolt can drive; a Lanelet2 map's own lanes may turn
  // tighter at junctions.
  void ExpectPathValid(const PlanResult& r, bool check_curvature = true) const {
    ASSERT_TRUE(r.IsSolutionUsable()) << r.message;
    ASSERT_GE(r.path.size(), 2u);
    for (std::size_t i = 0; i < r.path.size(); ++i) {
      EXPECT_TRUE(checker.IsPoseFree(r.path[i].pose)) << "point " << i;
      EXPECT_GE(r.path[i].lane, 0);
      if (check_curvature) {
        EXPECT_LE(std::abs(r.path[i].curvature_1pm), 1.0 / MinTurnRadius(vehicle, lattice) + 1e-9);
      }
      if (i > 0) {
        const double ds = (r.path[i].pose.position() - r.path[i - 1].pose.position()).norm();
        EXPECT_LE(ds, 1.6);
        EXPECT_NEAR(r.path[i].s_m - r.path[i - 1].s_m, ds, 1e-9);
      }
    }
    std::vector<Pose2> poses;
    for (const PathPoint& p : r.path) poses.push_back(p.pose);
    EXPECT_TRUE(checker.IsPathFree(poses));
    EXPECT_NEAR(r.length_m, r.path.back().s_m, 1e-9);
  }

  VehicleParams vehicle;
  LatticeConfig lattice;
  map::RoadMap map;
  map::MapIndex index;
  LatticeGraph graph;
  collision::CollisionChecker checker;
  LatticePlanner planner;
};

TEST(LatticePlanner, FreeRoadGoesStraightDownTheLane) {
  World w(map::BuildProceduralMap(testing::TwoLanes(120.0)));
  ASSERT_TRUE(w.planner.SetDestination({{100.0, 1.75, 0.0}}));
  const PlanResult r = w.planner.Plan({10.0, 1.75, 0.0}, {1.0});
  w.ExpectPathValid(r);
  EXPECT_NEAR(r.length_m, 90.0, 1e-9);
  EXPECT_EQ(r.lane_changes, 0);
  EXPECT_EQ(r.edges_in_collision, 0);
  // The exact heuristic leads straight there: no node is settled twice and none off the path (the start
  // connects to points up to 12 m ahead, so the path may skip the first few).
  EXPECT_LE(r.expansions, 91);
  EXPECT_GE(r.expansions, 91 - 13);
  EXPECT_GT(r.collision_checks, 0);
  for (const PathPoint& p : r.path) EXPECT_EQ(p.lane, 0);
  EXPECT_NEAR(r.path.back().pose.x_m, 100.0, 1e-9);
}

TEST(LatticePlanner, StartOffTheCentrelineJoinsTheLaneAhead) {
  World w(map::BuildProceduralMap(testing::TwoLanes(120.0)));
  ASSERT_TRUE(w.planner.SetDestination({{100.0, 1.75, 0.0}}));
  const PlanResult r = w.planner.Plan({10.3, 2.2, 0.05}, {1.0});
  w.ExpectPathValid(r);
  EXPECT_NEAR(r.path.front().pose.x_m, 10.3, 1e-9);
  EXPECT_NEAR(r.path.front().pose.y_m, 2.2, 1e-9);
  EXPECT_NEAR(r.length_m, 89.7, 0.05);
}

TEST(LatticePlanner, BlockedLaneIsPassedByChangingLanes) {
  World w(map::BuildProceduralMap(testing::TwoLanes(200.0)), {Barrel(60.0, 1.75), Barrel(67.0, 1.75)});
  ASSERT_TRUE(w.planner.SetDestination({{150.0, 1.75, 0.0}}));
  const PlanResult r = w.planner.Plan({10.0, 1.75, 0.0}, {1.0});
  w.ExpectPathValid(r);
  EXPECT_EQ(r.lane_changes, 2);
  EXPECT_GT(r.edges_in_collision, 0);
  // With the rear axle beside a barrel the body covers it lengthwise, so the car must be at least
  // 0.3 + 0.885 + 0.1 m to its left.
  int beside = 0;
  for (const PathPoint& p : r.path) {
    if (std::abs(p.pose.x_m - 60.0) < 0.5 || std::abs(p.pose.x_m - 67.0) < 0.5) {
      EXPECT_GT(p.pose.y_m, 1.75 + 1.285);
      ++beside;
    }
  }
  EXPECT_GE(beside, 2);
  EXPECT_EQ(r.path.back().lane, 0);
  // Two 30 m changes of 3.5 m: 140 m + 2 * (0.6 * 3.5^2 / 30) to first order.
  EXPECT_NEAR(r.length_m, 140.0 + 2 * 0.6 * 3.5 * 3.5 / 30.0, 0.02);
  EXPECT_NEAR(r.cost, r.length_m + 2 * w.lattice.lane_change_penalty_m, 0.01);
}

TEST(LatticePlanner, BothLanesBlockedIsNoPath) {
  Obstacle barricade;
  barricade.id = "barricade";
  barricade.kind = ObstacleKind::kBarricade;
  barricade.pose = {60.0, 3.5, 0.0};
  barricade.length_m = 0.5;
  barricade.width_m = 7.0;   // across the whole road
  World w(map::BuildProceduralMap(testing::TwoLanes(200.0)), {barricade});
  ASSERT_TRUE(w.planner.SetDestination({{150.0, 1.75, 0.0}}));
  const PlanResult r = w.planner.Plan({10.0, 1.75, 0.0}, {1.0});
  EXPECT_EQ(r.status, PlanStatus::kNoPath) << r.message;
  EXPECT_TRUE(r.path.empty());
  EXPECT_GT(r.edges_in_collision, 0);
  EXPECT_STREQ(ToString(r.status), "no_path");
  EXPECT_NE(r.message.find("no collision-free path on the lattice: blocked by barricade"), std::string::npos) << r.message;
}

TEST(LatticePlanner, SolidLineKeepsTheCarBehindTheBarrel) {
  World w(map::BuildProceduralMap(
              testing::Road(2, 200.0, {map::LineType::kRoadEdge, map::LineType::kSolid, map::LineType::kRoadEdge})),
          {Barrel(60.0, 1.75)});
  ASSERT_TRUE(w.planner.SetDestination({{150.0, 1.75, 0.0}}));
  const PlanResult r = w.planner.Plan({10.0, 1.75, 0.0}, {1.0});
  EXPECT_EQ(r.status, PlanStatus::kNoPath);
  EXPECT_NE(r.message.find("blocked by barrel"), std::string::npos) << r.message;
  // A goal behind the start: not reachable in the lane graph, whatever the obstacles.
  ASSERT_TRUE(w.planner.SetDestination({{5.0, 1.75, 0.0}}));
  const PlanResult behind = w.planner.Plan({10.0, 1.75, 0.0}, {1.0});
  EXPECT_EQ(behind.status, PlanStatus::kNoPath);
  EXPECT_NE(behind.message.find("not reachable in the lane graph"), std::string::npos) << behind.message;
}

TEST(LatticePlanner, InvalidStartAndGoal) {
  World w(map::BuildProceduralMap(testing::TwoLanes(120.0)), {Barrel(30.0, 1.75)});
  std::string message;
  EXPECT_FALSE(w.planner.SetDestination({{60.0, 30.0, 0.0}}, &message));   // far off the road
  EXPECT_NE(message.find("no map point"), std::string::npos);
  EXPECT_EQ(w.planner.Plan({10.0, 1.75, 0.0}, {1.0}).status, PlanStatus::kInvalidGoal);
  EXPECT_FALSE(w.planner.SetDestination({{100.0, 1.75, M_PI}}));   // against the lane
  EXPECT_FALSE(w.planner.SetDestination({{28.0, 1.75, 0.0}}));     // in the barrel
  ASSERT_TRUE(w.planner.SetDestination({{100.0, 1.75, 0.0}}));
  const PlanResult off = w.planner.Plan({10.0, 30.0, 0.0}, {1.0});   // off the road
  EXPECT_EQ(off.status, PlanStatus::kInvalidStart);
  EXPECT_NE(off.message.find("the nearest lattice node is"), std::string::npos) << off.message;
  EXPECT_EQ(w.planner.Plan({29.0, 1.75, 0.0}, {1.0}).status, PlanStatus::kInvalidStart);   // in the barrel
  EXPECT_EQ(w.planner.Plan({10.0, 1.75, M_PI}, {1.0}).status, PlanStatus::kInvalidStart);  // facing backwards
}

TEST(LatticePlanner, TimeBudgetEndsInTimeout) {
  World w(map::BuildProceduralMap(testing::TwoLanes(120.0)));
  ASSERT_TRUE(w.planner.SetDestination({{100.0, 1.75, 0.0}}));
  const PlanResult r = w.planner.Plan({10.0, 1.75, 0.0}, {1e-9});
  EXPECT_EQ(r.status, PlanStatus::kTimeout);
  EXPECT_TRUE(r.path.empty());
}

TEST(LatticePlanner, TreeIsReusedAndPlansAreDeterministic) {
  World w(map::BuildProceduralMap(testing::TwoLanes(200.0)), {Barrel(60.0, 1.75)});
  ASSERT_TRUE(w.planner.SetDestination({{150.0, 1.75, 0.0}}));
  const PlanResult a = w.planner.Plan({10.0, 1.75, 0.0}, {1.0});
  const PlanResult b = w.planner.Plan({10.0, 1.75, 0.0}, {1.0});
  const PlanResult c = w.planner.Plan({20.0, 5.25, 0.0}, {1.0});   // another start, same tree
  ASSERT_TRUE(a.IsSolutionUsable());
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) {
    EXPECT_EQ(a.path[i].pose.x_m, b.path[i].pose.x_m);
    EXPECT_EQ(a.path[i].pose.y_m, b.path[i].pose.y_m);
  }
  EXPECT_EQ(a.expansions, b.expansions);
  w.ExpectPathValid(c);
  EXPECT_EQ(c.lane_changes, 1);
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(LatticePlanner, PlansAcrossKarlsruheBetweenLaneletsFarApartByRoad) {
  const std::string path = std::string(AUTOPATH_SHARED_DIR) + "/maps/lanelet2_mapping_example.osm";
  World w(map::LoadLanelet2Map(ReadFile(path), path, {49.0, 8.4, 1.0}));
  // Goal: the middle of the first car lanelet (in file order) that some other car lanelet reaches by
  // 300 to 600 m of road; start: the middle of the first such lanelet. Chosen from the map, so the test
  // is deterministic and needs no hand-picked ids.
  int goal_lane = -1, start_lane = -1;
  Pose2 goal;
  for (int gi = 0; gi < static_cast<int>(w.map.lanes.size()) && start_lane < 0; ++gi) {
    const map::Lane& gl = w.map.lanes[gi];
    if (!gl.car_allowed || gl.num_points < 6) continue;
    goal = w.map.point(gi, gl.num_points / 2).pose;
    if (!w.planner.SetDestination({goal})) continue;
    for (int i = 0; i < static_cast<int>(w.map.lanes.size()) && start_lane < 0; ++i) {
      const map::Lane& l = w.map.lanes[i];
      const double c = w.planner.reverse_tree().cost_to_go(l.first_point + l.num_points / 2);
      if (l.car_allowed && c > 300.0 && c < 600.0 && l.num_points > 6) {
        start_lane = i;
        goal_lane = gi;
      }
    }
  }
  ASSERT_GE(start_lane, 0) << "no two lanelets 300-600 m apart by road";
  const map::Lane& gl = w.map.lanes[goal_lane];
  const map::Lane& sl = w.map.lanes[start_lane];
  const Pose2 start = w.map.point(start_lane, sl.num_points / 2).pose;
  const PlanResult r = w.planner.Plan(start, {1.0});
  w.ExpectPathValid(r, false);
  RecordProperty("start", sl.source_id);
  RecordProperty("goal", gl.source_id);
  RecordProperty("length_m", std::to_string(r.length_m));
  RecordProperty("expansions", std::to_string(r.expansions));
  RecordProperty("lane_changes", std::to_string(r.lane_changes));
  RecordProperty("plan_ms", std::to_string(1e3 * r.time_s));
  EXPECT_GE(r.length_m, 300.0) << sl.source_id << " -> " << gl.source_id;
  EXPECT_NEAR(r.cost, w.planner.reverse_tree().cost_to_go(sl.first_point + sl.num_points / 2), 1e-6);
  EXPECT_NEAR(r.path.back().pose.x_m, goal.x_m, 1e-9);
  EXPECT_NEAR(r.path.back().pose.y_m, goal.y_m, 1e-9);
  // The road distance is longer than the straight line between the lanelets.
  EXPECT_GT(r.length_m, (goal.position() - start.position()).norm());
}

}  // namespace
}  // namespace autopath::planning
