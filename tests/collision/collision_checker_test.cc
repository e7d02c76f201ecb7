#include <gtest/gtest.h>

#include <cmath>

#include "../support/obstacles.h"
#include "bolt_checker.h"

namespace autopath::collision {
namespace {

using testing::Checker;
using testing::kFront;
using testing::kRear;
using testing::kSide;
using testing::MakeBarrel;
using testing::MakeBox;

TEST(CollisionChecker, FootprintFiguresMatchTheVehicle) {
  const VehicleParams v;
  EXPECT_NEAR(v.rear_axle_to_centre_m() + 0.5 * v.length_m, kFront, 1e-9);
  EXPECT_NEAR(v.rear_axle_to_centre_m() - 0.5 * v.length_m, kRear, 1e-9);
}

TEST(CollisionChecker, BarrelAheadTouchingJustInsideMarginAndJustClear) {
  {
    const CollisionChecker c = Checker({MakeBarrel(kFront + 0.3, 0.0)});   // touching the bumper
    EXPECT_FALSE(c.IsPoseFree({}));
    EXPECT_NEAR(c.Distance({}).distance_m, 0.0, 1e-6);
    EXPECT_EQ(c.Distance({}).obstacle, 0);
  }
  {
    const CollisionChecker c = Checker({MakeBarrel(kFront + 0.3 + 0.05, 0.0)});   // inside the 0.1 m margin
    EXPECT_FALSE(c.IsPoseFree({}));
    EXPECT_NEAR(c.Distance({}).distance_m, 0.05, 1e-6);
  }
  {
    const CollisionChecker c = Checker({MakeBarrel(kFront + 0.3 + 0.12, 0.0)});   // just clear of it
    EXPECT_TRUE(c.IsPoseFree({}));
    EXPECT_NEAR(c.Distance({}).distance_m, 0.12, 1e-6);
  }
  {
    const CollisionChecker c = Checker({MakeBarrel(kFront + 0.3 - 0.2, 0.0)});   // 0.2 m into the car
    EXPECT_FALSE(c.IsPoseFree({}));
    EXPECT_NEAR(c.Distance({}).distance_m, -0.2, 0.01);
  }
}

TEST(CollisionChecker, BoxBesideAndBehind) {
  // A 1 m cube 0.3 m left of the side, then 0.05 m behind the rear bumper.
  const CollisionChecker beside = Checker({MakeBox(1.0, kSide + 0.5 + 0.3, 0.0, 1.0, 1.0)});
  EXPECT_TRUE(beside.IsPoseFree({}));
  EXPECT_NEAR(beside.Distance({}).distance_m, 0.3, 1e-6);
  const CollisionChecker behind = Checker({MakeBox(kRear - 0.5 - 0.05, 0.0, 0.0, 1.0, 1.0, ObstacleKind::kSign)});
  EXPECT_FALSE(behind.IsPoseFree({}));
  EXPECT_TRUE(Checker({MakeBox(kRear - 0.5 - 0.05, 0.0, 0.0, 1.0, 1.0)}, 0.0).IsPoseFree({}));
  EXPECT_NEAR(behind.Distance({}).distance_m, 0.05, 1e-6);
}

TEST(CollisionChecker, RotatedCarAndRotatedBox) {
  // Car heading north: the bumper is at y = 3.535, the sides at x = +-0.885.
  const Pose2 north{0.0, 0.0, M_PI_2};
  const CollisionChecker ahead = Checker({MakeBarrel(0.0, kFront + 0.3 + 0.2)});
  EXPECT_TRUE(ahead.IsPoseFree(north));
  EXPECT_NEAR(ahead.Distance(north).distance_m, 0.2, 1e-6);
  EXPECT_FALSE(ahead.IsPoseFree({0.0, 0.3, M_PI_2}));   // 0.3 m further north it overlaps by 0.1
  // A 1 m square turned 45 deg, its corner pointing at the middle of the front bumper.
  const double half_diagonal = std::sqrt(0.5);
  const CollisionChecker diamond = Checker({MakeBox(kFront + half_diagonal + 0.15, 0.0, M_PI_4, 1.0, 1.0)});
  EXPECT_TRUE(diamond.IsPoseFree({}));
  EXPECT_NEAR(diamond.Distance({}).distance_m, 0.15, 1e-6);
  // The car turned 30 deg about its rear axle: its front-left corner moves to
  // (3.535 cos 30 - 0.885 sin 30, 3.535 sin 30 + 0.885 cos 30) = (2.619, 2.534).
  const double yaw = M_PI / 6.0;
  const Vec2 corner(kFront * std::cos(yaw) - kSide * std::sin(yaw), kFront * std::sin(yaw) + kSide * std::cos(yaw));
  const CollisionChecker at_corner = Checker({MakeBarrel(corner.x(), corner.y() + 0.3 + 0.25)});
  EXPECT_NEAR(at_corner.Distance({0.0, 0.0, yaw}).distance_m, 0.25, 1e-3);
  EXPECT_TRUE(at_corner.IsPoseFree({0.0, 0.0, yaw}));
  EXPECT_FALSE(at_corner.IsPoseFree({0.0, 0.3, yaw}));
}

TEST(CollisionChecker, NearestOfSeveralObstaclesAndNone) {
  const CollisionChecker c =
      Checker({MakeBarrel(20.0, 0.0), MakeBarrel(kFront + 1.3, 0.0), MakeBox(0.0, -5.0, 0.0, 2.0, 2.0)});
  const ObstacleDistance d = c.Distance({});
  EXPECT_EQ(d.obstacle, 1);
  EXPECT_NEAR(d.distance_m, 1.0, 1e-6);
  const CollisionChecker empty = Checker({});
  EXPECT_TRUE(empty.IsPoseFree({}));
  EXPECT_TRUE(std::isinf(empty.Distance({}).distance_m));
}

TEST(CollisionChecker, PathChecksAtTheResolutionAndCounts) {
  const std::vector<Pose2> straight{{0.0, 0.0, 0.0}, {10.0, 0.0, 0.0}, {20.0, 0.0, 0.0}};
  const CollisionChecker clear = Checker({MakeBarrel(12.0, kSide + 0.3 + 0.15)});
  EXPECT_TRUE(clear.IsPathFree(straight));
  EXPECT_EQ(clear.pose_checks(), 81);   // every 0.25 m over 20 m, both ends included
  clear.ResetCounters();
  // A barrel that every node of the path clears but the footprint meets between the nodes.
  const CollisionChecker mid = Checker({MakeBarrel(10.0 + kFront + 3.0, 0.0)});
  for (const Pose2& p : straight) EXPECT_TRUE(mid.IsPoseFree(p));
  mid.ResetCounters();
  EXPECT_FALSE(mid.IsPathFree(straight));
  EXPECT_LT(mid.pose_checks(), 81);    // stops at the first pose in collision
}

TEST(CollisionChecker, InvalidConfigIsRefused) {
  CollisionConfig config;
  config.edge_resolution_m = 0.0;
  std::string error;
  EXPECT_FALSE(config.IsValid(&error));
  EXPECT_NE(error.find("edge_resolution_m"), std::string::npos);
  EXPECT_THROW(CollisionChecker(VehicleParams{}, config), std::invalid_argument);
}

}  // namespace
}  // namespace autopath::collision

