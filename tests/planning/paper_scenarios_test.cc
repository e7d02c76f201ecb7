// The paper's scenarios A and B (section IV-B, Table I) from the shipped scenario files: the lattice
// finds a path of about the paper's 188.9 m in A and none in B.
#include <gtest/gtest.h>

#include "config/scenario_loader.h"
#include "map/map_index.h"
#include "map/procedural_map.h"
#include "planning/lattice_planner.h"

namespace autopath::planning {
namespace {

PlanResult PlanScenario(const std::string& name) {
  const scenario::Scenario s = config::LoadScenario(std::string(AUTOPATH_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
  const map::RoadMap map = map::BuildProceduralMap(*s.road);
  const map::MapIndex index(map);
  const VehicleParams vehicle;
  const LatticeConfig lattice;
  const LatticeGraph graph = BuildLattice(map, vehicle, lattice);
  collision::CollisionChecker checker(vehicle, {});
  checker.SetObstacles(s.obstacles);
  LatticePlanner planner(graph, index, checker, vehicle, lattice, {});
  std::string message;
  EXPECT_TRUE(planner.SetDestination(DestinationOf(s.goal), &message)) << message;
  PlanResult r = planner.Plan(s.start, {1.0});
  for (const PathPoint& p : r.path) EXPECT_TRUE(checker.IsPoseFree(p.pose));
  return r;
}

TEST(PaperScenarios, ScenarioAHasALatticePathOfAboutThePapersLength) {
  const PlanResult r = PlanScenario("paper_a");
  ASSERT_EQ(r.status, PlanStatus::kFound) << r.message;
  EXPECT_EQ(r.lane_changes, 2);
  // 188 m along the lane plus two 3.5 m lane changes; the paper's Table I has 188.9 m.
  EXPECT_GT(r.length_m, 188.0);
  EXPECT_LT(r.length_m, 189.5);
}

TEST(PaperScenarios, ScenarioBHasNoLatticePath) {
  const PlanResult r = PlanScenario("paper_b");
  EXPECT_EQ(r.status, PlanStatus::kNoPath) << r.message;
  EXPECT_GT(r.edges_in_collision, 0);
}

}  // namespace
}  // namespace autopath::planning
