// The stop a traffic light puts on the path (control/traffic_light_rule.h), and the stop governor that
// joins it with the obstacles' (control/stop_governor.h).
#include "control/traffic_light_rule.h"

#include <gtest/gtest.h>

#include <cmath>

#include "control/stop_governor.h"

namespace autopath::control {
namespace {

std::vector<Pose2> Straight(double length_m) {
  std::vector<Pose2> path;
  for (double x = 0.0; x <= length_m; x += 1.0) path.push_back({x, 0.0, 0.0});
  return path;
}

// A light whose stop line crosses the straight path at x = `x_m`.
perception::LightObservation Seen(LightPhase phase, double x_m, const std::string& id = "L") {
  return {id, phase, {Vec2(x_m, -2.0), Vec2(x_m, 2.0)}, 0.0};
}

const VehicleParams kCar;
const BrakeLimits kComfort;   // 2.5 m/s^2, 0.9 m/s^3
constexpr double kMargin_m = 1.0;

TEST(TrafficLightRule, RedStopsTheBumperTheMarginBeforeTheLine) {
  TrafficLightRule rule(kCar, kComfort, kMargin_m);
  const StopPoint stop = rule.Limit({Seen(LightPhase::kRed, 50.0)}, Straight(100.0), 0.0, 5.0, 0.0);
  EXPECT_NEAR(stop.s_m, 50.0 - kCar.rear_axle_to_front_m() - kMargin_m, 1e-9);
  EXPECT_EQ(stop.brake.decel_mps2, kComfort.decel_mps2);   // comfort stops it in time
}

TEST(TrafficLightRule, GreenAndALineBehindTheBumperHoldNothing) {
  TrafficLightRule rule(kCar, kComfort, kMargin_m);
  EXPECT_TRUE(std::isinf(rule.Limit({Seen(LightPhase::kGreen, 50.0)}, Straight(100.0), 0.0, 5.0, 0.0).s_m));
  // The bumper is 3.5 m ahead of the rear axle: at s = 48 it is past a line at 50.
  EXPECT_TRUE(std::isinf(rule.Limit({Seen(LightPhase::kRed, 50.0)}, Straight(100.0), 48.0, 5.0, 0.0).s_m));
}

TEST(TrafficLightRule, AYellowThatCannotBeStoppedForWithinTableIiIsPassedEvenWhenItTurnsRed) {
  TrafficLightRule rule(kCar, kComfort, kMargin_m);
  // 10 m/s, 10 m from the line: Table II braking (3 m/s^2, 0.9 m/s^3) needs far more.
  const double s_car = 50.0 - kCar.rear_axle_to_front_m() - 10.0;
  ASSERT_GT(BrakingDistance(10.0, 0.0, {kCar.max_long_accel_mps2, kCar.max_long_jerk_mps3}), 10.0);
  EXPECT_TRUE(std::isinf(rule.Limit({Seen(LightPhase::kYellow, 50.0)}, Straight(100.0), s_car, 10.0, 0.0).s_m));
  EXPECT_TRUE(std::isinf(rule.Limit({Seen(LightPhase::kRed, 50.0)}, Straight(100.0), s_car + 1.0, 10.0, 0.0).s_m));
  // Seen green, the commitment ends: the next red holds the car again.
  rule.Limit({Seen(LightPhase::kGreen, 50.0)}, Straight(100.0), s_car + 2.0, 10.0, 0.0);
  EXPECT_TRUE(std::isfinite(rule.Limit({Seen(LightPhase::kRed, 50.0)}, Straight(100.0), s_car + 2.0, 10.0, 0.0).s_m));
}

TEST(TrafficLightRule, AYellowThatCanBeStoppedForHoldsTheCarUntilGreen) {
  TrafficLightRule rule(kCar, kComfort, kMargin_m);
  const StopPoint first = rule.Limit({Seen(LightPhase::kYellow, 80.0)}, Straight(100.0), 0.0, 10.0, 0.0);
  EXPECT_TRUE(std::isfinite(first.s_m));
  // Later, too close to stop for a fresh yellow: the stop begun is kept.
  const StopPoint later = rule.Limit({Seen(LightPhase::kYellow, 80.0)}, Straight(100.0), 70.0, 10.0, 0.0);
  EXPECT_NEAR(later.s_m, first.s_m, 1e-9);
}

TEST(TrafficLightRule, ALightHoldsItsLastSeenPhaseWhileHidden) {
  TrafficLightRule rule(kCar, kComfort, kMargin_m);
  rule.Limit({Seen(LightPhase::kRed, 50.0)}, Straight(100.0), 0.0, 5.0, 0.0);
  EXPECT_TRUE(std::isfinite(rule.Limit({}, Straight(100.0), 10.0, 5.0, 0.0).s_m));
  // A light never seen holds nothing.
  TrafficLightRule fresh(kCar, kComfort, kMargin_m);
  EXPECT_TRUE(std::isinf(fresh.Limit({}, Straight(100.0), 10.0, 5.0, 0.0).s_m));
}

TEST(TrafficLightRule, ALateRedBrakesWithTheTableIiLimits) {
  TrafficLightRule rule(kCar, kComfort, kMargin_m);
  // 8 m/s: comfort braking needs about 12.8 + 11 m; Table II about 10.7 + 13 m, neither fits 15 m, but
  // the stop takes the harder limits.
  const StopPoint stop = rule.Limit({Seen(LightPhase::kRed, 50.0)}, Straight(100.0), 50.0 - kCar.rear_axle_to_front_m() - 15.0, 8.0, 0.0);
  EXPECT_EQ(stop.brake.decel_mps2, kCar.max_long_accel_mps2);
}

TEST(StopGovernor, TakesTheLightsStopWhenItCapsTheSpeedMore) {
  StopGovernor governor(StopGovernorConfig{}, kCar, collision::CollisionConfig{}, {40.0, 1.75}, {});
  const StopPoint none = governor.Limit({}, {}, Straight(100.0), 0.0, {0.0, 0.0, 0.0}, 5.0, 0.0);
  const StopPoint red = governor.Limit({}, {Seen(LightPhase::kRed, 20.0)}, Straight(100.0), 0.0, {0.0, 0.0, 0.0}, 5.0, 0.0);
  // Without the light the limit is the unseen ground at the sensor's range; the light's line is nearer.
  EXPECT_GT(none.s_m, 30.0);
  EXPECT_NEAR(red.s_m, 20.0 - kCar.rear_axle_to_front_m() - 1.0, 1e-9);
}

}  // namespace
}  // namespace autopath::control
