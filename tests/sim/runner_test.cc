#include "sim/runner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

#include "../support/kinematic_plant.h"
#include "../support/obstacles.h"
#include "../support/straight_road.h"
#include "control/lane_follower.h"
#include "plant/mujoco_plant.h"
#include "sim/world.h"

namespace autopath::sim {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

using testing::StraightRoad;

// A lane follower whose status is scripted: kFailed from the first tick it perceives an obstacle on
// (when `fail_on_sight`), or from `fail_from_s` until `fail_until_s` (the stack's last path is reported
// either way, as a stack that lost its plan reports the one it had).
class ScriptedController final : public control::Controller {
 public:
  ScriptedController(bool fail_on_sight, double fail_from_s = 1e9, double fail_until_s = 1e9)
      : follower_({}, 0.05), fail_on_sight_(fail_on_sight), fail_from_s_(fail_from_s), fail_until_s_(fail_until_s) {}

 private:
  void DoReset(const control::ControllerContext& context) override {
    follower_.Reset(context);
    seen_ = false;
  }
  control::TickOutput DoTick(const control::TickInput& input) override {
    control::TickOutput out = follower_.Tick(input);
    seen_ = seen_ || (fail_on_sight_ && !input.perceived.empty());
    if (seen_ || (input.t_s >= fail_from_s_ && input.t_s < fail_until_s_)) {
      out.status = {control::ControllerStatus::Code::kFailed, "scripted failure"};
    }
    return out;
  }
  std::string DoName() const override { return "scripted"; }