namespace autopath::collision {
namespace {

// Boxes face to face, edge to edge and corner to corner, touching (on which FCL's signed distance, used
// before, threw): Distance reads 0.
TEST(CollisionCheckerDistance, TouchingBoxesAnswerWithoutThrowing) {
  const VehicleParams v;
  CollisionChecker checker(v, CollisionConfig{});
  Obstacle box;
  box.id = "b";
  box.kind = ObstacleKind::kBarricade;
  box.length_m = 2.0;
  box.width_m = 2.0;
  box.height_m = 1.0;
  // Footprint centre at x = rear_axle_to_centre; its front face at that + length / 2. Boxes face to face,
  // edge to edge and corner to corner, exactly touching.
  const double front = v.rear_axle_to_centre_m() + 0.5 * v.length_m;
  for (const Pose2 at : {Pose2{front + 1.0, 0.0, 0.0}, Pose2{front + 1.0, 0.5 * v.width_m + 1.0, 0.0},
                         Pose2{v.rear_axle_to_centre_m(), 0.5 * v.width_m + 1.0, 0.0}}) {
    box.pose = at;
    checker.SetObstacles({box});
    double d = 1.0;
    EXPECT_NO_THROW(d = checker.Distance({0.0, 0.0, 0.0}).distance_m);
    EXPECT_NEAR(d, 0.0, 1e-6);
  }
}

}  // namespace
}  // namespace autopath::collision
