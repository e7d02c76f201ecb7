// Parking (issue 6, the in-car course of section V): the turn-in curve, the park edges into the free
// slots of a parking lot, and the planners' route from the lane into slot 3 of
// scenarios/in_car_course.yaml.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "../support/obstacles.h"
#include "config/scenario_loader.h"
#include "map/map_index.h"
#include "map/procedural_map.h"
#include "planning/drivable_curve.h"
#include "planning/hybrid_planner.h"
#include "planning/lattice_builder.h"
#include "planning/lattice_planner.h"

namespace autopath::planning {
namespace {

scenario::Scenario Course() {
  return config::LoadScenario(std::string(AUTOPATH_SOURCE_DIR) + "/scenarios/in_car_course.yaml");
}

std::vector<int> ParkEdges(const LatticeGraph& g) {
  std::vector<int> out;
  for (int e = 0; e < g.num_edges(); ++e) {
    if (g.edge(e).kind == EdgeKind::kPark) out.push_back(e);
  }
  return out;
}

TEST(TurnInCurve, EndsAtTheTargetWithinTheCurvatureAndTurnsSmoothly) {
  const Pose2 from{0.0, 5.25, 0.0};
  const Pose2 to{7.0, -1.37, -M_PI_2};
  const double radius = FullLockRadius(VehicleParams{});
  const std::optional<TurnIn> t = TurnInCurve(from, to, radius, 0.1, 3.0, 0.5, 1.0);
  ASSERT_TRUE(t.has_value());
  const DrivableCurve& c = t->curve;
  EXPECT_GE(t->lead_m, 0.0);
  EXPECT_LE(t->lead_m, 3.0);
  EXPECT_GE(t->straight_m, 0.5);
  EXPECT_DOUBLE_EQ(c.max_abs_curvature_1pm, 1.0 / radius);
  ASSERT_EQ(c.poses.size(), c.curvature_1pm.size());
  EXPECT_DOUBLE_EQ(c.poses.back().x_m, to.x_m);
  EXPECT_DOUBLE_EQ(c.poses.back().y_m, to.y_m);
  double length = 0.0;
  for (std::size_t i = 1; i < c.poses.size(); ++i) {
    const double ds = (c.poses[i].position() - c.poses[i - 1].position()).norm();
    length += ds;
    EXPECT_LE(ds, 1.0 + 1e-9);
    EXPECT_LE(std::abs(c.curvature_1pm[i]), 1.0 / radius + 1e-12);
    // Each pose's heading turns from the last by at most the curvature limit times the step (the arc
    // is at most 0.5 % longer than its chord here).
    EXPECT_LE(std::abs(WrapAngle(c.poses[i].yaw_rad - c.poses[i - 1].yaw_rad)), 1.005 * ds / radius);
    // The poses' headings follow their own chord (the integration is consistent with the yaw).
    const Vec2 chord = (c.poses[i].position() - c.poses[i - 1].position()).normalized();
    const double mid = c.poses[i - 1].yaw_rad + 0.5 * WrapAngle(c.poses[i].yaw_rad - c.poses[i - 1].yaw_rad);
    EXPECT_NEAR(std::atan2(chord.y(), chord.x()), WrapAngle(mid), 0.02);
  }
  EXPECT_NEAR(length, c.length_m, 0.002 * c.length_m);   // chords against arc length
  // The last straight runs along the target's heading.
  const Vec2 last = c.poses.back().position() - c.poses[c.poses.size() - 2].position();
  EXPECT_NEAR(std::atan2(last.y(), last.x()), to.yaw_rad, 1e-9);
}

TEST(TurnInCurve, RefusesTargetsItCannotReach) {
  const double radius = FullLockRadius(VehicleParams{});
  // From the near lane's centre the slot is 3.1 m across: a quarter turn of 4.67 m does not fit.
  EXPECT_FALSE(TurnInCurve({0.0, 1.75, 0.0}, {7.0, -1.37, -M_PI_2}, radius, 0.0, 100.0, 0.5, 1.0).has_value());
  // Too far ahead for the lead allowed.
  EXPECT_FALSE(TurnInCurve({-10.0, 5.25, 0.0}, {7.0, -1.37, -M_PI_2}, radius, 0.1, 3.0, 0.5, 1.0).has_value());
  // Behind the start (the lead would be negative), and no turn at all.
  EXPECT_FALSE(TurnInCurve({9.0, 5.25, 0.0}, {7.0, -1.37, -M_PI_2}, radius, 0.1, 3.0, 0.5, 1.0).has_value());
  EXPECT_FALSE(TurnInCurve({0.0, 0.0, 0.0}, {20.0, 0.0, 0.0}, radius, 0.1, 3.0, 0.5, 1.0).has_value());
}

TEST(ParkEdges, LeadIntoTheFreeSlotOnlyAndHoldTheSteeringLimit) {
  const scenario::Scenario s = Course();
  const map::RoadMap map = map::BuildProceduralMap(*s.road);
  const VehicleParams vehicle;
  const LatticeConfig config;
  const LatticeGraph g = BuildLattice(map, vehicle, config);
  // One park node, after the map points: slot 3's parked pose, the scenario's goal.
  ASSERT_EQ(g.num_nodes(), static_cast<int>(map.points.size()) + 1);
  const LatticeNode& slot = g.node(g.num_nodes() - 1);
  EXPECT_EQ(slot.parking_lot, 0);
  EXPECT_EQ(slot.parking_slot, 3);
  EXPECT_NEAR(slot.pose.x_m, s.goal.pose.x_m, 0.01);
  EXPECT_NEAR(slot.pose.y_m, s.goal.pose.y_m, 0.01);
  EXPECT_NEAR(slot.pose.yaw_rad, s.goal.pose.yaw_rad, 1e-4);
  EXPECT_TRUE(g.out_edges(g.num_nodes() - 1).empty());

  const std::vector<int> park = ParkEdges(g);
  // One per park radius, all from the far lane (lane 1): from the near lane no turn fits.
  ASSERT_EQ(park.size(), config.park_radius_margins.size());
  const double full_lock = FullLockRadius(vehicle);
  for (int e : park) {
    const LatticeEdge& edge = g.edge(e);
    EXPECT_EQ(edge.to, g.num_nodes() - 1);
    EXPECT_EQ(g.node(edge.from).lane, 1);
    ASSERT_EQ(edge.poses.size(), edge.lanes.size());
    for (double k : edge.curvature_1pm) EXPECT_LE(std::abs(k), 1.0 / full_lock + 1e-12);
    EXPECT_EQ(edge.lanes.front(), 1);
    EXPECT_EQ(edge.lanes.back(), -1);   // in the slot
    EXPECT_DOUBLE_EQ(edge.cost, edge.length_m);
  }

  // Free slot 2 instead of 3: the park node and edges move there.
  scenario::RoadSpec other = *s.road;
  other.parking->occupied_slots = {0, 1, 3, 4, 5};
  const map::RoadMap other_map = map::BuildProceduralMap(other);
  const LatticeGraph og = BuildLattice(other_map, vehicle, config);
  ASSERT_EQ(og.num_nodes(), static_cast<int>(other_map.points.size()) + 1);
  EXPECT_EQ(og.node(og.num_nodes() - 1).parking_slot, 2);
  EXPECT_EQ(ParkEdges(og).size(), config.park_radius_margins.size());
  // All slots occupied: no park node, no park edge.
  other.parking->occupied_slots = {0, 1, 2, 3, 4, 5};
  const map::RoadMap full = map::BuildProceduralMap(other);
  const LatticeGraph fg = BuildLattice(full, vehicle, config);
  EXPECT_EQ(fg.num_nodes(), static_cast<int>(full.points.size()));
  EXPECT_TRUE(ParkEdges(fg).empty());
  // A solid lane line keeps the far lane from crossing the near one into the lot.
  other.parking->occupied_slots = {0, 1, 2, 4, 5};
  other.lines = {map::LineType::kRoadEdge, map::LineType::kSolid, map::LineType::kRoadEdge};
  EXPECT_TRUE(ParkEdges(BuildLattice(map::BuildProceduralMap(other), vehicle, config)).empty());
}

// The closest any park edge of `config` into the course's slot 3 comes to the parked cars of slots 2
// and 4, with its poses interpolated every 0.1 m or less, the footprint exact.
double ClosestToParkedCars(const map::RoadMap& map, const LatticeConfig& config) {
  const VehicleParams vehicle;
  collision::CollisionConfig exact;
  exact.safety_margin_m = 0.0;
  collision::CollisionChecker cars(vehicle, exact);
  cars.SetObstacles(map::ParkedCars(map));
  const LatticeGraph g = BuildLattice(map, vehicle, config);
  double closest = std::numeric_limits<double>::infinity();
  const std::vector<int> park = ParkEdges(g);
  EXPECT_FALSE(park.empty());
  for (int e : park) {
    const std::vector<Pose2>& poses = g.edge(e).poses;
    for (std::size_t i = 1; i < poses.size(); ++i) {
      const int n = static_cast<int>(std::ceil((poses[i].position() - poses[i - 1].position()).norm() / 0.1));
      for (int k = 0; k <= n; ++k) {
        const double f = static_cast<double>(k) / n;
        const Vec2 p = (1.0 - f) * poses[i - 1].position() + f * poses[i].position();
        const double yaw = poses[i - 1].yaw_rad + f * WrapAngle(poses[i].yaw_rad - poses[i - 1].yaw_rad);
        closest = std::min(closest, cars.Distance({p.x(), p.y(), yaw}).distance_m);
      }
    }
  }
  return closest;
}

// Issue 16, item 0: the park edges pass between the parked cars of slots 2 and 4. A plain quarter turn
// that ends centred in the slot grazes the car ahead with its outer front corner; the swing away from
// the lot first and the parked pose 0.15 m towards the car passed (LatticeConfig::park_swing_m,
// park_offset_m) each give room, together 0.2 m, and the body still parks inside the lines.
TEST(ParkEdges, PassBetweenTheParkedCarsEitherSide) {
  const scenario::Scenario s = Course();
  const map::RoadMap map = map::BuildProceduralMap(*s.road);
  ASSERT_EQ(map::ParkedCars(map).size(), 5u);
  const LatticeConfig config;
  EXPECT_GT(ClosestToParkedCars(map, config), 0.18);
  LatticeConfig plain;
  plain.park_offset_m = 0.0;
  plain.park_swing_m = 0.0;
  EXPECT_LT(ClosestToParkedCars(map, plain), 0.0);
  LatticeConfig swing_only = plain;
  swing_only.park_swing_m = config.park_swing_m;
  EXPECT_GT(ClosestToParkedCars(map, swing_only), 0.03);
  EXPECT_LT(ClosestToParkedCars(map, swing_only), ClosestToParkedCars(map, config));

  const LatticeGraph g = BuildLattice(map, VehicleParams{}, config);
  const map::ParkingSlot& slot = map.parking_lots[0].slots[3];
  const Pose2& parked = g.node(g.num_nodes() - 1).pose;
  EXPECT_TRUE(map::ParkedIn(slot, VehicleParams{}, parked));
  // 0.15 m back along the road from the slot's centre line (towards slot 2, the slot passed).
  const Vec2 across = parked.position() - map::ParkedPose(slot, VehicleParams{}).position();
  EXPECT_NEAR(across.norm(), config.park_offset_m, 1e-9);
  EXPECT_LT((parked.position() - map.parking_lots[0].slots[2].pose.position()).norm(),
            (map::ParkedPose(slot, VehicleParams{}).position() - map.parking_lots[0].slots[2].pose.position()).norm());
}

TEST(ParkEdges, ConfigRangesAreChecked) {
  LatticeConfig c;
  std::string error;
  c.park_radius_margins = {0.9};
  EXPECT_FALSE(c.IsValid(&error));
  EXPECT_NE(error.find("park_radius_margins"), std::string::npos) << error;
  c = {};
  c.park_transition_share = 0.6;
  EXPECT_FALSE(c.IsValid(&error));
  EXPECT_NE(error.find("park_transition_share"), std::string::npos) << error;
  c = {};
  c.park_min_straight_m = 0.0;
  EXPECT_FALSE(c.IsValid(&error));
  EXPECT_NE(error.find("park_min_straight_m"), std::string::npos) << error;
  c = {};
  c.park_offset_m = -0.1;
  EXPECT_FALSE(c.IsValid(&error));
  EXPECT_NE(error.find("park_offset_m"), std::string::npos) << error;
  c = {};
  c.park_swing_m = -0.1;
  EXPECT_FALSE(c.IsValid(&error));
  EXPECT_NE(error.find("park_swing_m"), std::string::npos) << error;
  c = {};
  c.park_swing_length_m = 0.5;
  EXPECT_FALSE(c.IsValid(&error));
  EXPECT_NE(error.find("park_swing_length_m"), std::string::npos) << error;
}

// The course's map and lattice with a planner's collaborators.
struct CourseSetup {
  scenario::Scenario s = Course();
  map::RoadMap map = map::BuildProceduralMap(*s.road);
  map::MapIndex index{map};
  VehicleParams vehicle;
  LatticeConfig lattice;
  LatticeGraph graph = BuildLattice(map, vehicle, lattice);
  collision::CollisionChecker checker{vehicle, {}};
};

TEST(ParkPlanning, TheLatticeParksInSlot3FromTheLaneBeforeTheLot) {
  CourseSetup c;
  LatticePlanner planner(c.graph, c.index, c.checker, c.vehicle, c.lattice, {});
  std::string message;
  ASSERT_TRUE(planner.SetDestination(DestinationOf(c.s.goal), &message)) << message;
  ASSERT_EQ(planner.destination_nodes().size(), 1u);
  EXPECT_EQ(planner.destination_nodes().front().first, c.graph.num_nodes() - 1);
  // The reverse tree reaches the slot from the near lane (through a lane change) and the far lane.
  EXPECT_LT(planner.reverse_tree().cost_to_go(c.map.lanes[0].first_point), ReverseTree::kInfinity);
  EXPECT_LT(planner.reverse_tree().cost_to_go(c.map.lanes[1].first_point), ReverseTree::kInfinity);

  const Pose2 start = c.map.point(0, 95).pose;   // on the near lane, about 30 m before the slot
  const PlanResult r = planner.Plan(start, {1.0});
  ASSERT_EQ(r.status, PlanStatus::kFound) << r.message;
  EXPECT_EQ(r.lane_changes, 1);
  const Pose2& end = r.path.back().pose;
  EXPECT_NEAR(end.x_m, c.s.goal.pose.x_m, 0.01);
  EXPECT_NEAR(end.y_m, c.s.goal.pose.y_m, 0.01);
  EXPECT_NEAR(WrapAngle(end.yaw_rad - c.graph.node(c.graph.num_nodes() - 1).pose.yaw_rad), 0.0, 1e-12);
  for (const PathPoint& p : r.path) {
    EXPECT_LE(std::abs(p.curvature_1pm), 1.0 / FullLockRadius(c.vehicle) + 1e-12);
  }

  // Park edges are checked for collision as every edge: a barrel at the slot's mouth blocks them.
  const Vec2 mouth = c.map.parking_lots[0].slots[3].pose.Transform(-2.0, 0.0);
  c.checker.SetObstacles({autopath::testing::MakeBarrel(mouth.x(), mouth.y())});
  const PlanResult blocked = planner.Plan(start, {1.0});
  EXPECT_EQ(blocked.status, PlanStatus::kNoPath) << blocked.message;
  EXPECT_GE(blocked.edges_in_collision, 1);
}

// Issue 16, item 0: with the plain turn-in (no swing, centred) the parked car of slot 4 blocks both park
// edges. Each planner says so; and where the stack's stop leaves the car, part way along a park edge
// (past every node a plan can join), the diagnosis is still the blocked way in, not "not reachable in
// the lane graph" (which it said before: the edge the car stands on was not counted).
TEST(ParkPlanning, ParkEdgesBlockedByAParkedCarSayWhichCar) {
  CourseSetup c;
  c.lattice.park_offset_m = 0.0;
  c.lattice.park_swing_m = 0.0;
  c.graph = BuildLattice(c.map, c.vehicle, c.lattice);
  c.checker.SetObstacles(map::ParkedCars(c.map));
  const std::vector<int> park = ParkEdges(c.graph);
  ASSERT_FALSE(park.empty());
  const LatticeEdge& edge = c.graph.edge(park.front());
  const Pose2 on_edge = edge.poses[2];   // 2 m along the edge, before the blocked part, as the stack's stop
  ASSERT_TRUE(c.checker.IsPoseFree(on_edge));
  const Pose2 start = c.map.point(0, 95).pose;
  const std::string blocked = "blocked by parking_slot_4 (";

  LatticePlanner lattice(c.graph, c.index, c.checker, c.vehicle, c.lattice, {});
  ASSERT_TRUE(lattice.SetDestination(DestinationOf(c.s.goal)));
  const PlanResult r = lattice.Plan(start, {1.0});
  EXPECT_EQ(r.status, PlanStatus::kNoPath);
  EXPECT_EQ(r.message.rfind("no collision-free path on the lattice: " + blocked, 0), 0u) << r.message;
  const PlanResult stopped = lattice.Plan(on_edge, {1.0});
  EXPECT_EQ(stopped.status, PlanStatus::kNoPath);
  EXPECT_EQ(stopped.message, "no collision-free path on the lattice: the start lies part way along a lattice edge into the "
                             "destination, which a plan cannot join part way; the way in was blocked by edges found in "
                             "collision by earlier plans");

  HybridPlannerConfig config;
  config.max_batches = 4;
  config.seed = c.s.seed;
  HybridPlanner hybrid(c.graph, c.index, c.checker, c.vehicle, c.lattice, config);
  ASSERT_TRUE(hybrid.SetDestination(DestinationOf(c.s.goal)));
  const PlanResult h = hybrid.Plan(start, {5.0});
  EXPECT_EQ(h.status, PlanStatus::kNoPath);
  EXPECT_NE(h.message.find("(" + blocked), std::string::npos) << h.message;
  const PlanResult h_stopped = hybrid.Plan(on_edge, {5.0});
  EXPECT_EQ(h_stopped.status, PlanStatus::kNoPath);
  EXPECT_NE(h_stopped.message.find("the start lies part way along a lattice edge into the destination"), std::string::npos)
      << h_stopped.message;
  EXPECT_EQ(h_stopped.message.find("not reachable"), std::string::npos) << h_stopped.message;
}

TEST(ParkPlanning, BadParkingGoalsSayWhy) {
  CourseSetup c;
  LatticePlanner planner(c.graph, c.index, c.checker, c.vehicle, c.lattice, {});
  auto why = [&](Destination d) {
    std::string message;
    EXPECT_FALSE(planner.SetDestination(d, &message));
    EXPECT_EQ(planner.Plan(c.s.start, {1.0}).status, PlanStatus::kInvalidGoal);
    return message;
  };
  Destination d = DestinationOf(c.s.goal);
  d.parking_slot = 6;
  EXPECT_EQ(why(d), "parking slot 6 is out of range: the parking lot has 6 slots");
  d.parking_slot = -1;
  EXPECT_EQ(why(d), "parking slot -1 is out of range: the parking lot has 6 slots");
  d.parking_slot = 2;
  EXPECT_EQ(why(d), "parking slot 2 is occupied");
  d = DestinationOf(c.s.goal);
  d.pose.x_m += 3.0;
  EXPECT_EQ(why(d).rfind("parking slot 3's parked pose (", 0), 0u);
  // A map without a parking lot.
  const map::RoadMap bare = map::BuildProceduralMap([&] {
    scenario::RoadSpec r = *c.s.road;
    r.parking.reset();
    return r;
  }());
  const map::MapIndex bare_index(bare);
  const LatticeGraph bare_graph = BuildLattice(bare, c.vehicle, c.lattice);
  LatticePlanner bare_planner(bare_graph, bare_index, c.checker, c.vehicle, c.lattice, {});
  std::string message;
  EXPECT_FALSE(bare_planner.SetDestination(DestinationOf(c.s.goal), &message));
  EXPECT_EQ(message, "parking slot 3: the map has no parking lot");
}

// The whole course with its four barrels known from the start: the lattice alone fails between the
// barrels (the paper's baseline), the hybrid planner's samples pass them and it parks in slot 3.
TEST(ParkPlanning, TheHybridPlannerDrivesTheCourseWhereTheLatticeFails) {
  CourseSetup c;
  c.checker.SetObstacles(c.s.obstacles);
  LatticePlanner lattice(c.graph, c.index, c.checker, c.vehicle, c.lattice, {});
  ASSERT_TRUE(lattice.SetDestination(DestinationOf(c.s.goal)));
  const PlanResult baseline = lattice.Plan(c.s.start, {1.0});
  EXPECT_EQ(baseline.status, PlanStatus::kNoPath) << baseline.message;

  HybridPlannerConfig config;
  config.stop_rule = HybridPlannerConfig::StopRule::kFirstSolution;
  config.max_batches = 40;
  config.seed = c.s.seed;
  HybridPlanner hybrid(c.graph, c.index, c.checker, c.vehicle, c.lattice, config);
  std::string message;
  ASSERT_TRUE(hybrid.SetDestination(DestinationOf(c.s.goal), &message)) << message;
  const PlanResult r = hybrid.Plan(c.s.start, {30.0});
  ASSERT_EQ(r.status, PlanStatus::kFound) << r.message;
  EXPECT_GT(r.samples_added, 0);
  EXPECT_NEAR(r.path.back().pose.x_m, c.s.goal.pose.x_m, 0.01);
  EXPECT_NEAR(r.path.back().pose.y_m, c.s.goal.pose.y_m, 0.01);
  std::vector<Pose2> poses;
  for (const PathPoint& p : r.path) poses.push_back(p.pose);
  EXPECT_TRUE(c.checker.IsPathFree(poses));
}

}  // namespace
}  // namespace autopath::planning