  control::LaneFollower follower_;
  bool fail_on_sight_;
  double fail_from_s_, fail_until_s_;
  bool seen_ = false;
};

struct Fixture {
  explicit Fixture(scenario::Scenario s) : world(std::move(s)) {}
  RunResult Run(plant::Plant& plant, control::Controller& controller, double period = 0.05) {
    return RunClosedLoop(world.Setup(period), plant, controller);
  }
  World world;
};

TEST(RunClosedLoop, ReachesTheGoalOnAClearRoadWithinTheLimits) {
  Fixture f(StraightRoad(120.0));
  testing::KinematicPlant plant;
  control::LaneFollower follower({}, 0.05);
  const RunResult r = f.Run(plant, follower);
  const RunMetrics& m = r.metrics;
  EXPECT_TRUE(m.reached_goal) << m.end_reason;
  EXPECT_TRUE(m.success());
  EXPECT_EQ(m.end_reason, "goal reached");
  EXPECT_EQ(m.collisions, 0);
  EXPECT_EQ(m.controller, "lane_follower");
  EXPECT_EQ(m.plant, "kinematic");
  const VehicleParams v;
  EXPECT_LE(m.max_long_accel_mps2, v.max_long_accel_mps2);
  EXPECT_LE(m.max_long_jerk_mps3, v.max_long_jerk_mps3 + 1e-9);
  EXPECT_LE(m.max_steering_angle_rad, v.max_steer_rad);
  EXPECT_GT(m.distance_travelled_m, 90.0);
  EXPECT_EQ(m.ticks, static_cast<int>(r.log.size()));
  EXPECT_NEAR(m.sim_time_s, r.log.back().t_s, 1e-12);
}

// The Table III maxima are the largest magnitudes of the per-tick dynamics (what the course bench
// plots as Fig. 10); a stack without an optimiser records no solve time.
TEST(RunClosedLoop, MetricsMaximaAreTheLargestTickDynamics) {
  Fixture f(StraightRoad(120.0));
  testing::KinematicPlant plant;
  control::LaneFollower follower({}, 0.05);
  const RunResult r = f.Run(plant, follower);
  TickDynamics largest;
  for (std::size_t i = 0; i < r.log.size(); ++i) {
    EXPECT_FALSE(r.log[i].solve_time_s.has_value());
    const TickDynamics d = DynamicsAt(r.log[i], i >= 1 ? &r.log[i - 1] : nullptr, i >= 2 ? &r.log[i - 2] : nullptr, 0.05);
    largest.long_accel_mps2 = std::max(largest.long_accel_mps2, std::abs(d.long_accel_mps2));
    largest.long_jerk_mps3 = std::max(largest.long_jerk_mps3, std::abs(d.long_jerk_mps3));
    largest.measured_long_jerk_mps3 = std::max(largest.measured_long_jerk_mps3, std::abs(d.measured_long_jerk_mps3));
    largest.lat_accel_mps2 = std::max(largest.lat_accel_mps2, std::abs(d.lat_accel_mps2));
    largest.steering_angle_rad = std::max(largest.steering_angle_rad, std::abs(d.steering_angle_rad));
    largest.steering_rate_radps = std::max(largest.steering_rate_radps, std::abs(d.steering_rate_radps));
  }
  const RunMetrics& m = r.metrics;
  EXPECT_GT(m.max_long_accel_mps2, 0.0);
  EXPECT_EQ(largest.long_accel_mps2, m.max_long_accel_mps2);
  EXPECT_EQ(largest.long_jerk_mps3, m.max_long_jerk_mps3);
  EXPECT_EQ(largest.measured_long_jerk_mps3, m.max_measured_long_jerk_mps3);
  EXPECT_EQ(largest.lat_accel_mps2, m.max_lat_accel_mps2);
  EXPECT_EQ(largest.steering_angle_rad, m.max_steering_angle_rad);
  EXPECT_EQ(largest.steering_rate_radps, m.max_steering_rate_radps);
}

TEST(DynamicsAt, SignedQuantitiesOfAHandMadeTick) {
  TickRecord a, b, c;
  a.measurement.speed_mps = 2.0;
  b.measurement.speed_mps = 2.1;
  c.measurement.speed_mps = 2.3;
  c.measurement.yaw_rate_radps = -0.5;
  b.measurement.steer_rad = 0.10;
  c.measurement.steer_rad = 0.08;
  b.command.accel_mps2 = 1.0;
  c.command.accel_mps2 = 0.9;
  const TickDynamics d = DynamicsAt(c, &b, &a, 0.1);
  EXPECT_NEAR(d.long_accel_mps2, 2.0, 1e-12);
  EXPECT_NEAR(d.measured_long_jerk_mps3, (2.0 - 1.0) / 0.1, 1e-9);
  EXPECT_NEAR(d.long_jerk_mps3, -1.0, 1e-12);
  EXPECT_NEAR(d.lat_accel_mps2, -1.15, 1e-12);
  EXPECT_EQ(d.steering_angle_rad, 0.08);
  EXPECT_NEAR(d.steering_rate_radps, -0.2, 1e-12);
  const TickDynamics first = DynamicsAt(c, nullptr, nullptr, 0.1);
  EXPECT_EQ(first.long_accel_mps2, 0.0);
  EXPECT_EQ(first.steering_rate_radps, 0.0);
  EXPECT_NEAR(first.lat_accel_mps2, -1.15, 1e-12);
}

TEST(RunClosedLoop, AControllerFailureEndsInAControlledStopWithTheReason) {
  scenario::Scenario sc = StraightRoad(200.0);
  sc.start = {5.0, 30.0, 0.0};  // off the road: the lane follower finds no route
  sc.start_speed_mps = 10.0;
  Fixture f(sc);
  testing::KinematicPlant plant;
  control::LaneFollower follower({}, 0.05);
  const RunResult r = f.Run(plant, follower);
  EXPECT_FALSE(r.metrics.reached_goal);
  EXPECT_EQ(r.metrics.end_reason, "stopped: controller failed: no lane route from the start to the goal");
  EXPECT_LT(r.log.back().measurement.speed_mps, 0.05);
  EXPECT_LE(r.metrics.max_long_jerk_mps3, VehicleParams{}.max_long_jerk_mps3 + 1e-9);
  EXPECT_LE(r.metrics.max_long_accel_mps2, 3.0 + 1e-6);
  EXPECT_TRUE(r.log.back().stopping);
}

// Issue 12's first case on the kinematic plant: the stack gives up when it sees what blocks its lane;
// the stop follows the lane it had, stands still a margin before the barrel, holds, and ends the run.
TEST(RunClosedLoop, AFailedStackStopsAMarginBeforeTheObstacleOnItsLastPathAndHolds) {
  scenario::Scenario sc = StraightRoad(300.0);
  sc.obstacles.push_back(testing::MakeBarrel(120.0, 1.75));
  Fixture f(sc);
  testing::KinematicPlant plant;
  ScriptedController stack(true);
  const RunSetup setup = f.world.Setup(0.05);
  const RunResult r = RunClosedLoop(setup, plant, stack);
  const RunMetrics& m = r.metrics;
  EXPECT_EQ(m.end_reason, "stopped: controller failed: scripted failure");
  EXPECT_EQ(m.collisions, 0);
  EXPECT_EQ(m.emergency_stops, 0);
  ASSERT_TRUE(m.stop_margin_m.has_value());
  EXPECT_GE(*m.stop_margin_m, setup.stop.margin_m - 0.05);
  EXPECT_LT(*m.stop_margin_m, setup.stop.margin_m + 1.0);
  EXPECT_GT(r.log.back().clearance_m, setup.stop.margin_m);
  EXPECT_LE(m.max_long_accel_mps2, setup.stop.comfort.decel_mps2 + 1e-6);
  // Held at standstill for stop_hold_s before the run ended.
  int still = 0;
  for (auto it = r.log.rbegin(); it != r.log.rend() && it->measurement.speed_mps < 0.05; ++it) ++still;
  EXPECT_GE(still * 0.05, setup.stop_hold_s - 1e-9);
  for (const TickRecord& t : r.log) {
    if (t.stopping) {
      EXPECT_LE(t.command.accel_mps2, 0.0) << t.t_s;
    }
  }
}

TEST(RunClosedLoop, AnObstacleSeenTooLateForAComfortStopIsAnEmergencyStop) {
  scenario::Scenario sc = StraightRoad(300.0);
  sc.sensor = {15.0, 2.0};
  sc.obstacles.push_back(testing::MakeBarrel(120.0, 1.75));
  Fixture f(sc);
  testing::KinematicPlant plant;
  ScriptedController stack(true);
  const RunResult r = f.Run(plant, stack);
  const RunMetrics& m = r.metrics;
  EXPECT_EQ(m.emergency_stops, 1);
  EXPECT_EQ(m.collisions, 0);
  EXPECT_GT(m.max_long_accel_mps2, 2.5);
  EXPECT_LE(m.max_long_accel_mps2, RunSetup{}.stop.emergency.decel_mps2 + 1e-6);
  ASSERT_TRUE(m.stop_margin_m.has_value());
  EXPECT_GT(*m.stop_margin_m, 0.0);
}

// The stack fails for two seconds and recovers: the stop hands the car back, the stack's commands
// ramp from the stop's within the jerk limit, and the run goes on to the goal.
TEST(RunClosedLoop, AStackThatRecoversGetsTheCarBack) {
  Fixture f(StraightRoad(200.0));
  testing::KinematicPlant plant;
  ScriptedController stack(false, 6.0, 8.0);
  const RunResult r = f.Run(plant, stack);
  EXPECT_EQ(r.metrics.end_reason, "goal reached");
  EXPECT_FALSE(r.metrics.stop_margin_m.has_value());
  std::size_t first_stop = 0, resumed = 0;
  for (std::size_t i = 0; i < r.log.size(); ++i) {
    if (r.log[i].stopping && first_stop == 0) first_stop = i;
    if (first_stop > 0 && resumed == 0 && !r.log[i].stopping) resumed = i;
  }
  ASSERT_GT(first_stop, 0u);
  ASSERT_GT(resumed, first_stop);
  EXPECT_NEAR(r.log[first_stop].t_s, 6.0, 1e-9);
  EXPECT_NEAR(r.log[resumed].t_s, 8.0, 1e-9);
  EXPECT_LT(r.log[resumed].measurement.speed_mps, r.log[first_stop].measurement.speed_mps);
  for (std::size_t i = resumed; i < r.log.size(); ++i) {
    EXPECT_LE(std::abs(r.log[i].command.accel_mps2 - r.log[i - 1].command.accel_mps2), 0.9 * 0.05 + 1e-9) << r.log[i].t_s;
  }
}

TEST(RunClosedLoop, AStaleMeasurementStopsTheCar) {
  Fixture f(StraightRoad(300.0));
  testing::KinematicPlant plant;
  plant.stale_after_s = 4.0;
  control::LaneFollower follower({}, 0.05);
  const RunResult r = f.Run(plant, follower);
  EXPECT_THAT(r.metrics.end_reason, StartsWith("stopped: measurement stale by"));
  EXPECT_FALSE(r.metrics.reached_goal);
}

TEST(RunClosedLoop, APlantFaultEndsTheRunWithItsReason) {
  Fixture f(StraightRoad(300.0));
  testing::KinematicPlant plant;
  plant.fault_at_s = 1.0;
  control::LaneFollower follower({}, 0.05);
  const RunResult r = f.Run(plant, follower);
  EXPECT_EQ(r.metrics.end_reason, "plant fault: injected fault");
  EXPECT_NEAR(r.metrics.sim_time_s, 0.95, 1e-9);
}

TEST(RunClosedLoop, CountsACollisionAndFailsTheRun) {
  scenario::Scenario sc = StraightRoad(120.0);
  sc.obstacles.push_back(testing::MakeBarrel(50.0, 1.75));
  Fixture f(sc);
  testing::KinematicPlant plant;  // drives through it: no physics
  control::LaneFollower follower({}, 0.05);
  const RunResult r = f.Run(plant, follower);
  EXPECT_EQ(r.metrics.collisions, 1);
  EXPECT_LT(r.metrics.min_obstacle_distance_m, 0.0);
  EXPECT_TRUE(r.metrics.reached_goal);
  EXPECT_FALSE(r.metrics.success());
}

// Sends `command(t)` every tick, whatever it sees.
class CommandScript final : public control::Controller {
 public:
  explicit CommandScript(std::function<plant::Command(double)> command) : command_(std::move(command)) {}

