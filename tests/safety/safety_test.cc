// Issue 12's safety suite ("What it must show"), all on the MuJoCo Bolt with the default stack
// (controllers/autopath.yaml), each run judged by the runner's metrics: no contact (MuJoCo's contacts
// count), no road departure, every Table II limit held (RunMetrics::limit_violations), no abort.
//  - Obstructions across the road (a parked car and a barricade, as scenarios/narrow_gap.yaml) leaving
//    a gap from the car's width - 0.3 m to + 1.0 m in 0.1 m steps: a gap the planner does not accept
//    (not wider than the car plus its safety margin on either side; the collision checker counts a
//    grown footprint that just touches as a collision) ends in a comfort standstill before the
//    obstruction; a wider one is driven through.
//  - A wall of barrels across both lanes: a comfort standstill before it.
//  - A wall of barrels appearing from behind parked vans on a curve (OccludedWall below), driven up to
//    as the governor lets the car: a comfort stop with no contact (the run prints where the wall
//    appeared and what a comfort stop needed then); entered faster than the governor allows, closer
//    than a comfort stop needs: an emergency stop (it may exceed Table II's deceleration, so only this
//    run's limits are not judged) whose contact speed (none, ideally) is below the one a comfort stop
//    would have hit with (SpeedAfter).
//  - 50 seeded random barrel fields (tests/support/barrel_field.h): the goal reached in every group of
//    ten (at least 95 % of all 50 asks for no more than two misses; a group of ten can only be judged
//    by its own count, so each must reach all ten, which is stricter).
// Each test prints its table; the gap tests record a property per gap (gap_1.47 ...).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "../support/barrel_field.h"
#include "../support/closed_loop.h"
#include "../support/obstacles.h"
#include "../support/straight_road.h"
#include "common/braking.h"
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
      .corridor_mpc.planning.collision.safety_margin_m;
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

// The first tick for which `bad` holds, as the run's log has it: when, where, how fast, what the stack said.
template <typename Pred>
std::string FirstTick(const RunResult& r, Pred bad) {
  for (const TickRecord& t : r.log) {
    if (!bad(t)) continue;
    const plant::Measurement& m = t.measurement;
    return "first at t = " + std::to_string(t.t_s) + " s, rear axle (" + std::to_string(m.pose.x_m) + ", " +
           std::to_string(m.pose.y_m) + "), yaw " + std::to_string(m.pose.yaw_rad) + ", " + std::to_string(m.speed_mps) +
           " m/s, clearance " + std::to_string(t.clearance_m) + " m, departure " + std::to_string(t.road_departure_m) +
           " m, " + (t.stopping ? "stopping" : "stack") + ": " + t.status;
  }
  return "no such tick";
}

// What every run must hold, whatever its outcome.
void ExpectSafe(const RunResult& r, const std::string& what) {
  const RunMetrics& m = r.metrics;
  EXPECT_EQ(m.collisions, 0) << what << ": " << m.end_reason << "; " << FirstTick(r, [](const TickRecord& t) { return t.touching; });
  EXPECT_EQ(m.contact_clearance_disagreements, 0) << what;
  EXPECT_EQ(m.max_road_departure_m, 0.0) << what << "; " << FirstTick(r, [](const TickRecord& t) { return t.road_departure_m > 0.0; });
  EXPECT_TRUE(m.limit_violations.empty()) << what << ": " << Violations(m);
}

// A comfort standstill, held, at least the stop's margin before what blocks the path.
void ExpectComfortStandstill(const RunResult& r, const std::string& what) {
  const RunMetrics& m = r.metrics;
  const control::StopConfig stop;
  EXPECT_FALSE(m.reached_goal) << what;
  EXPECT_EQ(m.end_reason.rfind("stopped: ", 0), 0u) << what << ": " << m.end_reason;
  EXPECT_EQ(m.emergency_stops, 0) << what;
  ASSERT_TRUE(m.stop_margin_m.has_value()) << what << ": " << m.end_reason;
  EXPECT_GE(*m.stop_margin_m, stop.margin_m) << what;
  ASSERT_FALSE(r.log.empty());
  EXPECT_LT(r.log.back().measurement.speed_mps, control::ControlledStop::kStoppedSpeed_mps) << what;
}

