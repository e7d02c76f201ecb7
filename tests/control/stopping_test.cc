#include "control/stopping.h"

#include <gtest/gtest.h>

#include "../support/kinematic_plant.h"

namespace autopath::control {
namespace {

TEST(ControlledStop, RampsAtTheJerkLimitAndStopsWithinTheLimits) {
  const VehicleParams v;
  const double period = 0.05;
  ControlledStop stop(v, period, 3.0);
  testing::KinematicPlant plant(v);
  plant.Reset({{0.0, 0.0, 0.0}, 12.0, 0.0});
  stop.Begin({0.0, 0.5, 0.1});
  double prev = 0.5, t = 0.0;
  while (!ControlledStop::Stopped(plant.Measure()) && t < 30.0) {
    const plant::Command c = stop.Next(plant.Measure());
    EXPECT_LE(std::abs(c.accel_mps2 - prev), v.max_long_jerk_mps3 * period + 1e-9) << t;
    EXPECT_GE(c.accel_mps2, -3.0 - 1e-12);
    EXPECT_DOUBLE_EQ(c.steer_rad, 0.1);  // steering held
    prev = c.accel_mps2;
    plant.Apply(c);
    t += period;
    plant.AdvanceTo(t);
  }
  EXPECT_TRUE(ControlledStop::Stopped(plant.Measure()));
  // From 12 m/s: the ramp to 3 m/s^2 takes 3.3 s, so the stop takes about 5.7 s in all.
  EXPECT_GT(t, 5.0);
  EXPECT_LT(t, 7.0);
}

TEST(ControlledStop, RefusesADecelerationPastTheLimit) {
  EXPECT_THROW(ControlledStop(VehicleParams{}, 0.05, 4.0), std::invalid_argument);
  EXPECT_THROW(ControlledStop(VehicleParams{}, 0.0, 2.0), std::invalid_argument);
}

}  // namespace
}  // namespace autopath::control
