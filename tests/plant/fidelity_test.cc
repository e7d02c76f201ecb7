// Fidelity of the MuJoCo plant against the dynamic bicycle model with the same tyre parameters on
// the same commands (issue 2, item 4), and a few absolute figures of the Bolt EUV. Every figure is
// printed so the run's log holds the measured numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "manoeuvres.h"
#include "plant/bicycle_plant.h"
#include "plant/longitudinal_controller.h"
#include "plant/mujoco_plant.h"
#include "plant/tyre_model.h"

namespace autopath::plant {
namespace {

using namespace autopath::plant::testing;

double RelativeError(double value, double reference) { return std::abs(value - reference) / std::abs(reference); }

class Fidelity : public ::testing::Test {
 protected:
  MujocoPlant mujoco_;
  BicyclePlant bicycle_;
  const VehicleParams& vehicle_ = bicycle_.config().model.vehicle;
};

TEST_F(Fidelity, SteadyCorneringYawRateWithin10Percent) {
  for (double v : {5.0, 10.0, 15.0}) {
    for (double ay : {1.0, 2.0, 3.0}) {
      const double steer = SteerFor(bicycle_, v, ay);
      const SteadyState b = SteadyCorner(bicycle_, v, steer);
      const SteadyState m = SteadyCorner(mujoco_, v, steer);
      std::printf("steady v=%4.1f ay=%.1f steer=%.4f  r_mujoco=%.4f r_bicycle=%.4f  error=%.1f%%\n", v, ay, steer,
                  m.yaw_rate_radps, b.yaw_rate_radps, 100.0 * RelativeError(m.yaw_rate_radps, b.yaw_rate_radps));
      EXPECT_NEAR(b.lat_accel_mps2, ay, 0.05 * ay);
      EXPECT_LT(RelativeError(m.yaw_rate_radps, b.yaw_rate_radps), 0.10) << "v=" << v << " ay=" << ay;
      // Upright, all four tyres on the road.
      EXPECT_GT(m.min_wheel_load_n, 500.0) << "v=" << v << " ay=" << ay;
      EXPECT_GT(m.min_up_z, 0.995) << "v=" << v << " ay=" << ay;
    }
  }
}

TEST_F(Fidelity, SteadyCorneringAtMotorwaySpeedWithin5Percent) {
  // Beyond the speeds: where MuJoCo's plain friction was 25x too stiff (TYRES.md).
  for (double ay : {1.0, 3.0}) {
    const double steer = SteerFor(bicycle_, 30.0, ay);
    const SteadyState b = SteadyCorner(bicycle_, 30.0, steer, 8.0);
    const SteadyState m = SteadyCorner(mujoco_, 30.0, steer, 8.0);
    std::printf("steady v=30.0 ay=%.1f steer=%.4f  r_mujoco=%.4f r_bicycle=%.4f  error=%.1f%%\n", ay, steer,
                m.yaw_rate_radps, b.yaw_rate_radps, 100.0 * RelativeError(m.yaw_rate_radps, b.yaw_rate_radps));
    EXPECT_LT(RelativeError(m.yaw_rate_radps, b.yaw_rate_radps), 0.05) << "ay=" << ay;
  }
}

TEST_F(Fidelity, RearSlipAngleIsATyresNotAKinematicCars) {
  // TYRES.md: MuJoCo's plain friction gives slip angles ~10x too small. Rear axle slip angle at
  // 15 m/s and 3 m/s^2: atan((vy - lr r) / vx) from the measurement, the same on both plants.
  const double steer = SteerFor(bicycle_, 15.0, 3.0);
  double slip[2];
  Plant* plants[] = {&mujoco_, &bicycle_};
  for (int i = 0; i < 2; ++i) {
    SteadyCorner(*plants[i], 15.0, steer);
    const Measurement m = plants[i]->Measure();
    slip[i] = std::atan2(m.lateral_speed_mps - vehicle_.cg_to_rear_m * m.yaw_rate_radps, m.speed_mps);
  }
  std::printf("rear slip angle v=15 ay=3  mujoco=%.3f deg bicycle=%.3f deg  error=%.1f%%\n", slip[0] * 180.0 / M_PI,
              slip[1] * 180.0 / M_PI, 100.0 * RelativeError(slip[0], slip[1]));
  EXPECT_LT(slip[1], -0.005);  // the rear axle slides outwards by about a degree
  EXPECT_LT(RelativeError(slip[0], slip[1]), 0.20);
}

TEST_F(Fidelity, UprightWithAllWheelsOnTheRoadThroughAManoeuvreMix) {
  // Slalom, acceleration and braking (ScriptedRun): at every tick four tyres carry load and the
  // chassis stays level within a few degrees.
  mujoco_.Reset(VehicleState{Pose2{}, 6.0, 0.0});
  double min_load = 1e9, min_up = 1.0;
  for (int i = 0; i < 800; ++i) {
    const double t = i * kTickS;
    const double accel = t < 2.0 ? 1.5 : (t < 5.0 ? 0.0 : -3.0);
    mujoco_.Apply(Command{t, accel, 0.12 * std::sin(1.5 * t)});
    mujoco_.AdvanceTo(t + kTickS);
    for (double load : mujoco_.wheel_loads_n()) min_load = std::min(min_load, load);
    min_up = std::min(min_up, mujoco_.chassis_up_z());
  }
  std::printf("manoeuvre mix: smallest tyre load %.0f N, lowest up-axis z %.5f (tilt %.2f deg)\n", min_load, min_up,
              std::acos(min_up) * 180.0 / M_PI);
  EXPECT_GT(min_load, 500.0);
  EXPECT_GT(min_up, std::cos(5.0 * M_PI / 180.0));
  EXPECT_TRUE(mujoco_.status().ok()) << mujoco_.status().reason;
}

TEST_F(Fidelity, UndersteerGradientWithin30Percent) {
  for (double v : {10.0, 15.0}) {
    std::vector<double> steers;
    for (double ay : {0.5, 1.5, 3.0}) steers.push_back(SteerFor(bicycle_, v, ay));
    const double k_b = UndersteerGradient(bicycle_, v, steers, vehicle_.wheelbase_m);
    const double k_m = UndersteerGradient(mujoco_, v, steers, vehicle_.wheelbase_m);
    constexpr double kDegPerG = 180.0 / M_PI * 9.81;
    std::printf("understeer v=%4.1f  K_mujoco=%.2f deg/g K_bicycle=%.2f deg/g  error=%.1f%%\n", v, k_m * kDegPerG,
                k_b * kDegPerG, 100.0 * RelativeError(k_m, k_b));
    EXPECT_GT(k_b, 0.0);
    EXPECT_LT(RelativeError(k_m, k_b), 0.30) << "v=" << v;
  }
}

TEST_F(Fidelity, StepSteerYawRateRiseTimeWithin30Percent) {
  const double steer = SteerFor(bicycle_, 10.0, 2.0);
  const double t_b = YawRateRiseTime(bicycle_, 10.0, steer);
  const double t_m = YawRateRiseTime(mujoco_, 10.0, steer);
  std::printf("step steer v=10 steer=%.4f  rise_mujoco=%.3f s rise_bicycle=%.3f s  error=%.1f%%\n", steer, t_m, t_b,
              100.0 * RelativeError(t_m, t_b));
  EXPECT_GT(t_b, 0.0);
  EXPECT_LT(RelativeError(t_m, t_b), 0.30);
}

TEST_F(Fidelity, AccelerationRequestTrackedWithin10PercentAfter1s) {
  for (Plant* p : {static_cast<Plant*>(&mujoco_), static_cast<Plant*>(&bicycle_)}) {
    const std::vector<double> windows = AccelerationWindows(*p, 5.0, 1.5, 1.0, 4.0, 0.1);
    double worst = 0.0;
    for (double a : windows) worst = std::max(worst, std::abs(a - 1.5));
    std::printf("accel 1.5 request %-8s first window %.3f, worst 0.1 s window error after 1 s %.1f%%\n",
                p->name().c_str(), windows.front(), 100.0 * worst / 1.5);
    ASSERT_EQ(windows.size(), 30u);
    EXPECT_LT(worst, 0.15) << p->name();
  }
}

TEST_F(Fidelity, DriveSlipIsTheTyresSlipStiffness) {
  // Accelerating at 1.5 m/s^2 the driven front tyres slip by about Fx / Kx (a percent or two, as
  // real tyres do), the free-rolling rear ones hardly at all.
  AccelerationWindows(mujoco_, 10.0, 1.5, 0.0, 2.0, 2.0);
  const Measurement m = mujoco_.Measure();
  const double r = vehicle_.wheel_radius_m;
  const double front = 0.5 * (m.wheel_speed_radps[kFrontLeft] + m.wheel_speed_radps[kFrontRight]) * r / m.speed_mps - 1.0;
  const double rear = 0.5 * (m.wheel_speed_radps[kRearLeft] + m.wheel_speed_radps[kRearRight]) * r / m.speed_mps - 1.0;
  const VehicleModelConfig& c = bicycle_.config().model;
  const TyreModel tyre(c.tyre);
  const double transfer = c.vehicle.mass_kg * 1.5 * c.vehicle.cg_height_m / c.vehicle.wheelbase_m / 2.0;
  const double fx = 0.5 * (c.equivalent_mass_kg() * 1.5 + LongitudinalController(c.longitudinal, c.vehicle, c.road_load,
                                                                                c.equivalent_mass_kg())
                                                             .RoadLoadForce(m.speed_mps));
  const double expected = fx / tyre.SlipStiffness(c.static_front_wheel_load_n() - transfer);
  std::printf("drive slip at 1.5 m/s^2: front %.2f%% (Fx/Kx %.2f%%), rear %.3f%%\n", 100.0 * front, 100.0 * expected,
              100.0 * rear);
  EXPECT_NEAR(front, expected, 0.25 * expected);
  EXPECT_LT(std::abs(rear), 0.1 * expected);
}

TEST_F(Fidelity, BrakingFrom15AtThreeStopsWithin10PercentOfVSquaredOver2a) {
  const double ideal = 15.0 * 15.0 / (2.0 * 3.0);
  for (Plant* p : {static_cast<Plant*>(&mujoco_), static_cast<Plant*>(&bicycle_)}) {
    const double d = StoppingDistance(*p, 15.0, 3.0);
    std::printf("braking 15 m/s at 3 m/s^2 %-8s %.2f m (v^2/2a = %.2f m) error=%.1f%%\n", p->name().c_str(), d, ideal,
                100.0 * RelativeError(d, ideal));
    EXPECT_LT(RelativeError(d, ideal), 0.10) << p->name();
    EXPECT_LT(p->Measure().speed_mps, 0.05) << p->name();
  }
}

TEST_F(Fidelity, FullLockTurningCircleWithin10PercentOfAckermann) {
  const double ackermann = vehicle_.wheelbase_m / std::tan(vehicle_.max_steer_rad);
  for (Plant* p : {static_cast<Plant*>(&mujoco_), static_cast<Plant*>(&bicycle_)}) {
    const double r = FullLockRadius(*p, vehicle_.max_steer_rad);
    std::printf("full lock %-8s rear-axle radius %.3f m (Ackermann %.3f m) error=%.1f%%\n", p->name().c_str(), r,
                ackermann, 100.0 * RelativeError(r, ackermann));
    EXPECT_LT(RelativeError(r, ackermann), 0.10) << p->name();
  }
}

TEST_F(Fidelity, ZeroTo60MphAtFullAcceleratorWithin10PercentOf7Seconds) {
  // Full accelerator is the driver's pedal: the motor's whole 360 N m x 7.05, not the stack's 2 kN m.
  MujocoPlantConfig mc;
  mc.model.longitudinal.axle_torque_limit_nm = mc.model.vehicle.motor_torque_max_nm * mc.model.vehicle.reduction;
  BicyclePlantConfig bc;
  bc.model = mc.model;
  MujocoPlant mujoco(mc);
  BicyclePlant bicycle(bc);
  for (Plant* p : {static_cast<Plant*>(&mujoco), static_cast<Plant*>(&bicycle)}) {
    const double t = TimeToSpeed(*p, 26.8, mc.model.longitudinal.accel_request_max_mps2);
    std::printf("0-26.8 m/s %-8s %.2f s (published 7.0 s) error=%.1f%%\n", p->name().c_str(), t, 100.0 * RelativeError(t, 7.0));
    EXPECT_LT(RelativeError(t, 7.0), 0.10) << p->name();
  }
}

TEST_F(Fidelity, TheStackLimitOf2kNmHoldsAtTheAxle) {
  // With the stack's limit the same request accelerates less than at full accelerator.
  const double t = TimeToSpeed(mujoco_, 20.0, 5.0);
  MujocoPlantConfig full;
  full.model.longitudinal.axle_torque_limit_nm = 2538.0;
  MujocoPlant unlimited(full);
  EXPECT_GT(t, TimeToSpeed(unlimited, 20.0, 5.0) + 0.3);
  // 2 kN m / R over the equivalent mass, less the road load, bounds the acceleration.
  const double bound = 2000.0 / vehicle_.wheel_radius_m / bicycle_.config().model.equivalent_mass_kg();
  EXPECT_GT(t, 20.0 / bound);
}

TEST_F(Fidelity, SameInputsGiveBitIdenticalTrajectories) {
  for (int which = 0; which < 2; ++which) {
    std::unique_ptr<Plant> a, b;
    if (which == 0) {
      a = std::make_unique<MujocoPlant>();
      b = std::make_unique<MujocoPlant>();
    } else {
      a = std::make_unique<BicyclePlant>();
      b = std::make_unique<BicyclePlant>();
    }
    const std::vector<Measurement> first = ScriptedRun(*a, 6.0);
    const std::vector<Measurement> second = ScriptedRun(*b, 6.0);
    const std::vector<Measurement> again = ScriptedRun(*a, 6.0);  // after a Reset of a used plant
    ASSERT_EQ(first.size(), second.size());
    ASSERT_EQ(first.size(), again.size());
    for (std::size_t i = 0; i < first.size(); ++i) {
      const Measurement* runs[] = {&second[i], &again[i]};
      for (const Measurement* other : runs) {
        ASSERT_EQ(first[i].pose.x_m, other->pose.x_m) << a->name() << " tick " << i;
        ASSERT_EQ(first[i].pose.y_m, other->pose.y_m) << a->name() << " tick " << i;
        ASSERT_EQ(first[i].pose.yaw_rad, other->pose.yaw_rad) << a->name() << " tick " << i;
        ASSERT_EQ(first[i].speed_mps, other->speed_mps) << a->name() << " tick " << i;
        ASSERT_EQ(first[i].yaw_rate_radps, other->yaw_rate_radps) << a->name() << " tick " << i;
        ASSERT_EQ(first[i].long_accel_mps2, other->long_accel_mps2) << a->name() << " tick " << i;
        ASSERT_EQ(0, std::memcmp(first[i].wheel_speed_radps.data(), other->wheel_speed_radps.data(),
                                 sizeof(double) * 4));
      }
    }
    // The run did something.
    EXPECT_GT(std::hypot(first.back().pose.x_m - 1.0, first.back().pose.y_m - 2.0), 30.0);
  }
}

}  // namespace
}  // namespace autopath::plant