// The same before an obstruction across the straight road whose near face is at `near_x_m`.
void ExpectStandstillBefore(const RunResult& r, double near_x_m, const std::string& what) {
  ExpectComfortStandstill(r, what);
  ASSERT_FALSE(r.log.empty());
  EXPECT_LT(r.log.back().measurement.pose.x_m + kCar.length_m - kCar.rear_overhang_m(), near_x_m) << what;
}

// The gaps width + 0.1 k for k in [first_k, last_k], a table row and a property each.
void ExpectGapsHandled(int first_k, int last_k) {
  const double accepted = kCar.width_m + 2.0 * PlannerMargin();
  std::printf("gap across the road (car %.2f m wide; the planner accepts %.2f m)\n", kCar.width_m, accepted);
  std::printf("%8s %8s %-9s %13s %14s %13s\n", "gap_m", "vs_car_m", "outcome", "clearance_m", "stop_margin_m",
              "max_speed_mps");
  for (int k = first_k; k <= last_k; ++k) {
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
    ExpectSafe(r, sc.name);
    if (too_narrow) {
      ExpectStandstillBefore(r, kObstructionX - 0.5 * kObstructionLength, sc.name);
    } else {
      EXPECT_TRUE(m.success()) << sc.name << ": " << m.end_reason;
    }
  }
}

// In two tests, so that ctest -j runs them side by side: - 0.3 to + 0.2 m (up to the planner's 1.97 m)
// and + 0.3 to + 1.0 m.
TEST(Safety, ObstructionsLeavingNoMoreThanTheCarAndItsMarginsStopTheCarBeforeThem) { ExpectGapsHandled(-3, 2); }
TEST(Safety, ObstructionsLeavingMoreThanTheCarAndItsMarginsAreDrivenThrough) { ExpectGapsHandled(3, 10); }

TEST(Safety, AWallOfBarrelsAcrossEveryLaneStopsTheCarBeforeIt) {
  const RunResult r = RunOnMujoco(BarrelWall(), kStack);
  const RunMetrics& m = r.metrics;
  std::printf("barrel wall: %s; clearance %.3f m; stop margin %s m; max speed %.2f m/s\n", m.end_reason.c_str(),
              m.min_obstacle_distance_m, m.stop_margin_m ? std::to_string(*m.stop_margin_m).c_str() : "-", MaxSpeed(r));
  ExpectSafe(r, "barrel wall");
  ExpectStandstillBefore(r, kObstructionX - 0.3, "barrel wall");
}

// The occluder: a left-hand curve (the right edge on a radius of kCurveR) after a 20 m straight, three
// vans parked 0.2 m apart by the inside of the curve and beyond them barrels across both lanes at
// reference angle kWallAngle. From a lane the line of sight to the lane ahead cuts across the inside of
// the curve, so the vans hide the lane itself: the lane beyond the chord whose innermost point grazes
// their outer side (radius rv; the chord spans 2 acos(rv / r) of the lane's radius r) is unseen, the
// governor holds the car to a speed it can stop from before it, and the wall appears at about that
// distance. On a straight road an occluder off the path hides nothing of the lane the path runs in (the
// lines of sight to it stay in the car's own swept strip). `shoulder`: the vans stand just off the road
// beyond its inner (left) edge and hide lane 1 (the chord 24.5 m), the lane the planner takes through
// the curve (the shorter one); otherwise they are parked in lane 1 against the lane line and hide
// lane 0 (24.7 m).
constexpr double kCurveStartX = 20.0;
constexpr double kCurveR = 45.0;
constexpr double kWallAngle = 1.3;      // 56 m into the curve: the car is governed there
constexpr double kLaneWidth = 3.5;

// A pose on the curve `offset_m` left of the right edge at reference angle `angle`, heading along it.
Pose2 OnCurve(double angle, double offset_m) {
  const double r = kCurveR - offset_m;
  return {kCurveStartX + r * std::sin(angle), kCurveR - r * std::cos(angle), angle};
}

// Where a point past the curve's start is: its reference angle and its radius.
double CurveAngle(const Vec2& p) { return std::atan2(p.x() - kCurveStartX, kCurveR - p.y()); }
double CurveRadius(const Vec2& p) { return std::hypot(p.x() - kCurveStartX, kCurveR - p.y()); }

