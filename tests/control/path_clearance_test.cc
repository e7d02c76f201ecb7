#include "control/path_clearance.h"
#include "control/stop_governor.h"

#include <gtest/gtest.h>

#include "../support/obstacles.h"

namespace autopath::control {
namespace {

std::vector<Pose2> Straight(double length_m) {
  std::vector<Pose2> path;
  for (double x = 0.0; x <= length_m; x += 1.0) path.push_back({x, 0.0, 0.0});
  return path;
}

PathClearance Clearance40m() { return PathClearance(VehicleParams{}, collision::CollisionConfig{}, {40.0, 1.75}, {}); }

TEST(PathClearance, EndsBeforeTheFootprintMeetsAKnownObstacle) {
  PathClearance clearance = Clearance40m();
  clearance.SetObstacles({testing::MakeBarrel(25.0, 0.0)});
  const Clearance c = clearance.Along(Straight(100.0), 2.0, {2.0, 0.0, 0.0});
  EXPECT_EQ(c.limit, Clearance::Limit::kBlocked);
  // The grown footprint's front is 3.535 + 0.1 m ahead of the rear axle; the barrel's face at 24.7 m.
  const VehicleParams v;
  const double front = v.rear_axle_to_centre_m() + 0.5 * v.length_m + 0.1;
  EXPECT_LE(c.s_m, 24.7 - front);
  EXPECT_GT(c.s_m, 24.7 - front - 0.3);   // within a resolution step
}

TEST(PathClearance, GroundBeyondTheSensorsRangeIsUnknown) {
  PathClearance clearance = Clearance40m();
  const Clearance c = clearance.Along(Straight(100.0), 0.0, {0.0, 0.0, 0.0});
  EXPECT_EQ(c.limit, Clearance::Limit::kUnknown);
  // The sensor sits 1.5 m ahead of the rear axle, the bumper 3.535 m: seen up to 40 m from the sensor.
  EXPECT_NEAR(c.s_m, 40.0 + 1.5 - 3.535, 0.3);
}

TEST(PathClearance, GroundAnObstacleHidesIsUnknown) {
  // Straight to x = 15, then north: a parked car inside the corner hides the northbound stretch.
  std::vector<Pose2> path = Straight(15.0);
  for (double y = 1.0; y <= 30.0; y += 1.0) path.push_back({15.0, y, M_PI / 2});
  PathClearance clearance = Clearance40m();
  const Clearance open = clearance.Along(path, 0.0, {0.0, 0.0, 0.0});
  clearance.SetObstacles({testing::MakeBox(10.0, 4.0, 0.0, 4.0, 2.0, ObstacleKind::kParkedCar)});
  const Clearance hidden = clearance.Along(path, 0.0, {0.0, 0.0, 0.0});
  EXPECT_EQ(hidden.limit, Clearance::Limit::kUnknown);
  EXPECT_GT(hidden.s_m, 14.0);
  EXPECT_LT(hidden.s_m, 17.0);
  EXPECT_GT(open.s_m, hidden.s_m + 5.0);
}

TEST(PathClearance, AClearPathEndsAtItsEnd) {
  PathClearance clearance = Clearance40m();
  const Clearance c = clearance.Along(Straight(20.0), 3.0, {3.0, 0.0, 0.0});
  EXPECT_EQ(c.limit, Clearance::Limit::kEnd);
  EXPECT_NEAR(c.s_m, 20.0, 1e-9);
  EXPECT_EQ(clearance.Along({{0.0, 0.0, 0.0}}, 0.0, {}).limit, Clearance::Limit::kEnd);
}

TEST(StopGovernor, StopsAMarginBeforeTheLimitAndNotForThePathsEnd) {
  StopGovernor governor({}, VehicleParams{}, collision::CollisionConfig{}, {40.0, 1.75}, {});
  const StopPoint blocked = governor.Limit({testing::MakeBarrel(25.0, 0.0)}, {}, Straight(100.0), 2.0, {2.0, 0.0, 0.0}, 0.0, 0.3);
  PathClearance clearance = Clearance40m();
  clearance.SetObstacles({testing::MakeBarrel(25.0, 0.0)});
  EXPECT_NEAR(blocked.s_m, clearance.Along(Straight(100.0), 2.0, {2.0, 0.0, 0.0}).s_m - StopGovernorConfig{}.margin_m, 1e-12);
  EXPECT_EQ(blocked.accel_mps2, 0.3);
  const StopPoint open = governor.Limit({}, {}, Straight(20.0), 2.0, {2.0, 0.0, 0.0}, 0.0, 0.0);
  EXPECT_TRUE(std::isinf(open.s_m));
}

}  // namespace
}  // namespace autopath::control
