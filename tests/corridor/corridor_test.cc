#include "corridor/corridor.h"

#include <gtest/gtest.h>

#include "tests/corridor/test_road.h"

namespace autopath::corridor {
namespace {

using testing_road::CentrelinePath;
using testing_road::DetourPath;
using testing_road::LaneChangePath;
using testing_road::TwoLaneRoad;

constexpr double kInset = 1.0;

class CorridorTest : public ::testing::Test {
 protected:
  CorridorTest() : map_(TwoLaneRoad()), index_(map_), corridor_(map_, index_, CorridorConfig{}) {}

  CorridorStep At(double x, double y) const { return corridor_.Linearize({Vec2(x, y)}, kInset).front(); }
  const BoundaryPoint& Point(const HalfPlane& h) const { return corridor_.points()[h.point]; }

  map::RoadMap map_;
  map::MapIndex index_;
  Corridor corridor_;
};

TEST_F(CorridorTest, StraightLaneUsesItsOwnBoundaries) {
  std::string message;
  ASSERT_TRUE(corridor_.SetPath(CentrelinePath(0, 80), {}, &message)) << message;
  for (const BoundaryPoint& p : corridor_.points()) {
    ASSERT_EQ(p.source, BoundaryPoint::Source::kLaneBoundary);
    EXPECT_EQ(p.lane, 0);  // lane 1's lines are not limits while following lane 0's centreline
    EXPECT_EQ(p.side, p.position.y() > 1.75 ? Side::kLeft : Side::kRight);
  }
  for (double x : {5.0, 30.0, 70.0}) {
    const CorridorStep step = At(x, 1.75);
    ASSERT_TRUE(step.left.active && step.right.active);
    EXPECT_NEAR(Point(step.left).position.y(), 3.5, 1e-9);
    EXPECT_NEAR(Point(step.right).position.y(), 0.0, 1e-9);
    EXPECT_NEAR(Point(step.left).position.x(), x, 0.25 + 1e-9);   // the nearest of points 0.5 m apart
    // Left: y <= 3.5 - inset; right: -y <= -(0 + inset).
    EXPECT_NEAR(step.left.beta, 1.0, 1e-9);
    EXPECT_NEAR(step.left.gamma, 3.5 - kInset, 1e-9);
    EXPECT_NEAR(step.right.beta, -1.0, 1e-9);
    EXPECT_NEAR(step.right.gamma, -kInset, 1e-9);
    EXPECT_FALSE(step.left.fallback_normal);
    EXPECT_TRUE(corridor_.OnCentreline(static_cast<int>(x)));
  }
}

TEST_F(CorridorTest, LaneChangeOpensTheAdjacentLane) {
  std::string message;
  ASSERT_TRUE(corridor_.SetPath(LaneChangePath(0, 80), {}, &message)) << message;
  // Mid-change: the dashed line between the lanes is no limit; the outer road edges are.
  const CorridorStep mid = At(30.0, 3.5);
  EXPECT_NEAR(Point(mid.left).position.y(), 7.0, 1e-9);
  EXPECT_NEAR(Point(mid.right).position.y(), 0.0, 1e-9);
  EXPECT_FALSE(corridor_.OnCentreline(30));
  // Well before and after the change, each lane is bounded by its own lines again.
  const CorridorStep before = At(5.0, 1.75);
  EXPECT_NEAR(Point(before.left).position.y(), 3.5, 1e-9);
  const CorridorStep after = At(75.0, 5.25);
  EXPECT_NEAR(Point(after.right).position.y(), 3.5, 1e-9);
  EXPECT_NEAR(Point(after.left).position.y(), 7.0, 1e-9);
  EXPECT_EQ(Point(after.right).side, Side::kRight);
}

TEST_F(CorridorTest, ObstacleOnTheLeftIsTheNearerLeftBoundary) {
  Obstacle barrel;
  barrel.kind = ObstacleKind::kBarrel;
  barrel.pose = {30.0, 2.9, 0.0};
  barrel.radius_m = 0.3;
  Obstacle box;  // a parked car on the road edge, far right, behind the barrel
  box.kind = ObstacleKind::kParkedCar;
  box.pose = {60.0, 0.3, 0.0};
  box.length_m = 4.0;
  box.width_m = 1.8;
  std::string message;
  ASSERT_TRUE(corridor_.SetPath(CentrelinePath(0, 80), {barrel, box}, &message)) << message;
  for (const BoundaryPoint& p : corridor_.points()) {
    if (p.source != BoundaryPoint::Source::kObstacle) continue;
    EXPECT_EQ(p.side, p.obstacle == 0 ? Side::kLeft : Side::kRight);
  }
  const CorridorStep step = At(30.0, 1.75);
  ASSERT_EQ(Point(step.left).source, BoundaryPoint::Source::kObstacle);
  EXPECT_EQ(Point(step.left).obstacle, 0);
  EXPECT_NEAR(Point(step.left).position.y(), 2.6, 1e-9);   // the barrel's lowest circle point
  EXPECT_NEAR(step.left.gamma, 2.6 - kInset, 1e-9);
  EXPECT_EQ(Point(step.right).source, BoundaryPoint::Source::kLaneBoundary);
  // Beside the parked car its side (y = 1.2) is the right boundary, between its corners too.
  const CorridorStep beside = At(60.0, 1.75);
  ASSERT_EQ(Point(beside.right).source, BoundaryPoint::Source::kObstacle);
  EXPECT_NEAR(Point(beside.right).position.y(), 1.2, 1e-9);
  EXPECT_NEAR(Point(beside.right).position.x(), 60.0, 0.25 + 1e-9);
  // Far from both, the lane's lines again.
  EXPECT_EQ(Point(At(10.0, 1.75).left).source, BoundaryPoint::Source::kLaneBoundary);
}

TEST_F(CorridorTest, FreeSpaceDetourUsesTheNearestMapPointsLanes) {
  std::string message;
  ASSERT_TRUE(corridor_.SetPath(DetourPath(0, 80), {}, &message)) << message;
  // At the detour's widest point (lane -1, 3 m off lane 0's centre, nearest map point in lane 1) the
  // corridor spans both lanes.
  const CorridorStep step = At(30.0, 4.75);
  EXPECT_NEAR(Point(step.left).position.y(), 7.0, 1e-9);
  EXPECT_NEAR(Point(step.right).position.y(), 0.0, 1e-9);
  EXPECT_FALSE(corridor_.OnCentreline(30));
}

TEST_F(CorridorTest, OutsideTheCorridorFallsBackToTheSideNormal) {
  std::string message;
  ASSERT_TRUE(corridor_.SetPath(CentrelinePath(0, 80), {}, &message)) << message;
  // A query point beyond the left line: the direction to the nearest left point would point right.
  const CorridorStep step = At(30.0, 3.8);
  ASSERT_TRUE(step.left.active);
  EXPECT_TRUE(step.left.fallback_normal);
  EXPECT_NEAR(step.left.alpha, 0.0, 1e-9);
  EXPECT_NEAR(step.left.beta, 1.0, 1e-9);
  EXPECT_GT(step.left.Excess(Vec2(30.0, 3.8)), 0.0);
  EXPECT_LE(step.right.Excess(Vec2(30.0, 3.8)), 0.0);
}

TEST_F(CorridorTest, RejectsShortPathsAndBadConfig) {
  std::string message;
  EXPECT_FALSE(corridor_.SetPath({}, {}, &message));
  EXPECT_EQ(message, "the path has fewer than two points");
  EXPECT_TRUE(corridor_.Linearize({Vec2(0, 0)}, 1.0).empty());
  CorridorConfig bad;
  bad.circle_points = 2;
  std::string error;
  EXPECT_FALSE(bad.IsValid(&error));
  EXPECT_EQ(error, "Invalid configuration. CorridorConfig::circle_points = 2. Violated constraint: >= 3");
  EXPECT_THROW(Corridor(map_, index_, bad), std::invalid_argument);
}

}  // namespace
}  // namespace autopath::corridor