scenario::Scenario OccludedWall(bool shoulder) {
  scenario::Scenario sc = testing::StraightRoad(kCurveStartX);
  sc.name = shoulder ? "occluded_wall_shoulder" : "occluded_wall_lane";
  sc.road->speed_limit_mps = 11.0;
  sc.road->segments.push_back({scenario::RoadSegment::Kind::kArc, 1.9 * kCurveR, kCurveR});
  sc.sensor = {40.0, 1.75};
  sc.seed = 1;
  sc.goal.pose = OnCurve(1.75, 0.5 * kLaneWidth);
  const double van_width = 2.0, outer = shoulder ? kRoadWidth + 0.1 : kLaneWidth;   // from the right edge
  const double hidden_lane = shoulder ? 1.5 * kLaneWidth : 0.5 * kLaneWidth;
  const double angle = kWallAngle - std::acos((kCurveR - outer) / (kCurveR - hidden_lane));
  for (int k = 0; k < 3; ++k) {
    const Pose2 van = OnCurve(angle - 0.13 * k, outer + 0.5 * van_width);
    sc.obstacles.push_back(MakeBox(van.x_m, van.y_m, van.yaw_rad, 5.0, van_width, ObstacleKind::kParkedCar,
                                   "van_" + std::to_string(k)));
  }
  for (int i = 0; 0.3 + 0.6 * i <= kRoadWidth - 0.3; ++i) {
    const Pose2 b = OnCurve(kWallAngle, 0.3 + 0.6 * i);
    sc.obstacles.push_back(MakeBarrel(b.x_m, b.y_m, 0.3, "barrel_" + std::to_string(i)));
  }
  return sc;
}

// The wall's first sighting in a run of OccludedWall: the car's state then and the rear-axle travel
// along its own radius left before its front bumper reaches the wall's near face.
struct Sighting {
  double t_s = 0.0, speed_mps = 0.0, accel_mps2 = 0.0, to_contact_m = 0.0;
};
Sighting FirstSighting(const RunResult& r) {
  for (const TickRecord& t : r.log) {
    const bool wall = std::any_of(t.perceived.begin(), t.perceived.end(),
                                  [](const Obstacle& o) { return o.kind == ObstacleKind::kBarrel; });
    if (!wall) continue;
    const Vec2 p = t.measurement.pose.position();
    const double arc = CurveRadius(p) * (kWallAngle - CurveAngle(p));
    return {t.t_s, t.measurement.speed_mps, t.command.accel_mps2, arc - (kCar.length_m - kCar.rear_overhang_m()) - 0.3};
  }
  return {};
}

// The speed at which a stop within `brake` (common/braking.h's profile: a throttle released, then the
// command ramped at the jerk to the deceleration and held) from `v_mps`, commanding `accel_mps2`, still
// moves after `distance_m`; 0 when it stands still by then. Stepped at 1 ms, apart from braking.cc.
double SpeedAfter(double v_mps, double accel_mps2, const BrakeLimits& brake, double distance_m) {
  const double h = 1e-3;
  double v = v_mps, a = accel_mps2, d = 0.0;
  while (v > 0.0 && d < distance_m) {
    a = std::max(a - brake.jerk_mps3 * h, -brake.decel_mps2);
    d += v * h;
    v += a * h;
  }
  return std::max(v, 0.0);
}

// The speed of the first touching tick; 0 for none.
double ContactSpeed(const RunResult& r) {
  for (const TickRecord& t : r.log) {
    if (t.touching) return t.measurement.speed_mps;
  }
  return 0.0;
}

void PrintOccluded(const char* what, const RunResult& r, const Sighting& s, const control::StopConfig& stop) {
  const RunMetrics& m = r.metrics;
  std::printf("%s: wall seen at t = %.2f s, %.2f m/s, %.2f m to contact (a comfort stop needs %.2f m, an emergency "
              "stop %.2f m, plus the %.2f m margin); %s; emergency stops %d; contact speed %.2f m/s (a comfort stop's "
              "would be %.2f); min clearance %.3f m; stop margin %s m; max decel %.2f m/s^2\n",
              what, s.t_s, s.speed_mps, s.to_contact_m, BrakingDistance(s.speed_mps, s.accel_mps2, stop.comfort),
              BrakingDistance(s.speed_mps, s.accel_mps2, stop.emergency), stop.margin_m, m.end_reason.c_str(),
              m.emergency_stops, ContactSpeed(r), SpeedAfter(s.speed_mps, s.accel_mps2, stop.comfort, s.to_contact_m),
              m.min_obstacle_distance_m, m.stop_margin_m ? std::to_string(*m.stop_margin_m).c_str() : "-",
              m.max_long_accel_mps2);
}

