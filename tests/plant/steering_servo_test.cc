// The steering servo both plants share (plant/steering_servo.h): the range, the rate limit and the lag.
#include "plant/steering_servo.h"

#include <gtest/gtest.h>

#include <cmath>

namespace autopath::plant {
namespace {

constexpr double kDt = 0.002;  // the MuJoCo plant's physics step

SteeringServoConfig Config() {
  SteeringServoConfig c;
  c.max_angle_rad = 0.5;
  c.max_rate_radps = 0.6;
  c.time_constant_s = 0.05;
  return c;
}

TEST(SteeringServo, ResetAndRequestsAreClampedToTheRange) {
  SteeringServo servo(Config());
  servo.Reset(0.9);
  EXPECT_EQ(servo.angle_rad(), 0.5);
  servo.Reset(-2.0);
  EXPECT_EQ(servo.angle_rad(), -0.5);
  servo.Reset(0.0);
  double max_seen = 0.0;
  for (int i = 0; i < 5000; ++i) max_seen = std::max(max_seen, servo.Step(3.0, kDt));
  EXPECT_NEAR(servo.angle_rad(), 0.5, 1e-9);  // settles at the end of the range
  EXPECT_LE(max_seen, 0.5);                   // and never passes it
}

TEST(SteeringServo, AFarRequestIsFollowedAtTheRateLimit) {
  SteeringServo servo(Config());
  servo.Reset(-0.4);
  // Far from the target the lag asks for more than the rate allows: each step moves exactly rate x dt.
  for (int i = 0; i < 100; ++i) {
    const double before = servo.angle_rad();
    const double after = servo.Step(0.4, kDt);
    EXPECT_NEAR(after - before, 0.6 * kDt, 1e-12) << "step " << i;
  }
  EXPECT_NEAR(servo.angle_rad(), -0.4 + 100 * 0.6 * kDt, 1e-9);
}

TEST(SteeringServo, NearTheTargetTheLagTakesOverWithoutOvershoot) {
  SteeringServo servo(Config());
  servo.Reset(0.0);
  // 0.01 rad away: the lag's step (0.01 x 0.002 / 0.05 = 0.4 mrad) is below the rate limit's (1.2 mrad).
  double prev_gap = 0.01;
  for (int i = 0; i < 200; ++i) {
    const double gap = 0.01 - servo.Step(0.01, kDt);
    EXPECT_GT(gap, 0.0) << "step " << i;                       // never past the target
    EXPECT_NEAR(gap, prev_gap * (1.0 - kDt / 0.05), 1e-12) << "step " << i;  // a first-order lag
    prev_gap = gap;
  }
  // After 0.4 s (8 time constants) it has all but arrived.
  EXPECT_LT(prev_gap, 0.01 * std::exp(-7.0));
}

TEST(SteeringServo, AStepLongerThanTheLagGoesStraightToTheTargetWithinTheRate) {
  SteeringServo servo(Config());
  servo.Reset(0.1);
  EXPECT_DOUBLE_EQ(servo.Step(0.12, 0.1), 0.12);   // 0.02 rad in 0.1 s: within 0.06 rad of rate
  EXPECT_DOUBLE_EQ(servo.Step(-0.5, 0.1), 0.06);   // 0.62 rad asked: the rate gives 0.06 rad
}

}  // namespace
}  // namespace autopath::plant
