// The Plant interface's semantics, the same for both simulated plants: Reset, Apply (clamping,
// refusing non-finite values), AdvanceTo, faults, configuration errors.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "common/input_error.h"
#include "plant/bicycle_plant.h"
#include "plant/mujoco_plant.h"

namespace autopath::plant {
namespace {

template <typename T>
class PlantInterface : public ::testing::Test {
 protected:
  std::unique_ptr<Plant> plant_ = std::make_unique<T>();
};

using PlantTypes = ::testing::Types<MujocoPlant, BicyclePlant>;
TYPED_TEST_SUITE(PlantInterface, PlantTypes);

TYPED_TEST(PlantInterface, ResetPutsTheCarWhereAskedAtTimeZero) {
  Plant& p = *this->plant_;
  p.AdvanceTo(0.5);
  p.Reset(VehicleState{Pose2{12.0, -3.0, 0.7}, 8.0, 0.1});
  EXPECT_EQ(p.time_s(), 0.0);
  EXPECT_TRUE(p.status().ok());
  EXPECT_EQ(p.clock(), ClockKind::kSimulated);
  const Measurement m = p.Measure();
  EXPECT_EQ(m.stamp_s, 0.0);
  EXPECT_NEAR(m.pose.x_m, 12.0, 1e-9);
  EXPECT_NEAR(m.pose.y_m, -3.0, 1e-9);
  EXPECT_NEAR(m.pose.yaw_rad, 0.7, 1e-9);
  EXPECT_NEAR(m.speed_mps, 8.0, 1e-9);
  EXPECT_NEAR(m.steer_rad, 0.1, 1e-9);
}

TYPED_TEST(PlantInterface, AdvanceToMovesTheClockInTimeStepsAndNeverBack) {
  Plant& p = *this->plant_;
  p.Reset(VehicleState{Pose2{}, 5.0, 0.0});
  p.AdvanceTo(0.1);
  EXPECT_NEAR(p.time_s(), 0.1, 1e-12);
  const Measurement m = p.Measure();
  EXPECT_NEAR(m.stamp_s, 0.1, 1e-12);
  EXPECT_NEAR(m.pose.x_m, 0.5, 0.02);  // coasting at 5 m/s
  p.AdvanceTo(0.05);                   // already passed: nothing happens
  EXPECT_NEAR(p.time_s(), 0.1, 1e-12);
  EXPECT_EQ(p.Measure().pose.x_m, m.pose.x_m);
  p.AdvanceTo(0.1011);                 // not on the grid: the next step at or after it
  EXPECT_NEAR(p.time_s(), 0.102, 1e-12);
  EXPECT_THROW(p.AdvanceTo(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

TYPED_TEST(PlantInterface, ApplyClampsToTheVehicleLimits) {
  Plant& p = *this->plant_;
  p.Reset(VehicleState{Pose2{}, 3.0, 0.0});
  p.Apply(Command{0.0, 0.0, 2.0});
  p.AdvanceTo(2.0);
  EXPECT_NEAR(p.Measure().steer_rad, 0.52, 1e-6);
  p.Apply(Command{2.0, 0.0, -5.0});
  p.AdvanceTo(5.0);
  EXPECT_NEAR(p.Measure().steer_rad, -0.52, 1e-6);
  EXPECT_TRUE(p.status().ok());
}

TYPED_TEST(PlantInterface, AnExcessiveBrakeRequestIsClampedToTheControllersRange) {
  Plant& p = *this->plant_;
  p.Reset(VehicleState{Pose2{}, 15.0, 0.0});
  p.Apply(Command{0.0, -100.0, 0.0});
  p.AdvanceTo(0.5);
  const double v0 = p.Measure().speed_mps;
  p.AdvanceTo(1.0);
  // -8 m/s^2 (LongitudinalControllerConfig::accel_request_min_mps2), not the tyres' ~9.5.
  const double decel = (v0 - p.Measure().speed_mps) / 0.5;
  EXPECT_GT(decel, 7.0);
  EXPECT_LT(decel, 8.4);
  EXPECT_TRUE(p.status().ok());
}

TYPED_TEST(PlantInterface, SteeringFollowsTheServoRateLimit) {
  Plant& p = *this->plant_;
  p.Reset(VehicleState{Pose2{}, 5.0, 0.0});
  p.Apply(Command{0.0, 0.0, 0.5});
  p.AdvanceTo(0.5);
  // 0.6 rad/s: after 0.5 s at most 0.3 rad.
  EXPECT_LE(p.Measure().steer_rad, 0.3 + 1e-9);
  EXPECT_GT(p.Measure().steer_rad, 0.25);
}

TYPED_TEST(PlantInterface, ANonFiniteCommandIsRefusedAndFaultsUntilReset) {
  Plant& p = *this->plant_;
  p.Reset(VehicleState{Pose2{}, 10.0, 0.0});
  p.Apply(Command{0.0, 0.0, 0.05});
  p.AdvanceTo(0.2);
  p.Apply(Command{0.2, std::numeric_limits<double>::quiet_NaN(), 0.0});
  EXPECT_FALSE(p.status().ok());
  EXPECT_NE(p.status().reason.find("non-finite"), std::string::npos) << p.status().reason;
  // It keeps answering and keeps the last good command (still steering left).
  p.AdvanceTo(1.0);
  const Measurement m = p.Measure();
  EXPECT_TRUE(std::isfinite(m.pose.x_m));
  EXPECT_GT(m.yaw_rate_radps, 0.05);
  EXPECT_FALSE(p.status().ok());
  p.Reset(VehicleState{});
  EXPECT_TRUE(p.status().ok());
}

TYPED_TEST(PlantInterface, ResetRefusesANonFiniteState) {
  Plant& p = *this->plant_;
  EXPECT_THROW(p.Reset(VehicleState{Pose2{std::numeric_limits<double>::infinity(), 0.0, 0.0}, 0.0, 0.0}),
               std::invalid_argument);
}

TYPED_TEST(PlantInterface, AStoppedCarStaysStoppedWithNoRequest) {
  Plant& p = *this->plant_;
  p.Reset(VehicleState{Pose2{}, 0.0, 0.0});
  p.Apply(Command{0.0, -1.0, 0.0});
  p.AdvanceTo(3.0);
  const Measurement m = p.Measure();
  EXPECT_NEAR(m.pose.x_m, 0.0, 0.01);
  EXPECT_NEAR(m.speed_mps, 0.0, 0.01);
}

TEST(PlantConfig, InvalidValuesAreInputErrorsNamingTheKey) {
  BicyclePlantConfig bicycle;
  bicycle.model.timestep_s = 0.5;
  try {
    BicyclePlant plant(bicycle);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "timestep_s");
    EXPECT_NE(std::string(e.what()).find("Violated constraint"), std::string::npos) << e.what();
  }
  MujocoPlantConfig mujoco;
  mujoco.model.longitudinal.brake_front_share = 1.5;
  std::string error;
  EXPECT_FALSE(mujoco.IsValid(&error));
  EXPECT_NE(error.find("brake_front_share"), std::string::npos) << error;
  EXPECT_THROW(MujocoPlant{mujoco}, InputError);
  mujoco = MujocoPlantConfig{};
  mujoco.model.tyre.mu = 0.0;
  EXPECT_THROW(MujocoPlant{mujoco}, InputError);
}

}  // namespace
}  // namespace autopath::plant
