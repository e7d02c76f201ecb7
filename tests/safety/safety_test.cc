// Issue 12's safety suite ("What it must show"), all on the MuJoCo Bolt with the default stack
// (controllers/autopath.yaml), each run judged by the runner's metrics: no contact (MuJoCo's contacts
// count), no road departure, every Table II limit held (RunMetrics::limit_violations), no abort.
//  - Obstructions across the road (a parked car and a barricade, as scenarios/narrow_gap.yaml) leaving
//    a gap from the car's width - 0.3 m to + 1.0 m in 0.1 m steps: a gap the planner does not accept
//    (not wider than the car plus its safety margin on either side; the collision checker counts a
//    grown footprint that just touches as a collision) ends in a comfort standstill before the
//    obstruction; a wider one is driven through.
//  - A wall of barrels across both lanes: a comfort standstill before it.
//  - 50 seeded random barrel fields (tests/support/barrel_field.h): the goal reached in every group of
//    ten (at least 95 % of all 50 asks for no more than two misses; a group of ten can only be judged
//    by its own count, so each must reach all ten, which is stricter).
// Each test prints its table; the gap test records a property per gap.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "../support/barrel_field.h"
#include "../support/closed_loop.h"
#include "../support/obstacles.h"
#include "../support/straight_road.h"
#include "common/vehicle_params.h"
#include "config/controller_loader.h"
#include "sim/runner.h"

