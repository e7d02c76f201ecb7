#include "control/stopping.h"

#include <gtest/gtest.h>

#include "../support/kinematic_plant.h"
#include "../support/obstacles.h"

namespace autopath::control {
namespace {

constexpr double kPeriod = 0.05;

std::vector<Pose2> Straight(double length_m) {
  std::vector<Pose2> path;
  for (double x = 0.0; x <= length_m; x += 1.0) path.push_back({x, 0.0, 0.0});
  return path;
}

struct StopRun {
  double t_s = 0.0;
  double min_accel = 0.0, max_accel = -1e9, max_jerk = 0.0, max_steer = 0.0;
  bool emergency = false;
  double room_m = 0.0;
  Pose2 pose;
};

// Stops the kinematic plant from `speed` at the origin along `path`, the last command `last`, the
// sensor seeing `sensor_range_m` ahead.
StopRun Stop(const std::vector<Pose2>& path, const std::vector<Obstacle>& known, double speed, plant::Command last,
             double sensor_range_m = 40.0) {
  const VehicleParams v;
  ControlledStop stop(StopConfig{}, v, kPeriod, {sensor_range_m, 1.75}, {});
  testing::KinematicPlant plant(v);
  plant.Reset({{0.0, 0.0, 0.0}, speed, last.steer_rad});
  stop.Begin(path, last, plant.Measure());
  StopRun r;
  for (; r.t_s < 30.0 && !(ControlledStop::Stopped(plant.Measure()) && r.t_s > 0.0); r.t_s += kPeriod) {
    const plant::Command c = stop.Next(plant.Measure(), known);
    r.min_accel = std::min(r.min_accel, c.accel_mps2);
    r.max_accel = std::max(r.max_accel, c.accel_mps2);
    r.max_jerk = std::max(r.max_jerk, std::abs(c.accel_mps2 - last.accel_mps2) / kPeriod);
    r.max_steer = std::max(r.max_steer, std::abs(c.steer_rad));
    last = c;
    plant.Apply(c);
    plant.AdvanceTo(r.t_s + kPeriod);
  }
  r.emergency = stop.emergency();
  r.room_m = stop.room_m();
  r.pose = plant.Measure().pose;
  return r;
}

TEST(ControlledStop, StopsAMarginBeforeAKnownObstacleWithinTheComfortLimits) {
  // 10 m/s, a barrel 45 m ahead: room for a comfort stop (33 m from 10 m/s).
  const StopRun r = Stop(Straight(100.0), {testing::MakeBarrel(45.0, 0.0)}, 10.0, {0.0, 0.0, 0.0});
  EXPECT_FALSE(r.emergency);
  EXPECT_GE(r.min_accel, -2.5 - 1e-9);
  EXPECT_LE(r.max_accel, 0.0);
  EXPECT_LE(r.max_jerk, 0.9 + 1e-9);
  EXPECT_GE(r.room_m, 1.0 - 0.05);   // the margin, less a tick's creep at the end
  EXPECT_LT(r.room_m, 2.0);          // and it used the room it had
  EXPECT_NEAR(r.pose.y_m, 0.0, 1e-6);
}

TEST(ControlledStop, RampsAThrottleDownWithinTheComfortJerkWhenThereIsRoom) {
  // +1.1 m/s^2 commanded at 8.9 m/s, as in issue 12's first case, but 46 m from the obstruction: the
  // comfort stop with the throttle's ramp needs 42 m (a 60 m sensor sees them all). Issue 12's 37 m
  // would be an emergency stop; the stop governor keeps the car from getting there.
  const StopRun r = Stop(Straight(100.0), {testing::MakeBox(50.0, 0.0, 0.0, 0.4, 2.4)}, 8.9, {0.0, 1.1, 0.0}, 60.0);
  EXPECT_LE(r.max_accel, 1.1 - 0.9 * kPeriod + 1e-9);  // down from the first command on
  EXPECT_LE(r.max_jerk, 0.9 + 1e-9);
  EXPECT_GE(r.min_accel, -2.5 - 1e-9);
  EXPECT_FALSE(r.emergency);
  EXPECT_GE(r.room_m, 0.95);
}

TEST(ControlledStop, RampsAThrottleDownAtTheEmergencyJerkWhenThereIsNoRoom) {
  const StopRun r = Stop(Straight(100.0), {testing::MakeBarrel(18.0, 0.0)}, 8.9, {0.0, 1.1, 0.0});
  EXPECT_TRUE(r.emergency);
  EXPECT_LE(r.max_accel, 1.1 - 15.0 * kPeriod + 1e-9);
  EXPECT_LE(r.max_jerk, 15.0 + 1e-9);
  EXPECT_GT(r.room_m, 0.0);
}

TEST(ControlledStop, BrakesAsAnEmergencyWhenTheComfortLimitsStopTooLate) {
  // 10 m/s, a barrel 15 m ahead: the comfort stop needs 33 m, the emergency limits about 9.5 m.
  const StopRun r = Stop(Straight(100.0), {testing::MakeBarrel(15.0, 0.0)}, 10.0, {0.0, 0.0, 0.0});
  EXPECT_TRUE(r.emergency);
  EXPECT_LT(r.min_accel, -2.5);
  EXPECT_GE(r.min_accel, -7.0 - 1e-9);
  EXPECT_LE(r.max_jerk, 15.0 + 1e-9);
  EXPECT_GT(r.room_m, 0.0);   // stood still before the barrel
}

TEST(ControlledStop, SteersAlongACurvingPathInsteadOfHoldingTheAngle) {
  // An arc of radius 40 m to the left; the last command held the wheels straight.
  std::vector<Pose2> arc;
  for (double s = 0.0; s <= 80.0; s += 1.0) arc.push_back({40.0 * std::sin(s / 40.0), 40.0 * (1.0 - std::cos(s / 40.0)), s / 40.0});
  const StopRun r = Stop(arc, {}, 8.0, {0.0, 0.0, 0.0});
  EXPECT_GT(r.max_steer, 0.03);
  // Where it stopped is on the arc.
  EXPECT_NEAR((r.pose.position() - Vec2(0.0, 40.0)).norm(), 40.0, 0.3);
}

TEST(ControlledStop, WithoutAPathStopsStraightAheadBeforeTheUnseenGround) {
  const StopRun r = Stop({}, {}, 10.0, {0.0, 0.0, 0.0});
  EXPECT_FALSE(r.emergency);  // 37 m seen ahead of the bumper, less the margin: room for 33 m from 10 m/s
  EXPECT_NEAR(r.pose.y_m, 0.0, 1e-6);
  EXPECT_LT(r.pose.x_m, 40.0 + 1.5 - 3.535 - 1.0 + 0.05);
}

TEST(StopConfig, IsValidNamesTheViolation) {
  std::string error;
  EXPECT_TRUE(StopConfig{}.IsValid(&error));
  StopConfig weak;
  weak.emergency.decel_mps2 = 2.0;
  EXPECT_FALSE(weak.IsValid(&error));
  EXPECT_NE(error.find("emergency.decel_mps2"), std::string::npos) << error;
  EXPECT_THROW(ControlledStop(StopConfig{}, VehicleParams{}, 0.0, {}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace autopath::control