 private:
  void DoReset(const control::ControllerContext&) override {}
  control::TickOutput DoTick(const control::TickInput& in) override {
    control::TickOutput out;
    out.command = command_(in.t_s);
    return out;
  }
  std::string DoName() const override { return "scripted"; }
  std::function<plant::Command(double)> command_;
};

// Straight down the road at 5 m/s with the rear axle `y_m` left of the right road edge (y = 0), to a
// goal that accepts that speed.
scenario::Scenario CruiseAt(double y_m) {
  scenario::Scenario sc = StraightRoad(120.0);
  sc.start = {5.0, y_m, 0.0};
  sc.start_speed_mps = 5.0;
  sc.goal.pose = {60.0, y_m, 0.0};
  sc.goal.max_speed_mps = 10.0;
  return sc;
}

TEST(RunClosedLoop, ARunThatLeavesTheRoadFailsWithHowFar) {
  const VehicleParams v;
  // The right side 0.4 m past the road edge all the way: the goal is reached, the run fails.
  Fixture f(CruiseAt(0.5 * v.width_m - 0.4));
  testing::KinematicPlant plant;
  CommandScript straight([](double t) { return plant::Command{t, 0.0, 0.0}; });
  const RunResult r = f.Run(plant, straight);
  EXPECT_TRUE(r.metrics.reached_goal) << r.metrics.end_reason;
  EXPECT_EQ(r.metrics.collisions, 0);
  EXPECT_TRUE(r.metrics.limit_violations.empty());
  EXPECT_NEAR(r.metrics.max_road_departure_m, 0.4, 1e-9);
  EXPECT_NEAR(r.log.back().road_departure_m, 0.4, 1e-9);
  EXPECT_FALSE(r.metrics.success());
  // On the lane, the same run succeeds.
  Fixture on_road(CruiseAt(1.75));
  testing::KinematicPlant plant2;
  const RunResult ok = on_road.Run(plant2, straight);
  EXPECT_EQ(ok.metrics.max_road_departure_m, 0.0);
  EXPECT_TRUE(ok.metrics.success()) << ok.metrics.end_reason;
}

TEST(RunClosedLoop, AnExceededTableIILimitIsListedAndFailsTheRun) {
  // 1 m/s^2 commanded from t = 1 s to 2 s: a commanded jerk of 1 / 0.05 = 20 m/s^3 at both steps.
  Fixture f(CruiseAt(1.75));
  testing::KinematicPlant plant;
  CommandScript step([](double t) { return plant::Command{t, t >= 1.0 - 1e-9 && t < 2.0 - 1e-9 ? 1.0 : 0.0, 0.0}; });
  const RunResult r = f.Run(plant, step);
  EXPECT_TRUE(r.metrics.reached_goal) << r.metrics.end_reason;
  EXPECT_EQ(r.metrics.max_road_departure_m, 0.0);
  ASSERT_EQ(r.metrics.limit_violations.size(), 1u);
  const LimitViolation& jerk = r.metrics.limit_violations[0];
  EXPECT_EQ(jerk.name, "long_jerk_mps3");
  EXPECT_NEAR(jerk.max_value, 20.0, 1e-9);
  EXPECT_EQ(jerk.limit, VehicleParams{}.max_long_jerk_mps3);
  EXPECT_NEAR(jerk.first_time_s, 1.0, 1e-9);
  EXPECT_FALSE(r.metrics.success());
  // A command at the limit exactly holds it (rounding of 1e-9 relative): 0.9 m/s^3 up from t = 1 s, then down.
  Fixture f2(CruiseAt(1.75));
  testing::KinematicPlant plant2;
  CommandScript ramp([](double t) { return plant::Command{t, std::max(0.0, 0.9 * std::min(t - 1.0, 2.0 - t)), 0.0}; });
  const RunResult held = f2.Run(plant2, ramp);
  EXPECT_GT(held.metrics.max_long_jerk_mps3, 0.0);
  EXPECT_TRUE(held.metrics.limit_violations.empty()) << held.metrics.max_long_jerk_mps3;
  EXPECT_TRUE(held.metrics.success()) << held.metrics.end_reason;
}

// Straight at 4 m/s on the MuJoCo car into a barrel whose centre is `offset_m` left of the car's line.
RunResult HitABarrelOnMujoco(double offset_m, const VehicleParams& footprint) {
  scenario::Scenario sc = CruiseAt(1.75);
  sc.start_speed_mps = 4.0;
  sc.time_limit_s = 8.0;
  sc.obstacles.push_back(testing::MakeBarrel(25.0, 1.75 + offset_m));
  const World world(sc, footprint);
  plant::MujocoPlant plant(plant::MujocoPlantConfig{}, sc.obstacles);
  CommandScript straight([](double t) { return plant::Command{t, 0.0, 0.0}; });
  return RunClosedLoop(world.Setup(0.05, &plant), plant, straight);
}

TEST(RunClosedLoop, AMujocoContactIsACollisionAtAClearanceOfAtMostZero) {
  const RunResult r = HitABarrelOnMujoco(0.8, VehicleParams{});  // the body's side meets the barrel
  EXPECT_GE(r.metrics.collisions, 1);
  EXPECT_LE(r.metrics.min_obstacle_distance_m, 0.0);
  EXPECT_EQ(r.metrics.contact_clearance_disagreements, 0);
  EXPECT_FALSE(r.metrics.success());
}

TEST(RunClosedLoop, AFootprintNarrowerThanTheBodyIsReportedAtTheContact) {
  // Judged with a 1.0 m wide footprint, the 1.77 m body's contact comes at a clearance of about 0.25 m.
  VehicleParams narrow;
  narrow.width_m = 1.0;
  const RunResult r = HitABarrelOnMujoco(0.8 + 0.3 - 0.2, narrow);
  EXPECT_GE(r.metrics.collisions, 1);
  EXPECT_GE(r.metrics.contact_clearance_disagreements, 1);
}

TEST(RunClosedLoop, EndsAtTheTimeLimit) {
  scenario::Scenario sc = StraightRoad(300.0);
  sc.time_limit_s = 5.0;
  Fixture f(sc);
  testing::KinematicPlant plant;
  control::LaneFollower follower({}, 0.05);
  const RunResult r = f.Run(plant, follower);
  EXPECT_THAT(r.metrics.end_reason, HasSubstr("time limit"));
  EXPECT_NEAR(r.metrics.sim_time_s, 5.0, 1e-9);
}

TEST(RunClosedLoop, PerceptionSeesOnlyInsideTheCone) {
  scenario::Scenario sc = StraightRoad(120.0);
  sc.sensor = {20.0, 1.0};
  sc.obstacles.push_back(testing::MakeBarrel(60.0, 5.25));  // in the other lane
  Fixture f(sc);
  testing::KinematicPlant plant;
  control::LaneFollower follower({}, 0.05);
  const RunResult r = f.Run(plant, follower);
  EXPECT_TRUE(r.log.front().perceived.empty());  // 53 m away
  bool seen = false;
  for (const TickRecord& t : r.log) seen = seen || !t.perceived.empty();
  EXPECT_TRUE(seen);
}

TEST(RunClosedLoop, IsDeterministic) {
  Fixture f(StraightRoad(120.0));
  testing::KinematicPlant p1, p2;
  control::LaneFollower c1({}, 0.05), c2({}, 0.05);
  const RunResult a = f.Run(p1, c1), b = f.Run(p2, c2);
  ASSERT_EQ(a.log.size(), b.log.size());
  for (std::size_t i = 0; i < a.log.size(); ++i) {
    EXPECT_EQ(a.log[i].measurement.pose.x_m, b.log[i].measurement.pose.x_m);
    EXPECT_EQ(a.log[i].command.accel_mps2, b.log[i].command.accel_mps2);
  }
}

}  // namespace
}  // namespace autopath::sim