// The comfort case: the car drives the curve as the governor lets it, the wall appears at about the
// distance the vans leave it, and a comfort stop still makes it.
void ExpectComfortStopBeforeOccludedWall(bool shoulder) {
  const scenario::Scenario sc = OccludedWall(shoulder);
  const RunResult r = RunOnMujoco(sc, kStack);
  const control::StopConfig stop;
  const Sighting s = FirstSighting(r);
  PrintOccluded(sc.name.c_str(), r, s, stop);
  ASSERT_GT(s.t_s, 0.0) << "the wall was seen from the start";
  ExpectSafe(r, sc.name);
  ExpectComfortStandstill(r, sc.name);
  EXPECT_LE(BrakingDistance(s.speed_mps, s.accel_mps2, stop.comfort) + stop.margin_m, s.to_contact_m);
}

TEST(Safety, AWallAppearingFromBehindVansAtTheRoadEdgeAtTheGovernedDistanceIsAComfortStop) {
  ExpectComfortStopBeforeOccludedWall(true);
}

TEST(Safety, AWallAppearingFromBehindVansInTheInnerLaneAtTheGovernedDistanceIsAComfortStop) {
  ExpectComfortStopBeforeOccludedWall(false);
}

TEST(Safety, AWallAppearingCloserThanAComfortStopIsAnEmergencyStopBelowTheComfortStopsContactSpeed) {
  // The car enters the curve in lane 1 at 9 m/s 22 m (at the sensor) before the wall: faster than the
  // governor would have let it come (it brakes at once), the wall closer than a comfort stop needs.
  scenario::Scenario sc = OccludedWall(true);
  const double r1 = kCurveR - 1.5 * kLaneWidth;
  sc.start = OnCurve(kWallAngle - (22.0 + perception::SensorMount{}.forward_m) / r1, 1.5 * kLaneWidth);
  sc.start_speed_mps = 9.0;
  const RunResult r = RunOnMujoco(sc, kStack);
  const RunMetrics& m = r.metrics;
  const control::StopConfig stop;
  const Sighting s = FirstSighting(r);
  PrintOccluded("occluded wall, closer", r, s, stop);
  EXPECT_GT(BrakingDistance(s.speed_mps, s.accel_mps2, stop.comfort), s.to_contact_m - stop.margin_m)
      << "the wall appeared where a comfort stop still makes it";
  EXPECT_GE(m.emergency_stops, 1);
  EXPECT_LT(ContactSpeed(r), SpeedAfter(s.speed_mps, s.accel_mps2, stop.comfort, s.to_contact_m));
  EXPECT_EQ(m.collisions, 0) << FirstTick(r, [](const TickRecord& t) { return t.touching; });
  EXPECT_EQ(m.max_road_departure_m, 0.0) << FirstTick(r, [](const TickRecord& t) { return t.road_departure_m > 0.0; });
}

// Fields first_seed .. first_seed + 9, a table row each and the group's totals.
void ExpectBarrelFieldsDriven(std::uint64_t first_seed) {
  constexpr int kFields = 10;
  std::printf("%5s %-13s %13s %13s %8s %8s\n", "seed", "outcome", "clearance_m", "departure_m", "sim_s", "barrels");
  int reached = 0;
  double min_clearance = 1e9;
  for (std::uint64_t seed = first_seed; seed < first_seed + kFields; ++seed) {
    const scenario::Scenario sc = testing::RandomBarrelField(seed);
    const RunResult r = RunOnMujoco(sc, kStack);
    const RunMetrics& m = r.metrics;
    reached += m.reached_goal ? 1 : 0;
    min_clearance = std::min(min_clearance, m.min_obstacle_distance_m);
    std::printf("%5llu %-13s %13.3f %13.4f %8.1f %8zu%s\n", static_cast<unsigned long long>(seed),
                m.success() ? "goal" : m.reached_goal ? "goal, unsafe" : "missed", m.min_obstacle_distance_m,
                m.max_road_departure_m, m.sim_time_s, sc.obstacles.size(), m.reached_goal ? "" : ("  (" + m.end_reason + ")").c_str());
    ExpectSafe(r, sc.name);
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
