#include "mpc/corridor_mpc_tracker.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/corridor/test_road.h"
#include "tests/support/obstacles.h"

namespace autopath::mpc {
namespace {

// A short receding-horizon drive past a barrel with an ideal kinematic car (rear-axle bicycle, the
// commanded steering angle and acceleration applied exactly for each 200 ms tick: a coarse loop, to keep the test short).
TEST(CorridorMpcTracker, DrivesPastABarrelAndStopsAtThePathEnd) {
  const map::RoadMap road = testing_road::TwoLaneRoad();
  MpcConfig config;
  config.stop_when_converged = true;
  CorridorMpcTracker tracker(road, config, corridor::CorridorConfig{}, SpeedProfile{8.0, 0.7, 1.5});
  const Obstacle barrel = testing::MakeBarrel(30.0, 2.2);
  std::string message;
  const std::vector<planning::PathPoint> path = testing_road::DetourPath(0.0, 50.0);
  ASSERT_TRUE(tracker.SetPlan(path, {barrel}, &message)) << message;
  MpcState car{{10.0, 1.75, 0.0}, 7.0, 0.0};  // just before the detour
  double accel = 0.0, closest = 1e9;
  bool stopped = false;
  int driving_ticks = 0, warm_ticks = 0;
  const double dt = 0.2, L = config.wheelbase_m;
  for (int tick = 0; tick < 400 && !stopped; ++tick) {
    ASSERT_TRUE(tracker.SetPlan(path, {barrel}, &message));   // unchanged: a no-op
    const TrackerOutput out = tracker.Tick(car, accel);
    ASSERT_TRUE(out.ok()) << "tick " << tick << ": " << out.message;
    if (out.code == TrackerOutput::Code::kDriving) {
      EXPECT_EQ(out.trajectory.size(), 41u);
      EXPECT_FALSE(out.corridor_left.empty());
      EXPECT_FALSE(out.boundary_points_right.empty());
      if (tick > 0) {
        ++driving_ticks;
        warm_ticks += out.mpc.warm_started;
      }
    }
    accel = out.accel_mps2;
    car.steer_rad = out.steer_rad;
    const double ds = std::max(0.0, car.speed_mps * dt + 0.5 * accel * dt * dt);
    car.pose.x_m += ds * std::cos(car.pose.yaw_rad);
    car.pose.y_m += ds * std::sin(car.pose.yaw_rad);
    car.pose.yaw_rad += ds * std::tan(car.steer_rad) / L;
    car.speed_mps = std::max(0.0, car.speed_mps + accel * dt);
    const Vec2 c = car.pose.Transform(config.centre_offset_m, 0.0);
    closest = std::min(closest, testing::RectangleToBarrel({c.x(), c.y(), car.pose.yaw_rad}, config.half_length_m,
                                                           config.half_width_m, barrel));
    stopped = car.speed_mps < 0.05 && out.code == TrackerOutput::Code::kStopping;
  }
  EXPECT_TRUE(stopped);
  // Warm starts: the previous solution shifted. Where the reference slows for the detour's curves (it
  // is reached from the points before: reference.h) Ipopt needs more than max_warm_solver_iterations
  // on a few ticks and the tick starts cold, as it may (2 of 62 ticks since issue 13; the MPC's warm
  // starts are issue 17's).
  EXPECT_GE(warm_ticks, driving_ticks * 9 / 10) << warm_ticks << " of " << driving_ticks;
  EXPECT_NEAR(car.pose.x_m, 50.0, 1.5);
  EXPECT_NEAR(car.pose.y_m, 1.75, 0.3);
  EXPECT_GE(closest, config.margin_m - 0.05);
}

TEST(CorridorMpcTracker, WithoutAPlanItBrakes) {
  const map::RoadMap road = testing_road::TwoLaneRoad();
  CorridorMpcTracker tracker(road, MpcConfig{}, corridor::CorridorConfig{}, SpeedProfile{});
  std::string message;
  EXPECT_FALSE(tracker.SetPlan({}, {}, &message));
  const TrackerOutput out = tracker.Tick(MpcState{{0.0, 1.75, 0.0}, 3.0, 0.1}, 0.0);
  EXPECT_EQ(out.code, TrackerOutput::Code::kNoPlan);
  EXPECT_FALSE(out.ok());
  EXPECT_EQ(out.accel_mps2, -SpeedProfile{}.stop_decel_mps2);
  EXPECT_EQ(out.steer_rad, 0.1);
}

}  // namespace
}  // namespace autopath::mpc
