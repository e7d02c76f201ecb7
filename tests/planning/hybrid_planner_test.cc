// The hybrid planner (issue 5, item 1): detours through samples where the lattice is blocked, the
// paper's scenarios A and B, determinism, the time budget through a deterministic clock, unreachable
// goals, starts off the lattice, and every returned path re-checked with the collision model.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "config/scenario_loader.h"
#include "map/map_index.h"
#include "map/procedural_map.h"
#include "planning/hybrid_planner.h"
#include "planning/lattice_planner.h"
#include "test_maps.h"
#include "../support/obstacles.h"

namespace autopath::planning {
namespace {

using autopath::testing::MakeBarrel;
using autopath::testing::MakeBox;

// A clock that advances a fixed step each time it is read: budgets end after a known amount of work.
TerminationCondition::Clock StepClock(double step_s) {
  auto t = std::make_shared<double>(0.0);
  return [t, step_s] { return *t += step_s; };
}

struct World {
  World(const map::RoadMap& m, const std::vector<Obstacle>& obstacles)
      : map(m), index(map), graph(BuildLattice(map, vehicle, lattice)), checker(vehicle, {}) {
    checker.SetObstacles(obstacles);
  }

  std::unique_ptr<HybridPlanner> Planner(const HybridPlannerConfig& config, const Destination& goal) const {
    auto p = std::make_unique<HybridPlanner>(graph, index, checker, vehicle, lattice, config);
    std::string message;
    EXPECT_TRUE(p->SetDestination(goal, &message)) << message;
    return p;
  }

  // Every point clear, the whole polyline clear, drivable curvature, s adding up.
  void ExpectPathValid(const PlanResult& r) const {
    ASSERT_TRUE(r.IsSolutionUsable()) << r.message;
    ASSERT_GE(r.path.size(), 2u);
    std::vector<Pose2> poses;
    for (std::size_t i = 0; i < r.path.size(); ++i) {
      EXPECT_TRUE(checker.IsPoseFree(r.path[i].pose)) << "point " << i;
      EXPECT_GE(r.path[i].lane, 0);
      EXPECT_LE(std::abs(r.path[i].curvature_1pm), 1.0 / MinTurnRadius(vehicle, lattice) + 1e-9);
      if (i > 0) {
        const double ds = (r.path[i].pose.position() - r.path[i - 1].pose.position()).norm();
        EXPECT_LE(ds, 1.6);
        EXPECT_NEAR(r.path[i].s_m - r.path[i - 1].s_m, ds, 1e-9);
      }
      poses.push_back(r.path[i].pose);
    }
    EXPECT_TRUE(checker.IsPathFree(poses));
    EXPECT_NEAR(r.length_m, r.path.back().s_m, 1e-9);
  }

