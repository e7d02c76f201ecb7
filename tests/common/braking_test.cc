#include "common/braking.h"

#include <gtest/gtest.h>

#include <cmath>

namespace autopath {
namespace {

// The profile integrated in 0.1 ms steps: release at `release`, ramp at brake.jerk, hold brake.decel.
double Integrated(double v, double a, const BrakeLimits& brake, double release) {
  const double h = 1e-4;
  double d = 0.0;
  a = std::max(a, -brake.decel_mps2);
  while (v > 0.0) {
    a = a > 0.0 ? std::max(0.0, a - release * h) : std::max(-brake.decel_mps2, a - brake.jerk_mps3 * h);
    v += a * h;
    d += std::max(0.0, v) * h;
  }
  return d;
}

TEST(BrakingDistance, MatchesTheProfileIntegrated) {
  const BrakeLimits comfort{2.5, 0.9};
  for (const double v : {0.5, 3.0, 10.0, 15.0}) {
    for (const double a : {-3.0, -1.0, 0.0, 1.1}) {
      EXPECT_NEAR(BrakingDistance(v, a, comfort, 15.0), Integrated(v, a, comfort, 15.0), 0.01) << v << " " << a;
      EXPECT_NEAR(BrakingDistance(v, a, comfort), Integrated(v, a, comfort, 0.9), 0.01) << v << " " << a;
    }
  }
}

TEST(BrakingDistance, IsLongerThanTheConstantDecelerationFormula) {
  // From 10 m/s: v^2 / 2b = 20 m; the 2.8 s ramp to 2.5 m/s^2 adds about 13 m.
  const double d = BrakingDistance(10.0, 0.0, {2.5, 0.9});
  EXPECT_GT(d, 32.0);
  EXPECT_LT(d, 34.0);
  // A very fast ramp approaches the formula.
  EXPECT_NEAR(BrakingDistance(10.0, -2.5, {2.5, 0.9}), 20.0, 1e-9);
}

TEST(StoppableSpeed, InvertsTheBrakingDistance) {
  const BrakeLimits comfort{2.5, 0.9};
  for (const double a : {-1.0, 0.0, 0.8}) {
    for (const double d : {2.0, 10.0, 36.0}) {
      const double v = StoppableSpeed(d, a, comfort);
      EXPECT_NEAR(BrakingDistance(v, a, comfort), d, 1e-3) << a << " " << d;
    }
  }
  EXPECT_EQ(StoppableSpeed(-1.0, 0.0, comfort), 0.0);
  EXPECT_EQ(StoppableSpeed(0.01, 2.0, comfort), 0.0);  // even at standstill the throttle carries it further
}

TEST(StopPoint, CapsNothingByDefaultAndCreditsNoBrakeAlreadyApplied) {
  EXPECT_TRUE(std::isinf(StopPoint{}.SpeedCap(0.0)));
  StopPoint braking{30.0, -2.0, {2.5, 0.9}};
  StopPoint coasting{30.0, 0.0, {2.5, 0.9}};
  EXPECT_EQ(braking.SpeedCap(5.0), coasting.SpeedCap(5.0));
  StopPoint throttle{30.0, 1.0, {2.5, 0.9}};
  EXPECT_LT(throttle.SpeedCap(5.0), coasting.SpeedCap(5.0));
}

TEST(BrakeLimits, IsValidNamesTheField) {
  std::string error;
  EXPECT_TRUE(BrakeLimits{}.IsValid(&error));
  EXPECT_FALSE((BrakeLimits{0.0, 0.9}).IsValid(&error));
  EXPECT_NE(error.find("decel_mps2"), std::string::npos) << error;
}

}  // namespace
}  // namespace autopath
