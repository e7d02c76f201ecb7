#include "control/command_limits.h"

#include <gtest/gtest.h>

#include <cmath>

namespace autopath::control {
namespace {

TEST(LimitCommand, HoldsJerkAndSteeringRateEvenAtStandstill) {
  const VehicleParams v;
  const plant::Command out = LimitCommand({0.0, 2.5, 0.4}, {0.0, 0.0, 0.0}, 0.0, v, 0.05, {-3.0, 3.0});
  EXPECT_NEAR(out.accel_mps2, v.max_long_jerk_mps3 * 0.05, 1e-12);
  EXPECT_NEAR(out.steer_rad, v.max_steer_rate_radps * 0.05, 1e-12);
}

TEST(LimitCommand, ClampsSteeringToTheLateralAccelerationLimitAtSpeed) {
  const VehicleParams v;
  const double speed = 15.0;
  const plant::Command out = LimitCommand({0.0, 0.0, 0.3}, {0.0, 0.0, 0.3}, speed, v, 0.05, {-3.0, 3.0});
  EXPECT_NEAR(speed * speed * std::tan(out.steer_rad) / v.wheelbase_m, v.max_lat_accel_mps2, 1e-9);
  // Slowly, the angle limit is the bound.
  EXPECT_DOUBLE_EQ(LimitCommand({0.0, 0.0, 0.9}, {0.0, 0.0, 0.52}, 1.0, v, 0.05, {-3.0, 3.0}).steer_rad,
                   v.max_steer_rad);
}

TEST(LimitCommand, ClampsAccelerationToTheBounds) {
  const VehicleParams v;
  EXPECT_DOUBLE_EQ(LimitCommand({0.0, -5.0, 0.0}, {0.0, -2.0, 0.0}, 5.0, v, 0.05, {-2.0, 1.5}).accel_mps2, -2.0);
  EXPECT_DOUBLE_EQ(LimitCommand({0.0, 5.0, 0.0}, {0.0, 1.5, 0.0}, 5.0, v, 0.05, {-2.0, 1.5}).accel_mps2, 1.5);
}

}  // namespace
}  // namespace autopath::control