  VehicleParams vehicle;
  LatticeConfig lattice;
  map::RoadMap map;
  map::MapIndex index;
  LatticeGraph graph;
  collision::CollisionChecker checker;
};

double MaxOffset(const PlanResult& r, double centre_y) {
  double m = 0.0;
  for (const PathPoint& p : r.path) m = std::max(m, std::abs(p.pose.y_m - centre_y));
  return m;
}

// The budget of the tests that do not test it: the stop rule or the batch limit ends their plans.
const TerminationCondition kBudget{5.0};

HybridPlannerConfig Config(std::uint64_t seed = 1) {
  HybridPlannerConfig c;
  c.seed = seed;
  c.stop_rule = HybridPlannerConfig::StopRule::kFirstSolution;
  return c;
}

// One 3.5 m lane between road edges: a barrel near the left edge blocks the centreline, and the car
// fits past on the right. The lattice has no lane to change to.
TEST(HybridPlanner, BlockedLaneIsDetouredThroughSamples) {
  const World w(map::BuildProceduralMap(testing::Road(1, 80.0, {map::LineType::kRoadEdge, map::LineType::kRoadEdge})),
                {MakeBarrel(40.0, 1.75 + 1.2)});
  const Destination goal{{75.0, 1.75, 0.0}};
  LatticePlanner lattice(w.graph, w.index, w.checker, w.vehicle, w.lattice, {});
  ASSERT_TRUE(lattice.SetDestination(goal));
  EXPECT_EQ(lattice.Plan({5.0, 1.75, 0.0}, kBudget).status, PlanStatus::kNoPath);

  const PlanResult r = w.Planner(Config(), goal)->Plan({5.0, 1.75, 0.0}, kBudget);
  w.ExpectPathValid(r);
  EXPECT_GT(r.samples_added, 0);
  EXPECT_GT(r.iterations, 1);
  EXPECT_GT(MaxOffset(r, 1.75), 0.2);   // it left the centreline to pass
  // Body on the road: the rear axle never further right than the half width minus half the car.
  for (const PathPoint& p : r.path) EXPECT_GE(p.pose.y_m, 0.5 * w.vehicle.width_m - 1e-6);
}

// A solid line between two lanes: a detour into the other lane would cross it, so there is none.
TEST(HybridPlanner, SamplesDoNotCrossASolidLine) {
  const World w(map::BuildProceduralMap(testing::Road(2, 80.0, {map::LineType::kRoadEdge, map::LineType::kSolid, map::LineType::kRoadEdge})),
                {MakeBox(40.0, 1.75, 0.0, 2.0, 3.4, ObstacleKind::kBarricade, "barricade")});
  HybridPlannerConfig c = Config();
  c.max_batches = 20;
  const PlanResult r = w.Planner(c, {{75.0, 1.75, 0.0}})->Plan({5.0, 1.75, 0.0}, kBudget);
  EXPECT_EQ(r.status, PlanStatus::kNoPath) << r.message;
  EXPECT_NE(r.message.find("blocked by barricade"), std::string::npos) << r.message;   // the diagnosis
  EXPECT_GT(r.samples_added, 0);
}

// The diagnosis of a failed plan (plan_diagnosis.h): a goal behind the start on a one-way road is not
// reachable in the lane graph, obstacles aside; a start far off the road is not joined to the graph,
// and the message names the nearest lattice node.
TEST(HybridPlanner, AFailedPlanSaysWhy) {
  const World w(map::BuildProceduralMap(testing::TwoLanes(80.0)), {});
  HybridPlannerConfig c = Config();
  c.max_batches = 2;
  const PlanResult behind = w.Planner(c, {{10.0, 1.75, 0.0}})->Plan({40.0, 1.75, 0.0}, kBudget);
  EXPECT_EQ(behind.status, PlanStatus::kNoPath);
  EXPECT_NE(behind.message.find("not reachable in the lane graph from the start, obstacles aside"), std::string::npos)
      << behind.message;
  const PlanResult off = w.Planner(c, {{75.0, 1.75, 0.0}})->Plan({40.0, 40.0, 0.0}, kBudget);
  EXPECT_EQ(off.status, PlanStatus::kNoPath);
  EXPECT_NE(off.message.find("the start is not joined to the graph"), std::string::npos) << off.message;
  EXPECT_NE(off.message.find("the nearest lattice node is"), std::string::npos) << off.message;
}

// A car standing the wrong way in the opposite lane of a two-way road with a solid centre line: its
// only connections (to its direction's lane) cross the solid line, and the plan says so rather than
// "blocked" (there is no obstacle).
TEST(HybridPlanner, AStartWhoseConnectionsAreAllIllegalIsNotJoined) {
  const World w(map::BuildProceduralMap(testing::Road(2, 80.0, {map::LineType::kRoadEdge, map::LineType::kSolid, map::LineType::kRoadEdge},
                                                      {false, true})),
                {});
  HybridPlannerConfig c = Config();
  c.max_batches = 1;
  const PlanResult r = w.Planner(c, {{75.0, 1.75, 0.0}})->Plan({20.0, 4.6, 0.0}, kBudget);
  EXPECT_EQ(r.status, PlanStatus::kNoPath);
  EXPECT_NE(r.message.find("connections crosses a line the map does not let a car cross"), std::string::npos) << r.message;
  EXPECT_EQ(r.message.find("blocked"), std::string::npos) << r.message;
}

TEST(HybridPlanner, SameSeedSameResultOtherSeedOtherSamples) {
  const World w(map::BuildProceduralMap(testing::Road(1, 80.0, {map::LineType::kRoadEdge, map::LineType::kRoadEdge})),
                {MakeBarrel(40.0, 1.75 + 1.2)});
  HybridPlannerConfig c = Config(7);
  c.stop_rule = HybridPlannerConfig::StopRule::kBudget;
  c.max_batches = 6;
  const TerminationCondition endless{1e9};   // the batch limit ends it, whatever the machine's speed
  const Destination goal{{75.0, 1.75, 0.0}};
  const PlanResult a = w.Planner(c, goal)->Plan({5.0, 1.75, 0.0}, endless);
  const PlanResult b = w.Planner(c, goal)->Plan({5.0, 1.75, 0.0}, endless);
  ASSERT_TRUE(a.IsSolutionUsable()) << a.message;
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) {
    EXPECT_EQ(a.path[i].pose.x_m, b.path[i].pose.x_m);
    EXPECT_EQ(a.path[i].pose.y_m, b.path[i].pose.y_m);
  }
  ASSERT_EQ(a.improvements.size(), b.improvements.size());
  for (std::size_t i = 0; i < a.improvements.size(); ++i) EXPECT_EQ(a.improvements[i].length_m, b.improvements[i].length_m);
  EXPECT_EQ(a.samples_added, b.samples_added);
  EXPECT_EQ(a.samples_rejected, b.samples_rejected);
  c.seed = 8;
  const PlanResult other = w.Planner(c, goal)->Plan({5.0, 1.75, 0.0}, kBudget);
  EXPECT_TRUE(other.samples_added != a.samples_added || other.length_m != a.length_m);
}

// The road is closed across both lanes: no path, and the search ends at the budget of a clock that
// advances 1 ms a read (so the budget is a fixed amount of work), however many samples it drew.
TEST(HybridPlanner, UnreachableGoalEndsInNoPathAtTheBudget) {
  const World w(map::BuildProceduralMap(testing::TwoLanes(80.0)),
                {MakeBox(40.0, 3.5, 0.0, 2.0, 7.4, ObstacleKind::kBarricade, "barricade")});
  HybridPlannerConfig c = Config();
  const PlanResult r = w.Planner(c, {{75.0, 1.75, 0.0}})->Plan({5.0, 1.75, 0.0}, {0.5, StepClock(1e-3)});
  EXPECT_EQ(r.status, PlanStatus::kNoPath);
  EXPECT_NE(r.message.find("time budget of 0.5 s ran out"), std::string::npos) << r.message;
  EXPECT_TRUE(r.path.empty());
  EXPECT_GT(r.samples_added, 0);
  EXPECT_GE(r.time_s, 0.5);
  EXPECT_LE(r.time_s, 0.5 + 0.01);   // the budget is read before every queue pop and every draw
  // With the real clock too: it returns (the ctest timeout would catch a hang).
  EXPECT_EQ(w.Planner(c, {{75.0, 1.75, 0.0}})->Plan({5.0, 1.75, 0.0}, {0.2}).status, PlanStatus::kNoPath);
}

TEST(HybridPlanner, KeepsImprovingWithinTheBudgetAndReportsEachSolution) {
  const World w(map::BuildProceduralMap(testing::Road(1, 80.0, {map::LineType::kRoadEdge, map::LineType::kRoadEdge})),
                {MakeBarrel(40.0, 1.75 + 1.2)});
  HybridPlannerConfig c = Config();
  c.stop_rule = HybridPlannerConfig::StopRule::kBudget;
  const PlanResult r = w.Planner(c, {{75.0, 1.75, 0.0}})->Plan({5.0, 1.75, 0.0}, {0.08, StepClock(1e-4)});
  w.ExpectPathValid(r);
  ASSERT_FALSE(r.improvements.empty());
  for (std::size_t i = 1; i < r.improvements.size(); ++i) {
    EXPECT_LT(r.improvements[i].cost, r.improvements[i - 1].cost);
    EXPECT_GE(r.improvements[i].time_s, r.improvements[i - 1].time_s);
  }
  EXPECT_NEAR(r.improvements.back().length_m, r.length_m, 1e-9);
  EXPECT_GE(r.time_s, 0.08);
  EXPECT_LE(r.time_s, 0.08 + 0.01);
}

// A car straddling the dashed line mid lane change: the lattice planner's start connection finds no
// lane it reaches; the hybrid planner connects to either lane ahead.
TEST(HybridPlanner, StartsFromACarMidLaneChange) {
  const World w(map::BuildProceduralMap(testing::TwoLanes(80.0)), {});
  const Pose2 start{10.0, 3.3, 0.25};
  LatticePlanner lattice(w.graph, w.index, w.checker, w.vehicle, w.lattice, {});
  ASSERT_TRUE(lattice.SetDestination({{75.0, 1.75, 0.0}}));
  EXPECT_EQ(lattice.Plan(start, kBudget).status, PlanStatus::kInvalidStart);
  const PlanResult r = w.Planner(Config(), {{75.0, 1.75, 0.0}})->Plan(start, kBudget);
  w.ExpectPathValid(r);
  EXPECT_NEAR(r.path.front().pose.y_m, 3.3, 1e-9);
}

TEST(HybridPlanner, InvalidStartGoalAndConfig) {
  const World w(map::BuildProceduralMap(testing::TwoLanes(80.0)), {MakeBarrel(40.0, 1.75)});
  HybridPlanner p(w.graph, w.index, w.checker, w.vehicle, w.lattice, Config());
  EXPECT_EQ(p.Plan({5.0, 1.75, 0.0}, kBudget).status, PlanStatus::kInvalidGoal);
  std::string message;
  EXPECT_FALSE(p.SetDestination({{40.0, 1.75, 0.0}}, &message));
  EXPECT_EQ(message, "the goal pose is in collision");
  ASSERT_TRUE(p.SetDestination({{75.0, 1.75, 0.0}}));
  EXPECT_EQ(p.Plan({39.0, 1.75, 0.0}, kBudget).status, PlanStatus::kInvalidStart);
  // A budget that is not finite and positive is refused before the plan (planner.h).
  EXPECT_THROW(p.Plan({5.0, 1.75, 0.0}, {0.0}), std::invalid_argument);
  EXPECT_THROW(p.Plan({5.0, 1.75, 0.0}, {std::nan("")}), std::invalid_argument);
  std::string budget_error;
  EXPECT_FALSE(TerminationCondition{-1.0}.IsValid(&budget_error));
  EXPECT_EQ(budget_error, "Invalid configuration. TerminationCondition::budget_s = -1. Violated constraint: > 0");
  HybridPlannerConfig bad = Config();
  bad.uniform_share = 1.5;
  std::string error;
  EXPECT_FALSE(bad.IsValid(&error));
  EXPECT_EQ(error, "Invalid configuration. HybridPlannerConfig::uniform_share = 1.5. Violated constraint: in [0, 1]");
  bad = Config();
  bad.sampler.sigma_lat_m = 0.0;
  EXPECT_THROW(HybridPlanner(w.graph, w.index, w.checker, w.vehicle, w.lattice, bad), std::invalid_argument);
}

// The repair the hybrid planner uses (a batch of disabled edges, one settle; then sample nodes and
// edges one by one) gives the costs-to-go of a fresh Dijkstra on the edited graph, over random edits.
TEST(HybridPlanner, BatchRepairEqualsAFreshDijkstra) {
  const map::RoadMap map = map::BuildProceduralMap(testing::Road(3, 60.0, {map::LineType::kRoadEdge, map::LineType::kDashed,
                                                                           map::LineType::kDashed, map::LineType::kRoadEdge}));
  LatticeGraph g = BuildLattice(map, VehicleParams{}, LatticeConfig{});
  const std::vector<std::pair<int, double>> dest{{map.lanes[0].last_point(), 0.0}, {map.lanes[1].last_point(), 0.5}};
  ReverseTree tree(g);
  tree.SetDestination(dest);
  std::mt19937_64 rng(3);
  auto expect_fresh = [&] {
    ReverseTree fresh(g);
    fresh.SetDestination(dest);
    for (int v = 0; v < g.num_nodes(); ++v) ASSERT_EQ(tree.cost_to_go(v), fresh.cost_to_go(v)) << "node " << v;
  };
  for (int round = 0; round < 15; ++round) {
    std::vector<int> batch;
    std::uniform_int_distribution<int> pick_edge(0, g.num_edges() - 1), batch_size(1, 8);
    for (int k = batch_size(rng); k > 0; --k) {
      const int e = pick_edge(rng);
      if (!g.edge(e).enabled) continue;
      g.DisableEdge(e);
      batch.push_back(e);
    }
    tree.OnEdgesDisabled(batch);
    expect_fresh();
    std::uniform_int_distribution<int> pick_node(0, g.num_nodes() - 1);
    const int a = pick_node(rng), b = pick_node(rng);
    LatticeNode s = g.node(a);
    s.pose.y_m += 0.5;
    s.map_point = -1;
    const int sn = g.AddNode(s);
    tree.OnNodeAdded(sn);
    for (const auto& [from, to] : {std::pair{a, sn}, std::pair{sn, b}}) {
      LatticeEdge edge;
      edge.from = from;
      edge.to = to;
      edge.kind = EdgeKind::kSample;
      edge.cost = edge.length_m = (g.node(to).pose.position() - g.node(from).pose.position()).norm();
      tree.OnEdgeAdded(g.AddEdge(edge));
    }
    expect_fresh();
  }
}

struct PaperWorld : World {
  explicit PaperWorld(const scenario::Scenario& s) : World(map::BuildProceduralMap(*s.road), s.obstacles), scenario(s) {}
  Destination goal() const { return DestinationOf(scenario.goal); }
  scenario::Scenario scenario;
};

scenario::Scenario Load(const std::string& name) {
  return config::LoadScenario(std::string(AUTOPATH_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
}

TEST(HybridPlanner, ScenarioAFindsTheLatticePath) {
  const PaperWorld w(Load("paper_a"));
  LatticePlanner lattice(w.graph, w.index, w.checker, w.vehicle, w.lattice, {});
  ASSERT_TRUE(lattice.SetDestination(w.goal()));
  const PlanResult l = lattice.Plan(w.scenario.start, kBudget);
  ASSERT_TRUE(l.IsSolutionUsable()) << l.message;
  const PlanResult r = w.Planner(Config(), w.goal())->Plan(w.scenario.start, kBudget);
  w.ExpectPathValid(r);
  EXPECT_EQ(r.iterations, 1);
  EXPECT_EQ(r.samples_added, 0);
  EXPECT_NEAR(r.length_m, l.length_m, 1e-9);
  EXPECT_EQ(r.lane_changes, l.lane_changes);
}

// Through the 2 m gap, for every one of 20 seeds.
TEST(HybridPlanner, ScenarioBPassesTheGapForEverySeed) {
  const PaperWorld w(Load("paper_b"));
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    HybridPlannerConfig c = Config(seed);
    c.max_batches = 200;   // far more than needed; a cap on the work, not a time
    const PlanResult r = w.Planner(c, w.goal())->Plan(w.scenario.start, {60.0});
    SCOPED_TRACE("seed " + std::to_string(seed));
    w.ExpectPathValid(r);
    EXPECT_GT(r.samples_added, 0);
    bool through_gap = false;
    for (const PathPoint& p : r.path) through_gap |= std::abs(p.pose.x_m - 80.0) < 1.0 && std::abs(p.pose.y_m - 3.5) < 0.05;
    EXPECT_TRUE(through_gap);
  }
}

}  // namespace
}  // namespace autopath::planning
