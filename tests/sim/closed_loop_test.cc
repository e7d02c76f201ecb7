// Whole runs on the MuJoCo Bolt: the shipped scenarios with the shipped controller stacks reach their
// goals with no collision and within the paper's Table II limits.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include "../support/closed_loop.h"
#include "common/geometry.h"
#include "config/controller_loader.h"
#include "config/scenario_loader.h"
#include "plant/bicycle_plant.h"
#include "plant/mujoco_plant.h"
#include "sim/runner.h"
#include "sim/world.h"

namespace autopath::sim {
namespace {

const std::string kRoot = AUTOPATH_SOURCE_DIR;

// `scenario` is a name in scenarios/ or a path.
RunMetrics RunScenario(const std::string& scenario, const std::string& controller, bool mujoco) {
  const std::string file = scenario.find('/') == std::string::npos ? kRoot + "/scenarios/" + scenario + ".yaml" : scenario;
  const scenario::Scenario sc = config::LoadScenario(file);
  const control::ControllerConfig cc = config::LoadControllerConfig(kRoot + "/controllers/" + controller + ".yaml");
  const World world(sc);
  std::unique_ptr<plant::Plant> plant;
  if (mujoco) {
    plant = std::make_unique<plant::MujocoPlant>(plant::MujocoPlantConfig{}, world.scenario().obstacles);
  } else {
    plant = std::make_unique<plant::BicyclePlant>();
  }
  auto ctrl = control::MakeController(cc);
  return RunClosedLoop(world.Setup(cc, plant.get()), *plant, *ctrl).metrics;
}

void ExpectWithinTableII(const RunMetrics& m) {
  const VehicleParams v;
  EXPECT_LE(m.max_long_accel_mps2, v.max_long_accel_mps2);
  EXPECT_LE(m.max_long_jerk_mps3, v.max_long_jerk_mps3 + 1e-9);
  EXPECT_LE(m.max_lat_accel_mps2, v.max_lat_accel_mps2);
  EXPECT_LE(m.max_steering_angle_rad, v.max_steer_rad);
}

// Reached the goal with no collision, at least `min_clearance_m` from every obstacle, within Table II.
void ExpectSafeArrival(const RunMetrics& m, double min_clearance_m) {
  EXPECT_TRUE(m.success()) << m.end_reason;
  EXPECT_EQ(m.collisions, 0);
  EXPECT_GT(m.min_obstacle_distance_m, min_clearance_m);
  ExpectWithinTableII(m);
}

TEST(ClosedLoop, LaneFollowerDrivesTheDemoRoadOnMujoco) {
  const RunMetrics m = RunScenario("demo_curve", "lane_follower", true);
  EXPECT_TRUE(m.success()) << m.end_reason;
  ExpectWithinTableII(m);
}

TEST(ClosedLoop, LatticePursuitChangesLanesAroundScenarioAItemsOnMujoco) {
  const RunMetrics m = RunScenario("paper_a", "lattice_pursuit", true);
  EXPECT_TRUE(m.success()) << m.end_reason;
  EXPECT_EQ(m.collisions, 0);
  // The planning margin on the footprint, kept while tracking; the clearance is the body's, which may
  // sway body_sway_m past the footprint (0.293 m measured).
  EXPECT_GT(m.min_obstacle_distance_m, 0.3 - VehicleParams{}.body_sway_m);
  ExpectWithinTableII(m);
}

TEST(ClosedLoop, LatticePursuitOnTheBicyclePlant) {
  const RunMetrics m = RunScenario("paper_a", "lattice_pursuit", false);
  EXPECT_TRUE(m.success()) << m.end_reason;
  ExpectWithinTableII(m);
}

TEST(ClosedLoop, LatticeCorridorMpcStackDrivesScenarioAOnMujoco) {
  // The lattice planner, the corridor and the SCP corridor MPC (k = 4) on the MuJoCo Bolt.
  ExpectSafeArrival(RunScenario("paper_a", "lattice", true), 0.2);
}

TEST(ClosedLoop, AutopathStackDrivesScenarioAOnMujoco) {
  ExpectSafeArrival(RunScenario("paper_a", "autopath", true), 0.2);
}

TEST(ClosedLoop, AutopathStackThreadsScenarioBsGapOnMujoco) {
  // The hybrid planner finds the 2 m passage the lattice cannot; the corridor MPC, constraining the
  // car's whole rectangle, drives it with MuJoCo's contacts counted as collisions (2.0 m for a 1.77 m
  // car: at most 0.115 m a side).
  ExpectSafeArrival(RunScenario("paper_b", "autopath", true), 0.0);
}

TEST(ClosedLoop, AutopathStackLaunchesWhereWarmStartsFail) {
  // From standstill on a perturbed root scenario: the car must get going (it sat still for 40 s when a
  // failed warm solve was left to the next tick).
  const RunMetrics m = RunScenario(kRoot + "/tests/sim/data/scp_root_10.yaml", "autopath", false);
  EXPECT_GT(m.distance_travelled_m, 30.0) << m.end_reason;
  EXPECT_EQ(m.collisions, 0);
  ExpectWithinTableII(m);
}

TEST(ClosedLoop, AutopathStackParksInTheInCarCoursesSlot3OnMujoco) {
  // Section V's course: past the four barrels, round the curve and nose-in into the one free slot
  // (slot 3) between the parked cars of slots 2 and 4 (issue 16, item 0), the corridor bounded there
  // by the slot lines and the park band. MuJoCo's contacts with the parked cars' bodies count.
  const scenario::Scenario sc = config::LoadScenario(kRoot + "/scenarios/in_car_course.yaml");
  const World world(sc);
  // The five parked cars are the world's obstacles after the four barrels.
  ASSERT_EQ(world.scenario().obstacles.size(), sc.obstacles.size() + 5);
  EXPECT_EQ(world.scenario().obstacles.back().id, "parking_slot_5");
  const RunResult run = testing::RunOnMujoco(sc, "autopath");
  const RunMetrics& m = run.metrics;
  EXPECT_TRUE(m.success()) << m.end_reason;
  EXPECT_EQ(m.collisions, 0);
  EXPECT_EQ(m.contact_clearance_disagreements, 0);
  ExpectWithinTableII(m);
  EXPECT_LE(m.max_steering_rate_radps, VehicleParams{}.max_steer_rate_radps);
  // Where the goal is judged, the car is parked in slot 3 (inside its lines, within 5 degrees), its
  // rear axle in no other slot, and it kept clear of the parked cars all the way in (0.45 m measured;
  // the lot is past x = 100 m, the barrels before it).
  ASSERT_FALSE(run.log.empty());
  const Pose2 end = run.log.back().measurement.pose;
  const std::vector<map::ParkingSlot>& slots = world.map().parking_lots.at(0).slots;
  EXPECT_TRUE(map::ParkedIn(slots[3], VehicleParams{}, end));
  for (int k = 0; k < static_cast<int>(slots.size()); ++k) EXPECT_EQ(map::InSlot(slots[k], end.position()), k == 3) << k;
  double lot_clearance = std::numeric_limits<double>::infinity();
  for (const TickRecord& r : run.log) {
    if (r.measurement.pose.x_m > 100.0) lot_clearance = std::min(lot_clearance, r.clearance_m);
  }
  EXPECT_GT(lot_clearance, 0.3);
}

TEST(ClosedLoop, LatticePursuitStopsInFrontOfScenarioBsBlockedRoad) {
  // No lattice path passes the 2 m gap: the stack must stop before the obstructions, not hit them.
  const RunMetrics m = RunScenario("paper_b", "lattice_pursuit", true);
  EXPECT_FALSE(m.reached_goal);
  EXPECT_EQ(m.collisions, 0);
  EXPECT_EQ(m.end_reason.rfind("stopped: controller failed:", 0), 0u) << m.end_reason;
  ExpectWithinTableII(m);
}

TEST(ClosedLoop, AutopathStackStandsStillBeforeAGapNarrowerThanTheCarOnMujoco) {
  // Issue 12's first case: a 1.57 m passage for a 1.77 m car. The planner finds no path; the
  // minimum-risk stop follows the lane it had and stands still a margin before the parked car, within
  // the comfort limits, touching nothing.
  const RunMetrics m = RunScenario("narrow_gap", "autopath", true);
  const RunSetup setup;
  EXPECT_FALSE(m.reached_goal);
  EXPECT_EQ(m.collisions, 0);
  EXPECT_EQ(m.end_reason.rfind("stopped: controller failed:", 0), 0u) << m.end_reason;
  EXPECT_EQ(m.emergency_stops, 0);
  ASSERT_TRUE(m.stop_margin_m.has_value());
  EXPECT_GE(*m.stop_margin_m, setup.stop.margin_m);
  EXPECT_GT(m.min_obstacle_distance_m, setup.stop.margin_m);
  EXPECT_LE(m.max_long_accel_mps2, setup.stop.comfort.decel_mps2);
}

}  // namespace
}  // namespace autopath::sim