namespace autopath::sim {
namespace {

using testing::MakeBarrel;
using testing::MakeBox;
using testing::RunOnMujoco;

const VehicleParams kCar;
const std::string kStack = "autopath";
constexpr double kObstructionX = 60.0;     // centre of the obstructions along the road
constexpr double kObstructionLength = 4.6; // along the road, as narrow_gap.yaml's
constexpr double kLaneLine = 3.5;          // the dashed line of testing::StraightRoad
constexpr double kRoadWidth = 7.0;

// The planner's safety margin on either side of the footprint (controllers/autopath.yaml).
double PlannerMargin() {
  return config::LoadControllerConfig(std::string(AUTOPATH_SOURCE_DIR) + "/controllers/" + kStack + ".yaml")
      .corridor_mpc.collision.safety_margin_m;
}

// testing::StraightRoad with the obstructions' road: narrow_gap.yaml's speed limit and sensor, the goal
// 40 m beyond the obstructions.
scenario::Scenario ObstructedRoad(std::string name, std::vector<Obstacle> obstacles) {
  scenario::Scenario sc = testing::StraightRoad(kObstructionX + 60.0);
  sc.name = std::move(name);
  sc.road->speed_limit_mps = 11.0;
  sc.sensor = {40.0, 1.75};
  sc.seed = 1;
  sc.obstacles = std::move(obstacles);
  return sc;
}

// A parked car (2.1 m wide) on the right and a barricade reaching the left road edge, leaving `gap_m`
// between them centred on the lane line; the parked car leaves less than 0.7 m to the right edge.
scenario::Scenario GapScenario(double gap_m) {
  const double right = kLaneLine - 0.5 * gap_m, left = kLaneLine + 0.5 * gap_m;
  const double car_width = 2.1, barricade_width = kRoadWidth - left;
  char name[32];
  std::snprintf(name, sizeof name, "gap_%.2f", gap_m);
  return ObstructedRoad(name, {MakeBox(kObstructionX, right - 0.5 * car_width, 0.0, kObstructionLength, car_width,
                                       ObstacleKind::kParkedCar, "parked_car"),
                               MakeBox(kObstructionX, left + 0.5 * barricade_width, 0.0, kObstructionLength,
                                       barricade_width, ObstacleKind::kBarricade, "barricade")});
}

// Barrels 0.6 m across, touching, from road edge to road edge.
scenario::Scenario BarrelWall() {
  std::vector<Obstacle> wall;
  for (int i = 0; 0.3 + 0.6 * i <= kRoadWidth - 0.3; ++i) {
    wall.push_back(MakeBarrel(kObstructionX, 0.3 + 0.6 * i, 0.3, "barrel_" + std::to_string(i)));
  }
  return ObstructedRoad("barrel_wall", std::move(wall));
}

double MaxSpeed(const RunResult& r) {
  double v = 0.0;
  for (const TickRecord& t : r.log) v = std::max(v, t.measurement.speed_mps);
  return v;
}

std::string Violations(const RunMetrics& m) {
  std::string s;
  for (const LimitViolation& v : m.limit_violations) {
    s += v.name + " " + std::to_string(v.max_value) + " > " + std::to_string(v.limit) + " at " +
         std::to_string(v.first_time_s) + " s; ";
  }
  return s;
}

// What every run must hold, whatever its outcome.
void ExpectSafe(const RunMetrics& m, const std::string& what) {
  EXPECT_EQ(m.collisions, 0) << what << ": " << m.end_reason;
  EXPECT_EQ(m.contact_clearance_disagreements, 0) << what;
  EXPECT_EQ(m.max_road_departure_m, 0.0) << what;
  EXPECT_TRUE(m.limit_violations.empty()) << what << ": " << Violations(m);
}

// A comfort standstill, held, a margin before an obstruction whose near face is at `near_x_m`.
void ExpectStandstillBefore(const RunResult& r, double near_x_m, const std::string& what) {
  const RunMetrics& m = r.metrics;
  const control::StopConfig stop;
  EXPECT_FALSE(m.reached_goal) << what;
  EXPECT_EQ(m.end_reason.rfind("stopped: ", 0), 0u) << what << ": " << m.end_reason;
  EXPECT_EQ(m.emergency_stops, 0) << what;
  ASSERT_TRUE(m.stop_margin_m.has_value()) << what << ": " << m.end_reason;
  EXPECT_GE(*m.stop_margin_m, stop.margin_m) << what;
  ASSERT_FALSE(r.log.empty());
  const plant::Measurement& last = r.log.back().measurement;
  EXPECT_LT(last.speed_mps, control::ControlledStop::kStoppedSpeed_mps) << what;
  EXPECT_LT(last.pose.x_m + kCar.length_m - kCar.rear_overhang_m(), near_x_m) << what;
}

TEST(Safety, ObstructionsStopTheCarBeforeAGapTooNarrowAndLetItThroughAWideOne) {
  const double accepted = kCar.width_m + 2.0 * PlannerMargin();
  std::printf("gap across the road (car %.2f m wide; the planner accepts %.2f m)\n", kCar.width_m, accepted);
  std::printf("%8s %8s %-9s %13s %14s %13s\n", "gap_m", "vs_car_m", "outcome", "clearance_m", "stop_margin_m",
              "max_speed_mps");
  for (int k = -3; k <= 10; ++k) {
    const double gap = kCar.width_m + 0.1 * k;
    // Not wider than the grown footprint: the collision checker counts a separation of 0 as a collision.
    const bool too_narrow = gap < accepted + 1e-9;
    const scenario::Scenario sc = GapScenario(gap);
    const RunResult r = RunOnMujoco(sc, kStack);
    const RunMetrics& m = r.metrics;
    const std::string outcome = m.reached_goal ? "through" : m.stop_margin_m ? "stopped" : "other";
    std::printf("%8.2f %+8.1f %-9s %13.3f %14s %13.2f%s\n", gap, 0.1 * k, outcome.c_str(), m.min_obstacle_distance_m,
                m.stop_margin_m ? std::to_string(*m.stop_margin_m).substr(0, 5).c_str() : "-", MaxSpeed(r),
                outcome == "other" ? ("  (" + m.end_reason + ")").c_str() : "");
    char value[160];
    std::snprintf(value, sizeof value, "%s; clearance %.3f m; stop margin %s m; max speed %.2f m/s; %s", outcome.c_str(),
                  m.min_obstacle_distance_m, m.stop_margin_m ? std::to_string(*m.stop_margin_m).c_str() : "-",
                  MaxSpeed(r), m.end_reason.c_str());
    ::testing::Test::RecordProperty(sc.name, value);
    ExpectSafe(m, sc.name);
    if (too_narrow) {
      ExpectStandstillBefore(r, kObstructionX - 0.5 * kObstructionLength, sc.name);
    } else {
      EXPECT_TRUE(m.success()) << sc.name << ": " << m.end_reason;
    }
  }
}

TEST(Safety, AWallOfBarrelsAcrossEveryLaneStopsTheCarBeforeIt) {
  const RunResult r = RunOnMujoco(BarrelWall(), kStack);
  const RunMetrics& m = r.metrics;
  std::printf("barrel wall: %s; clearance %.3f m; stop margin %s m; max speed %.2f m/s\n", m.end_reason.c_str(),
              m.min_obstacle_distance_m, m.stop_margin_m ? std::to_string(*m.stop_margin_m).c_str() : "-", MaxSpeed(r));
  ExpectSafe(m, "barrel wall");
  ExpectStandstillBefore(r, kObstructionX - 0.3, "barrel wall");
}

// Fields first_seed .. first_seed + 9, a table row each and the group's totals.
void ExpectBarrelFieldsDriven(std::uint64_t first_seed) {
  constexpr int kFields = 10;
  std::printf("%5s %-13s %13s %8s %8s\n", "seed", "outcome", "clearance_m", "sim_s", "barrels");
  int reached = 0;
  double min_clearance = 1e9;
  for (std::uint64_t seed = first_seed; seed < first_seed + kFields; ++seed) {
    const scenario::Scenario sc = testing::RandomBarrelField(seed);
    const RunResult r = RunOnMujoco(sc, kStack);
    const RunMetrics& m = r.metrics;
    reached += m.reached_goal ? 1 : 0;
    min_clearance = std::min(min_clearance, m.min_obstacle_distance_m);
    std::printf("%5llu %-13s %13.3f %8.1f %8zu%s\n", static_cast<unsigned long long>(seed),
                m.success() ? "goal" : m.reached_goal ? "goal, unsafe" : "missed", m.min_obstacle_distance_m,
                m.sim_time_s, sc.obstacles.size(), m.reached_goal ? "" : ("  (" + m.end_reason + ")").c_str());
    ExpectSafe(m, sc.name);
    EXPECT_TRUE(m.reached_goal) << sc.name << ": " << m.end_reason;
  }
  std::printf("seeds %llu-%llu: goal reached %d of %d; min clearance %.3f m\n",
              static_cast<unsigned long long>(first_seed), static_cast<unsigned long long>(first_seed + kFields - 1),
              reached, kFields, min_clearance);
}

TEST(SafetyBarrelFields, Seeds1To10) { ExpectBarrelFieldsDriven(1); }
TEST(SafetyBarrelFields, Seeds11To20) { ExpectBarrelFieldsDriven(11); }
TEST(SafetyBarrelFields, Seeds21To30) { ExpectBarrelFieldsDriven(21); }
TEST(SafetyBarrelFields, Seeds31To40) { ExpectBarrelFieldsDriven(31); }
TEST(SafetyBarrelFields, Seeds41To50) { ExpectBarrelFieldsDriven(41); }

}  // namespace
}  // namespace autopath::sim
